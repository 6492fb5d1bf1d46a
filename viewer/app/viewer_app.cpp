#include "viewer_app.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "hyposcope/scene/svg_writer.hpp"
#include "inspect.hpp"

namespace hyposcope::viewer {

TiledLayout tiledLayout(float width, float height, float menuBar) {
  TiledLayout t;
  const float top = menuBar, h = std::max(100.0f, height - menuBar);
  const float leftW = std::floor(width * 0.68f), rightW = width - leftW;
  const float mapH = std::floor(h * 0.58f), timelineH = 118.0f;
  t.map = {0, top, leftW, mapH};
  t.timeline = {0, top + mapH, leftW, timelineH};
  t.events = {0, top + mapH + timelineH, leftW, std::max(60.0f, h - mapH - timelineH)};
  const float sH = std::floor(h * 0.36f), nH = std::floor(h * 0.26f), bH = std::floor(h * 0.20f);
  t.search = {leftW, top, rightW, sH};
  t.node = {leftW, top + sH, rightW, nH};
  t.breakpoints = {leftW, top + sH + nH, rightW, bH};
  t.messages = {leftW, top + sH + nH + bH, rightW, h - sH - nH - bH};
  return t;
}

void placeWindow(const WindowRect* tile) {
  if (tile == nullptr) return;
  ImGui::SetNextWindowPos(ImVec2(tile->x, tile->y), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(tile->w, tile->h), ImGuiCond_Always);
}

ViewerApp::ViewerApp(ViewerDocument& d, render::Renderer& r) : doc(d), renderer(r) {
  std::snprintf(dialogs.exportPath.data(), dialogs.exportPath.size(), "%s", "hyposcope_view.png");
  std::error_code ec;
  dialogs.folder = std::filesystem::current_path(ec);
}

void ViewerApp::buildFrame(float displayWidth, float displayHeight) {
  handleKeys();
  drawMenuBar(*this);
  const TiledLayout t = tiledLayout(displayWidth, displayHeight, ImGui::GetFrameHeight());
  const bool tiled = doc.state.windows.autoLayout;
  auto& w = doc.state.windows;
  if (w.map) drawMapWindow(*this, tiled ? &t.map : nullptr);
  if (w.timeline) drawTimelineWindow(*this, tiled ? &t.timeline : nullptr);
  if (w.events) drawEventsWindow(*this, tiled ? &t.events : nullptr);
  if (w.search) drawSearchWindow(*this, tiled ? &t.search : nullptr);
  if (w.node) drawNodeWindow(*this, tiled ? &t.node : nullptr);
  if (w.breakpoints) drawBreakpointsWindow(*this, tiled ? &t.breakpoints : nullptr);
  if (w.messages) drawMessagesWindow(*this, tiled ? &t.messages : nullptr);
  if (w.compare) drawCompareWindow(*this);
  if (w.drive) drawDriveWindow(*this);
  if (w.parameters) drawParametersWindow(*this);
  if (w.exportView) drawExportWindow(*this);
  if (w.openFile) drawOpenWindow(*this);
  if (w.help) drawHelpWindow(*this);
  drawGoToAndBookmarkPopups(*this);
}

namespace {

// GLFW key codes of the named keys (io.KeysDown is indexed by them in Dear ImGui 1.86).
int glfwKeyOf(Key k) {
  switch (k) {
    case Key::Right: return GLFW_KEY_RIGHT;
    case Key::Left: return GLFW_KEY_LEFT;
    case Key::Up: return GLFW_KEY_UP;
    case Key::Down: return GLFW_KEY_DOWN;
    case Key::PageUp: return GLFW_KEY_PAGE_UP;
    case Key::PageDown: return GLFW_KEY_PAGE_DOWN;
    case Key::Home: return GLFW_KEY_HOME;
    case Key::End: return GLFW_KEY_END;
    case Key::Space: return GLFW_KEY_SPACE;
    case Key::Escape: return GLFW_KEY_ESCAPE;
    case Key::F1: return GLFW_KEY_F1;
    case Key::F5: return GLFW_KEY_F5;
    case Key::F9: return GLFW_KEY_F9;
    case Key::N: return GLFW_KEY_N;
    case Key::R: return GLFW_KEY_R;
    case Key::S: return GLFW_KEY_S;
    case Key::E: return GLFW_KEY_E;
    case Key::G: return GLFW_KEY_G;
    case Key::B: return GLFW_KEY_B;
    case Key::F: return GLFW_KEY_F;
    case Key::O: return GLFW_KEY_O;
    case Key::D0: return GLFW_KEY_0;
    case Key::D1: return GLFW_KEY_1;
    case Key::D2: return GLFW_KEY_2;
    case Key::D3: return GLFW_KEY_3;
    case Key::Plus:
    case Key::Minus:
    case Key::Question:
    case Key::BracketRight:
    case Key::BracketLeft: return -1;  // typed characters
  }
  return -1;
}

}  // namespace

void ViewerApp::handleKeys() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  for (const Shortcut& s : shortcuts()) {
    const int code = glfwKeyOf(s.chord.key);
    if (code < 0 || s.chord.shift != io.KeyShift || io.KeyCtrl || io.KeyAlt) continue;
    if (ImGui::IsKeyPressed(code, true)) doc.perform(s.action);
  }
  for (ImWchar c : io.InputQueueCharacters) {
    if (c == '+') doc.perform(Action::Faster);
    if (c == '-') doc.perform(Action::Slower);
    if (c == '?') doc.perform(Action::Help);
    if (c == ']') doc.perform(Action::NextCycle);
    if (c == '[') doc.perform(Action::PreviousCycle);
  }
}

