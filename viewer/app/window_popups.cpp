// The small dialogs of G (go to event number) and B (bookmark the current event).
#include <imgui.h>

#include "viewer_app.hpp"

namespace hyposcope::viewer {

void drawGoToAndBookmarkPopups(ViewerApp& app) {
  ViewerDocument& doc = app.doc;
  auto& w = doc.state.windows;
  if (w.goTo) {
    ImGui::SetNextWindowSize(ImVec2(320, 0), ImGuiCond_Always);
    if (ImGui::Begin("Go to event", &w.goTo, ImGuiWindowFlags_NoCollapse)) {
      if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
      if (ImGui::InputText("event", app.dialogs.goTo.data(), app.dialogs.goTo.size(), ImGuiInputTextFlags_EnterReturnsTrue)) {
        const auto k = parseEventNumber(app.dialogs.goTo.data(), doc.session() ? doc.session()->size() : 0);
        if (k) {
          doc.moveTo(*k);
          w.goTo = false;
        } else {
          doc.status = k.error().message;
        }
      }
      ImGui::TextDisabled("%s", doc.status.c_str());
    }
    ImGui::End();
  }
  if (w.bookmark) {
    ImGui::SetNextWindowSize(ImVec2(320, 0), ImGuiCond_Always);
    if (ImGui::Begin("Bookmark", &w.bookmark, ImGuiWindowFlags_NoCollapse)) {
      if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
      ImGui::Text("event %llu", static_cast<unsigned long long>(doc.current()));
      if (ImGui::InputText("name", app.dialogs.bookmark.data(), app.dialogs.bookmark.size(), ImGuiInputTextFlags_EnterReturnsTrue)) {
        if (doc.setBookmark(app.dialogs.bookmark.data())) {
          app.dialogs.bookmark[0] = '\0';
          w.bookmark = false;
        }
      }
    }
    ImGui::End();
  }
}

}  // namespace hyposcope::viewer
