// The breakpoints window: the list (enable, delete), adding one in the shared text form or from
// presets (a kind, f above, epsilon below, a failed reroute, the clicked cell), and the bookmarks.
#include <imgui.h>

#include "viewer_app.hpp"

namespace hyposcope::viewer {
namespace {

void addRow(ViewerApp& app) {
  ViewerDocument& doc = app.doc;
  ImGui::SetNextItemWidth(std::max(80.0f, ImGui::GetContentRegionAvail().x - 60));
  const bool enter = ImGui::InputTextWithHint("##bp", "kind:graph_revised  node:412  cell:3,-7  f>25  eps<1.5  reroute_failed",
                                              app.dialogs.breakpoint.data(), app.dialogs.breakpoint.size(),
                                              ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if ((ImGui::Button("Add") || enter) && app.dialogs.breakpoint[0] != '\0') {
    if (doc.addBreakpoint(app.dialogs.breakpoint.data())) app.dialogs.breakpoint[0] = '\0';
  }
  if (ImGui::SmallButton("+ chosen kind")) doc.breakpoints.add(Breakpoint::onKind(doc.chosenKind));
  ImGui::SameLine();
  if (ImGui::SmallButton("+ failed reroute")) doc.breakpoints.add(Breakpoint::rerouteFailed());
  if (doc.state.selection.cell) {
    ImGui::SameLine();
    const auto c = *doc.state.selection.cell;
    if (ImGui::SmallButton(("+ cell " + std::to_string(c.x) + "," + std::to_string(c.y)).c_str())) {
      doc.breakpoints.add(Breakpoint::onCell(c));
    }
  }
}

}  // namespace

void drawBreakpointsWindow(ViewerApp& app, const WindowRect* tile) {
  placeWindow(tile);
  ViewerDocument& doc = app.doc;
  if (!ImGui::Begin("Breakpoints and bookmarks", &doc.state.windows.breakpoints)) {
    ImGui::End();
    return;
  }
  addRow(app);
  auto& items = doc.breakpoints.items();
  std::optional<std::size_t> remove;
  for (std::size_t i = 0; i < items.size(); ++i) {
    ImGui::PushID(static_cast<int>(i));
    ImGui::Checkbox("##on", &items[i].enabled);
    ImGui::SameLine();
    ImGui::Text("%zu  %s", i + 1, describe(items[i]).c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("x")) remove = i;
    ImGui::PopID();
  }
  if (remove) doc.breakpoints.remove(*remove);
  if (items.empty()) ImGui::TextDisabled("no breakpoints (F9 on a selected node, right-click a cell)");
  ImGui::Separator();
  if (const DebugSession* s = doc.session()) {
    for (const auto& b : s->bookmarks()) {
      if (ImGui::Selectable((b.name + "  @ " + std::to_string(b.eventIndex)).c_str())) doc.moveTo(b.eventIndex);
    }
    if (s->bookmarks().empty()) ImGui::TextDisabled("no bookmarks (B)");
  }
  ImGui::End();
}

}  // namespace hyposcope::viewer
