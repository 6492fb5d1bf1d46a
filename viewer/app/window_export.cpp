// The export window: the map view as it is shown (panels, camera, layers) to PNG, drawn by the
// same renderer as the window, or to SVG (svg_writer.hpp), at a chosen size.
#include <imgui.h>

#include "viewer_app.hpp"

namespace hyposcope::viewer {

void drawExportWindow(ViewerApp& app) {
  ImGui::SetNextWindowSize(ImVec2(420, 170), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Export", &app.doc.state.windows.exportView)) {
    ImGui::End();
    return;
  }
  ImGui::InputText("file", app.dialogs.exportPath.data(), app.dialogs.exportPath.size());
  ImGui::InputInt("width", &app.dialogs.exportWidth);
  ImGui::InputInt("height", &app.dialogs.exportHeight);
  std::filesystem::path file(app.dialogs.exportPath.data());
  auto run = [&](const char* ext) {
    file.replace_extension(ext);
    const auto r = app.exportView(file, app.dialogs.exportWidth, app.dialogs.exportHeight);
    app.dialogs.exportResult = r ? "wrote " + file.string() : "export failed: " + r.error().message;
    app.doc.inform(r ? Message::Level::Info : Message::Level::Error, app.dialogs.exportResult);
  };
  if (ImGui::Button("PNG")) run(".png");
  ImGui::SameLine();
  if (ImGui::Button("SVG")) run(".svg");
  ImGui::TextWrapped("%s", app.dialogs.exportResult.c_str());
  ImGui::End();
}

}  // namespace hyposcope::viewer
