// The messages window: what opening, planning and exporting said, errors in red. Bad input shows
// here, never as a crash.
#include <imgui.h>

#include "viewer_app.hpp"

namespace hyposcope::viewer {

void drawMessagesWindow(ViewerApp& app, const WindowRect* tile) {
  placeWindow(tile);
  if (!ImGui::Begin("Messages", &app.doc.state.windows.messages)) {
    ImGui::End();
    return;
  }
  if (ImGui::SmallButton("clear")) app.doc.clearMessages();
  ImGui::BeginChild("log");
  for (const Message& m : app.doc.messages()) {
    const ImVec4 colour = m.level == Message::Level::Error     ? ImVec4(1.0f, 0.45f, 0.4f, 1.0f)
                          : m.level == Message::Level::Warning ? ImVec4(1.0f, 0.8f, 0.4f, 1.0f)
                                                               : ImVec4(0.8f, 0.85f, 0.9f, 1.0f);
    ImGui::PushStyleColor(ImGuiCol_Text, colour);
    ImGui::TextWrapped("%s", m.text.c_str());
    ImGui::PopStyleColor();
  }
  if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY()) ImGui::SetScrollHereY(1.0f);
  ImGui::EndChild();
  ImGui::End();
}

}  // namespace hyposcope::viewer
