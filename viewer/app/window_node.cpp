// The node window: the selected node at the current event (lattice state, g, h, f, status,
// parent, validity in each hypothesis), with its breakpoint and the events that name it.
#include <imgui.h>

#include "inspect.hpp"
#include "viewer_app.hpp"

namespace hyposcope::viewer {

void drawNodeWindow(ViewerApp& app, const WindowRect* tile) {
  placeWindow(tile);
  app.nodeLines.clear();
  ViewerDocument& doc = app.doc;
  if (!ImGui::Begin("Node", &doc.state.windows.node)) {
    ImGui::End();
    return;
  }
  const DebugSession* s = doc.session();
  const TraceState* st = doc.currentState();
  const auto node = doc.state.selection.node;
  if (s == nullptr || st == nullptr || !node) {
    ImGui::TextDisabled("click a node in the map (or a row of OPEN) to select it");
    ImGui::End();
    return;
  }
  const ContextId c = doc.state.selection.context;
  app.nodeLines = nodeInfoLines(*s, *st, *node, c);
  for (std::size_t i = 0; i < app.nodeLines.size(); ++i) {
    if (i == 0) {
      ImGui::TextColored(ImVec4(1.0f, 0.6f, 0.1f, 1.0f), "%s", app.nodeLines[i].c_str());
    } else {
      ImGui::TextUnformatted(app.nodeLines[i].c_str());
    }
  }
  const bool has = doc.breakpoints.hasNode(*node, c);
  if (ImGui::Button(has ? "Remove breakpoint (F9)" : "Break on node (F9)")) doc.perform(Action::ToggleNodeBreakpoint);
  ImGui::SameLine();
  if (ImGui::Button("< touching")) {
    if (const auto k = s->previousTouchingNode(doc.current(), *node, c)) doc.moveTo(*k);
  }
  ImGui::SameLine();
  if (ImGui::Button("touching >")) {
    if (const auto k = s->nextTouchingNode(doc.current(), *node, c)) doc.moveTo(*k);
  }
  ImGui::SameLine();
  if (ImGui::Button("Clear (Esc)")) doc.clearSelection();
  ImGui::End();
}

}  // namespace hyposcope::viewer
