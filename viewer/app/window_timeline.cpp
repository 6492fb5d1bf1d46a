// The timeline window: transport buttons (step, step over / into / out, play at a speed, run to a
// kind or a breakpoint), and a scrubber over every event with a row of markers per kind
// (iterations, solutions, goal evaluations, reroutes, graph revisions) and the bookmarks.
#include <imgui.h>

#include <cstdio>

#include "viewer_app.hpp"

namespace hyposcope::viewer {
namespace {

constexpr std::array<ImU32, kMarkerKindCount> kMarkerColors{
    IM_COL32(120, 170, 255, 255),  // iterations
    IM_COL32(40, 200, 80, 255),    // solutions
    IM_COL32(240, 200, 40, 255),   // goal evaluations
    IM_COL32(220, 90, 220, 255),   // reroutes
    IM_COL32(255, 80, 60, 255),    // graph revisions
};

void transport(ViewerDocument& doc) {
  auto button = [&](const char* label, Action a, const char* tip) {
    if (ImGui::Button(label)) doc.perform(a);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tip);
    ImGui::SameLine();
  };
  button("|<", Action::First, "first event (Home)");
  button("<", Action::PreviousEvent, "previous event (Left)");
  button(doc.playback.playing() ? "Pause" : "Play", Action::PlayPause, "play / pause (Space)");
  button(">", Action::NextEvent, "next event (Right)");
  button(">|", Action::Last, "last event (End)");
  button("Over", Action::StepOver, "step over: next event of this context (Shift+Right)");
  button("Into", Action::StepInto, "step into a reroute (Down)");
  button("Out", Action::StepOut, "step out of the reroute (Up)");
  ImGui::SameLine();
  float speed = static_cast<float>(doc.playback.speed());
  ImGui::SetNextItemWidth(110);
  if (ImGui::DragFloat("ev/s", &speed, speed * 0.02f, 1.0f, 1e7f, "%.0f", ImGuiSliderFlags_Logarithmic)) {
    doc.playback.setSpeed(speed);
  }
  ImGui::SameLine();
  int kind = static_cast<int>(kindIndex(doc.chosenKind));
  ImGui::SetNextItemWidth(160);
  if (ImGui::BeginCombo("##kind", std::string(eventKindName(doc.chosenKind)).c_str())) {
    for (std::size_t k = 0; k < kEventKindCount; ++k) {
      if (ImGui::Selectable(std::string(kEventKindNames[k]).c_str(), kind == static_cast<int>(k))) {
        doc.chosenKind = static_cast<EventKind>(k);
      }
    }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  button("<<##kind", Action::PreviousOfKind, "previous event of this kind (Shift+N)");
  button(">>##kind", Action::NextOfKind, "next event of this kind (N)");
  button("<Break", Action::PreviousBreakpoint, "run back to the previous breakpoint hit (Shift+F5)");
  button("Break>", Action::NextBreakpoint, "run to the next breakpoint hit (F5)");
  if (ImGui::Button("Go to")) doc.perform(Action::GoTo);
  ImGui::SameLine();
  if (ImGui::Button("Bookmark")) doc.perform(Action::Bookmark);
}

void scrubber(ViewerDocument& doc) {
  const DebugSession* s = doc.session();
  const std::uint64_t total = s ? s->size() : 0;
  const float rowH = 6.0f;
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const float width = std::max(32.0f, ImGui::GetContentRegionAvail().x);
  const float height = rowH * kMarkerKindCount + 14.0f;
  ImGui::InvisibleButton("scrubber", ImVec2(width, height));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(p0, ImVec2(p0.x + width, p0.y + height), IM_COL32(35, 38, 44, 255));
  if (total == 0) return;
  const int cols = static_cast<int>(width);
  for (std::size_t m = 0; m < kMarkerKindCount; ++m) {
    const float y = p0.y + 2.0f + rowH * static_cast<float>(m);
    for (int c : doc.markers.columns(static_cast<MarkerKind>(m), total, cols)) {
      dl->AddLine(ImVec2(p0.x + c + 0.5f, y), ImVec2(p0.x + c + 0.5f, y + rowH - 1.0f), kMarkerColors[m]);
    }
  }
  for (const auto& b : s->bookmarks()) {
    const float x = p0.x + static_cast<float>(static_cast<double>(b.eventIndex) * width / total);
    const float yb = p0.y + height;
    dl->AddTriangleFilled(ImVec2(x, yb - 8), ImVec2(x - 4, yb), ImVec2(x + 4, yb), IM_COL32(250, 250, 250, 255));
  }
  const float cx = p0.x + static_cast<float>(static_cast<double>(doc.current()) * width / total);
  dl->AddLine(ImVec2(cx, p0.y), ImVec2(cx, p0.y + height), IM_COL32(255, 255, 255, 255), 2.0f);
  if (ImGui::IsItemActive() && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    doc.moveTo(eventAtColumn(ImGui::GetIO().MousePos.x - p0.x, cols, total));
  }
  if (ImGui::IsItemHovered()) {
    const std::uint64_t k = eventAtColumn(ImGui::GetIO().MousePos.x - p0.x, cols, total);
    ImGui::SetTooltip("event %llu: %s", static_cast<unsigned long long>(k), std::string(eventKindName(s->trace().at(k).payload)).c_str());
  }
}

void legendAndPosition(ViewerDocument& doc) {
  const DebugSession* s = doc.session();
  for (std::size_t m = 0; m < kMarkerKindCount; ++m) {
    const ImVec4 c = ImGui::ColorConvertU32ToFloat4(kMarkerColors[m]);
    ImGui::TextColored(c, "%s %zu", std::string(markerKindName(static_cast<MarkerKind>(m))).c_str(),
                       doc.markers.events(static_cast<MarkerKind>(m)).size());
    ImGui::SameLine();
  }
  if (s != nullptr && s->size() > 0) {
    const Event& e = s->trace().at(doc.current());
    ImGui::Text("|  event %llu / %llu  t %.3f s  %s%s", static_cast<unsigned long long>(doc.current()),
                static_cast<unsigned long long>(s->size() - 1), e.time, std::string(eventKindName(e.payload)).c_str(),
                s->status().growing ? "  (growing)" : "");
  } else {
    ImGui::TextDisabled("|  no events");
  }
  if (!doc.status.empty()) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.5f, 1.0f), "  %s", doc.status.c_str());
  }
}

}  // namespace

void drawTimelineWindow(ViewerApp& app, const WindowRect* tile) {
  placeWindow(tile);
  if (!ImGui::Begin("Timeline", &app.doc.state.windows.timeline, ImGuiWindowFlags_NoScrollbar)) {
    ImGui::End();
    return;
  }
  transport(app.doc);
  scrubber(app.doc);
  legendAndPosition(app.doc);
  ImGui::End();
}

}  // namespace hyposcope::viewer
