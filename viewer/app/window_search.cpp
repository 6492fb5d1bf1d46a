// The search window: the context stack, the top of OPEN, epsilon, iteration, best solution cost,
// node counts by status, and per hypothesis its divergence point, reroute and goal-edge cost.
#include <imgui.h>

#include <cstdio>

#include "inspect.hpp"
#include "viewer_app.hpp"

namespace hyposcope::viewer {

void drawSearchWindow(ViewerApp& app, const WindowRect* tile) {
  placeWindow(tile);
  app.searchLines.clear();
  if (!ImGui::Begin("Search", &app.doc.state.windows.search)) {
    ImGui::End();
    return;
  }
  const DebugSession* s = app.doc.session();
  const TraceState* st = app.doc.currentState();
  if (s == nullptr || st == nullptr) {
    ImGui::TextDisabled("no search state");
    ImGui::End();
    return;
  }
  // OPEN and the status counts scan every node: once per event, not once per frame.
  if (app.searchFor != std::pair{static_cast<const void*>(s), st->step()}) {
    app.search = summarizeSearch(*s, *st, 8);
    app.searchFor = {s, st->step()};
  }
  const SearchSummary& sum = app.search;
  auto line = [&](const std::string& text) {
    ImGui::TextUnformatted(text.c_str());
    app.searchLines.push_back(text);
  };
  std::string stack;
  for (const auto& c : sum.contextStack) stack += (stack.empty() ? "" : " > ") + c;
  line("context: " + stack);
  char buf[160];
  std::snprintf(buf, sizeof buf, "iteration %u   epsilon %.3g   best cost %s", sum.iteration, sum.epsilon,
                sum.bestCost ? std::to_string(*sum.bestCost).c_str() : "none yet");
  line(buf);
  std::string counts = "nodes:";
  for (std::size_t i = 0; i < kReplayStatusCount; ++i) {
    // Appended piece by piece: GCC 12 warns (-Wrestrict, falsely) on " " + std::string(...) here.
    counts += ' ';
    counts += replayStatusName(static_cast<ReplayStatus>(i));
    counts += ' ';
    counts += std::to_string(sum.counts[i]);
  }
  line(counts);
  if (ImGui::BeginTable("hyps", 4, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingStretchProp)) {
    ImGui::TableSetupColumn("hypothesis");
    ImGui::TableSetupColumn("divergence");
    ImGui::TableSetupColumn("reroute");
    ImGui::TableSetupColumn("goal-edge cost");
    ImGui::TableHeadersRow();
    for (const auto& h : sum.hypotheses) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::Text("h%u", h.hypothesis);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(h.divergence.c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(h.reroute.c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(h.goalEdgeCost.c_str());
      std::string text = "h";
      text += std::to_string(h.hypothesis);
      for (const std::string* part : {&h.divergence, &h.reroute, &h.goalEdgeCost}) {
        text += part == &h.divergence ? ": " : "; ";
        text += *part;
      }
      app.searchLines.push_back(std::move(text));
    }
    ImGui::EndTable();
  }
  ImGui::TextDisabled("top of OPEN (%s)", sum.contextStack.back().c_str());
  if (ImGui::BeginTable("open", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchSame)) {
    ImGui::TableSetupColumn("node");
    ImGui::TableSetupColumn("f");
    ImGui::TableSetupColumn("g");
    ImGui::TableSetupColumn("h");
    ImGui::TableHeadersRow();
    for (const auto& o : sum.openTop) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      if (ImGui::Selectable(std::to_string(o.node).c_str(), app.doc.state.selection.node == o.node,
                            ImGuiSelectableFlags_SpanAllColumns)) {
        app.doc.select(o.node, st->activeContext());
      }
      ImGui::TableNextColumn();
      ImGui::Text("%.4g", o.f);
      ImGui::TableNextColumn();
      ImGui::Text("%.4g", o.g);
      ImGui::TableNextColumn();
      ImGui::Text("%.4g", o.h);
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

}  // namespace hyposcope::viewer
