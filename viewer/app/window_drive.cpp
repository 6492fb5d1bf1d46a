// The drive window: a recorded drive's cycles. A slider and buttons step and play the cycles (the
// map window and the timeline then show that cycle's search at the same event); the cycle's facts
// and the playback picture (truth, newest map, path driven so far, plan, vehicle) below.
#include <imgui.h>

#include <algorithm>

#include "viewer_app.hpp"

namespace hyposcope::viewer {

void drawDriveWindow(ViewerApp& app) {
  // Over the right-hand column (search, node), so that the map stays in view.
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(std::max(0.0f, display.x - 580.0f), 40.0f), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(560, 620), ImGuiCond_FirstUseEver);
  ViewerDocument& doc = app.doc;
  if (!ImGui::Begin("Drive", &doc.state.windows.drive)) {
    ImGui::End();
    return;
  }
  DriveSession* d = doc.drive();
  if (d == nullptr || !doc.cycle()) {
    ImGui::TextDisabled("open a recorded drive (its drive.json, or the folder) to step through its cycles");
    ImGui::End();
    return;
  }
  const DriveRecord& r = d->record();
  ImGui::TextWrapped("%s #%d, %s over %d maps: %s after %.1f s, %.1f m, %d side switches, %d collisions",
                     r.scenario.c_str(), r.index, std::string(modeName(r.mode)).c_str(), r.hypotheses, r.outcome.c_str(),
                     r.time, r.distance, r.sideSwitches, r.collisions);
  const int n = static_cast<int>(d->cycleCount());
  int k = static_cast<int>(*doc.cycle());
  if (ImGui::Button("< cycle")) doc.selectCycle(static_cast<std::size_t>(std::max(0, k - 1)));
  ImGui::SameLine();
  if (ImGui::Button(doc.drivePlaying ? "pause drive" : "play drive")) doc.toggleDrivePlaying();
  ImGui::SameLine();
  if (ImGui::Button("cycle >")) doc.selectCycle(static_cast<std::size_t>(std::min(n - 1, k + 1)));
  ImGui::SetNextItemWidth(-1);
  if (ImGui::SliderInt("##cycle", &k, 0, n - 1, "cycle %d")) doc.selectCycle(static_cast<std::size_t>(k));
  const RecordedCycle& c = r.cycles[*doc.cycle()];
  ImGui::Text("cycle %d of %d: t = %.1f s at (%.2f, %.2f), %.2f m/s", c.cycle, n, c.time, c.state.x, c.state.y,
              c.state.speed);
  ImGui::Text("%s, %.0f ms, %llu expansions%s", c.status.c_str(), 1000.0 * c.planningTime,
              static_cast<unsigned long long>(c.expansions), c.followed ? "" : " (the last plan was followed)");
  if (c.compared) ImGui::Text("%.2f m from the last plan, %d side switches", c.meanDeviation, c.sideSwitches);

  DriveWindowState& w = app.drive;
  const std::size_t shown = *doc.cycle();
  if (w.builtFor != shown || w.of != d) {
    std::string missing;
    auto s = d->playbackScene(shown, &missing);
    w.error = s ? missing : s.error().message;
    if (s) w.scene = std::move(*s);
    w.builtFor = shown;
    w.of = d;
    w.drawnFor = ~std::size_t{0};
  }
  if (!w.error.empty()) ImGui::TextWrapped("%s", w.error.c_str());
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const int width = std::max(16, static_cast<int>(avail.x)), height = std::max(16, static_cast<int>(avail.y));
  if (w.drawnFor != shown || w.canvas.width() != width || w.canvas.height() != height) {
    if (auto drawn = w.canvas.draw(app.renderer, w.scene, width, height); !drawn) {
      ImGui::TextWrapped("cannot draw: %s", drawn.error().message.c_str());
      ImGui::End();
      return;
    }
    w.drawnFor = shown;
  }
  w.canvas.show(static_cast<float>(width), static_cast<float>(height));
  ImGui::End();
}

}  // namespace hyposcope::viewer
