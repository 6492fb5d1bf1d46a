// The help window: every shortcut of docs/shortcuts.md (the key map shared with the web
// inspector) and what the mouse does in the map.
#include <imgui.h>

#include "viewer_app.hpp"

namespace hyposcope::viewer {

void drawHelpWindow(ViewerApp& app) {
  ImGui::SetNextWindowSize(ImVec2(560, 640), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Help", &app.doc.state.windows.help)) {
    ImGui::End();
    return;
  }
  if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
    ImGui::TableSetupColumn("key", ImGuiTableColumnFlags_WidthFixed, 90);
    ImGui::TableSetupColumn("action");
    ImGui::TableHeadersRow();
    for (const Shortcut& s : shortcuts()) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      // The arrows are not in the default font: spell them.
      std::string keys(s.keys);
      for (auto [from, to] : {std::pair{"→", "Right"}, {"←", "Left"}, {"↑", "Up"}, {"↓", "Down"}}) {
        if (const auto at = keys.find(from); at != std::string::npos) keys.replace(at, std::string(from).size(), to);
      }
      ImGui::TextUnformatted(keys.c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(std::string(s.description).c_str());
    }
    ImGui::EndTable();
  }
  ImGui::Separator();
  ImGui::TextWrapped("Map: drag to pan, wheel to zoom about the cursor, click a node to select it (its back-pointer "
                     "chain and each hypothesis's path to it are drawn), right-click a cell to break on it. "
                     "Drop a trace or a problem file on the window to open it.");
  ImGui::End();
}

}  // namespace hyposcope::viewer
