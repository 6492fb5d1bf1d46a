// The main menu: File (open, recent, compare, export, quit), View (windows, tiled layout),
// Search (re-plan, parameters), Help.
#include <imgui.h>

#include "viewer_app.hpp"

namespace hyposcope::viewer {

void drawMenuBar(ViewerApp& app) {
  ViewerDocument& doc = app.doc;
  auto& w = doc.state.windows;
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open...")) w.openFile = true, app.dialogs.openAsCompare = false;
    if (ImGui::BeginMenu("Recent", !doc.recent.items().empty())) {
      for (const auto& r : doc.recent.items()) {
        if (ImGui::MenuItem(r.c_str())) doc.open(r, kAllModes[app.dialogs.openMode]);
      }
      ImGui::EndMenu();
    }
    if (ImGui::MenuItem("Compare...")) w.compare = true;
    if (ImGui::MenuItem("Drive...", nullptr, false, doc.drive() != nullptr)) w.drive = true;
    if (ImGui::MenuItem("Export view...")) w.exportView = true;
    ImGui::Separator();
    if (ImGui::MenuItem("Quit")) app.quitRequested = true;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    ImGui::MenuItem("Map", nullptr, &w.map);
    ImGui::MenuItem("Timeline", nullptr, &w.timeline);
    ImGui::MenuItem("Events", nullptr, &w.events);
    ImGui::MenuItem("Search", nullptr, &w.search);
    ImGui::MenuItem("Node", nullptr, &w.node);
    ImGui::MenuItem("Breakpoints", nullptr, &w.breakpoints);
    ImGui::MenuItem("Messages", nullptr, &w.messages);
    ImGui::Separator();
    ImGui::MenuItem("Tiled layout", nullptr, &w.autoLayout);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Search")) {
    if (ImGui::MenuItem("Re-plan", nullptr, false, doc.problem() != nullptr)) doc.replan(std::nullopt);
    ImGui::MenuItem("Parameters...", nullptr, &w.parameters);
    if (ImGui::MenuItem("Stop planning", nullptr, false, doc.session() && doc.session()->status().growing)) {
      doc.session()->cancel();
    }
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    ImGui::MenuItem("Shortcuts (?)", nullptr, &w.help);
    ImGui::EndMenu();
  }
  ImGui::TextDisabled("   %s", doc.title().c_str());
  ImGui::EndMainMenuBar();
}

}  // namespace hyposcope::viewer
