// The open window: a small file browser (folders, traces and problems), recent files, the mode a
// problem is planned in, and whether the file is the one debugged or the one compared with it.
#include <imgui.h>

#include <algorithm>

#include "viewer_app.hpp"

namespace hyposcope::viewer {
namespace {

bool openable(const std::filesystem::directory_entry& e) {
  std::error_code ec;
  if (e.is_directory(ec)) return true;
  const std::string ext = e.path().extension().string();
  return ext == ".hpstrace" || ext == ".json";
}

void openChosen(ViewerApp& app, const std::filesystem::path& p) {
  ViewerDocument& doc = app.doc;
  const bool ok = app.dialogs.openAsCompare ? doc.openCompareTrace(p) : doc.open(p, kAllModes[app.dialogs.openMode]);
  if (ok) {
    doc.state.windows.openFile = false;
    if (app.dialogs.openAsCompare) doc.state.windows.compare = true;
    app.dialogs.openAsCompare = false;
  }
}

}  // namespace

void drawOpenWindow(ViewerApp& app) {
  ImGui::SetNextWindowSize(ImVec2(620, 460), ImGuiCond_FirstUseEver);
  ViewerDocument& doc = app.doc;
  if (!ImGui::Begin(app.dialogs.openAsCompare ? "Open a trace to compare###open" : "Open###open", &doc.state.windows.openFile)) {
    ImGui::End();
    return;
  }
  const char* modes[] = {"sh", "veh", "peh", "geh", "gegrh"};
  ImGui::SetNextItemWidth(90);
  ImGui::Combo("plan problems in", &app.dialogs.openMode, modes, 5);
  ImGui::SetNextItemWidth(-70);
  const bool enter = ImGui::InputText("##path", app.dialogs.path.data(), app.dialogs.path.size(), ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if ((ImGui::Button("Open") || enter) && app.dialogs.path[0] != '\0') openChosen(app, app.dialogs.path.data());
  ImGui::TextDisabled("%s", app.dialogs.folder.string().c_str());
  ImGui::BeginChild("files", ImVec2(0, -150), true);
  if (ImGui::Selectable("..")) app.dialogs.folder = app.dialogs.folder.parent_path();
  std::vector<std::filesystem::directory_entry> entries;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(app.dialogs.folder, ec)) {
    if (openable(e)) entries.push_back(e);
    if (entries.size() > 2000) break;
  }
  std::sort(entries.begin(), entries.end(), [](const auto& x, const auto& y) { return x.path() < y.path(); });
  if (ec) ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%s", ec.message().c_str());
  for (const auto& e : entries) {
    const bool dir = e.is_directory(ec);
    const std::string name = e.path().filename().string() + (dir ? "/" : "");
    if (ImGui::Selectable(name.c_str(), false, ImGuiSelectableFlags_AllowDoubleClick)) {
      std::snprintf(app.dialogs.path.data(), app.dialogs.path.size(), "%s", e.path().string().c_str());
      if (dir) {
        app.dialogs.folder = e.path();
      } else if (ImGui::IsMouseDoubleClicked(0)) {
        openChosen(app, e.path());
      }
    }
  }
  ImGui::EndChild();
  ImGui::TextDisabled("recent");
  for (const auto& r : doc.recent.items()) {
    if (ImGui::Selectable(r.c_str())) openChosen(app, r);
  }
  ImGui::End();
}

}  // namespace hyposcope::viewer