Result<void> ViewerApp::exportView(const std::filesystem::path& file, int width, int height) {
  if (auto ok = checkImageSize(width, height); !ok) return ok;
  auto built = doc.currentScene();
  if (!built) return built.error();
  if (!doc.camera.fitted()) {
    if (const auto b = worldBounds(**built)) doc.camera.fit(*b);
  }
  const Scene s = arrangeScene(**built, doc.camera, doc.layers, width, height);
  const std::string ext = file.extension().string();
  if (ext == ".svg") return writeSvgFile(s, SvgOptions{width, height, true}, file);
  if (ext != ".png") return makeError(ErrorKind::Invalid, file.string() + ": export writes .png or .svg");
  MapCanvas target;
  if (auto r = target.draw(renderer, s, width, height); !r) return r;
  return writePngFile(target.read(), file);
}

nlohmann::json ViewerApp::dump() const {
  using nlohmann::json;
  json j;
  const DebugSession* s = doc.session();
  j["open"] = s != nullptr;
  j["event"] = doc.current();
  j["events"] = s ? s->size() : 0;
  if (s != nullptr) {
    j["mode"] = std::string(modeName(s->mode()));
    j["growing"] = s->status().growing;
    if (s->size() > 0) j["event_kind"] = std::string(eventKindName(s->trace().at(doc.current()).payload));
  }
  const Selection& sel = doc.state.selection;
  j["selection"] = {{"node", sel.node ? json(*sel.node) : json(nullptr)}, {"context", sel.context}};
  if (sel.cell) j["selection"]["cell"] = {sel.cell->x, sel.cell->y};
  json panels = json::array();
  for (const PanelLayout& p : map.layouts) {
    const double s = map.scale;  // canvas pixels per screen pixel
    panels.push_back({{"x", map.originX + p.viewport.x / s}, {"y", map.originY + p.viewport.y / s},
                      {"width", p.viewport.width / s}, {"height", p.viewport.height / s},
                      {"scale", p.transform.scale / s}});
  }
  j["panels"] = panels;
  j["map_error"] = map.error;
  j["layers_hidden"] = doc.layers.hiddenNames();
  j["overlay"] = doc.arrangement.overlay;
  j["node_panel"] = nodeLines;
  j["search_panel"] = searchLines;
  j["status"] = doc.status;
  j["source"] = doc.sourceLabel();
  if (doc.cycle()) {
    j["cycle"] = *doc.cycle();
    j["cycles"] = doc.drive()->cycleCount();
    j["drive_error"] = drive.error;
  }
  json bps = json::array();
  for (const auto& b : doc.breakpoints.items()) bps.push_back(formatBreakpoint(b));
  j["breakpoints"] = bps;
  json msgs = json::array();
  for (const auto& m : doc.messages()) msgs.push_back(m.text);
  j["messages"] = msgs;
  const Palette pal = Palette::paper();
  j["palette"] = {{"solution", {pal.solution.r, pal.solution.g, pal.solution.b}},
                  {"expansions", {pal.expansions.r, pal.expansions.g, pal.expansions.b}}};
  return j;
}

}  // namespace hyposcope::viewer
