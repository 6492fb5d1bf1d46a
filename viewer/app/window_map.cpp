// The map window: the scene of the current event drawn by the shared renderer into a canvas,
// with pan (drag), zoom (wheel, about the cursor), fit, panel arrangement, layer toggles, hover
// details, click to select, and the cursor's world position and cost in every map.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
#include <imgui.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "inspect.hpp"
#include "viewer_app.hpp"

namespace hyposcope::viewer {
namespace {

constexpr Rgba kSelectionColor{255, 140, 0, 255};  // the selected node and its back-pointer chain
constexpr double kSettleSeconds = 0.25;  // still this long: the full scene at full size
constexpr double kDrawBudgetMs = 15.0;   // what a moving canvas draw may cost

std::vector<Point2> nodePoints(const DebugSession& s, const std::vector<NodeId>& nodes, ContextId c) {
  std::vector<Point2> out;
  const auto source = s.sceneSource();
  if (!source) return out;
  for (NodeId n : nodes) {
    if (const auto st = s.replay().createdNodeState(n, c)) out.push_back(source->position(*st));
  }
  return out;
}

// The selected node, its back-pointer chain and, in each panel, its hypotheses' paths to it.
void addSelectionLayers(ViewerDocument& doc, Scene& scene) {
  const DebugSession* s = doc.session();
  const TraceState* st = doc.currentState();
  const auto node = doc.state.selection.node;
  const ContextId c = doc.state.selection.context;
  if (s == nullptr || st == nullptr || !node || !st->hasContext(c) || *node >= st->nodeCount(c)) return;
  const auto chain = nodePoints(*s, st->pathTo(*node, c), c);
  const auto self = nodePoints(*s, {*node}, c);
  if (self.empty()) return;
  const Palette pal = Palette::paper();
  for (std::size_t p = 0; p < scene.panels.size(); ++p) {
    Panel& panel = scene.panels[p];
    // Each hypothesis shown in this panel: its path up to the node, when the node lies on it.
    for (std::uint32_t h = 0; h < s->hypothesisCount() && c == 0; ++h) {
      const auto path = st->hypothesisPath(h);
      if (!path) continue;
      const auto it = std::find(path->prefix.begin(), path->prefix.end(), *node);
      if (it == path->prefix.end()) continue;
      PolylineLayer l;
      l.style = {pal.hypothesisTint(h).withAlpha(200), 5.0f, std::nullopt};
      const auto pts = nodePoints(*s, std::vector<NodeId>(path->prefix.begin(), it + 1), 0);
      l.addPolyline(pts);
      panel.layers.push_back({"selection/hypothesis_path/h" + std::to_string(h), true, std::move(l), LayerRole::Content});
    }
    PolylineLayer chainLayer;
    chainLayer.style = {kSelectionColor, 2.5f, std::nullopt};
    chainLayer.addPolyline(chain);
    panel.layers.push_back({"selection/chain", true, std::move(chainLayer), LayerRole::Content});
    PointLayer mark;
    mark.markers.push_back({self[0], 7.0f, kSelectionColor.withAlpha(90), MarkerShape::Circle, kSelectionColor, 2.0f});
    panel.layers.push_back({"selection/node", true, std::move(mark), LayerRole::Content});
    TextLayer label;
    label.labels.push_back({self[0], "node " + std::to_string(*node), {0, 0, 0, 255}, 14.0f, TextAlign::Left, 10.0f, -18.0f});
    panel.layers.push_back({"selection/label", true, std::move(label), LayerRole::Content});
  }
}

void drawToolbar(ViewerDocument& doc) {
  if (ImGui::Button("Fit (F)")) doc.camera.forget();
  ImGui::SameLine();
  bool overlay = doc.arrangement.overlay;
  if (ImGui::Checkbox("Overlay (O)", &overlay)) doc.perform(Action::ToggleOverlay);
  ImGui::SameLine();
  const std::uint32_t hyps = doc.session() ? std::min<std::uint32_t>(3, doc.session()->hypothesisCount()) : 1;
  int only = doc.arrangement.only ? static_cast<int>(*doc.arrangement.only) + 1 : 0;
  ImGui::SetNextItemWidth(90);
  const char* names[] = {"all panels", "panel 1", "panel 2", "panel 3"};
  if (ImGui::Combo("##panels", &only, names, static_cast<int>(hyps) + 1)) {
    doc.perform(only == 0 ? Action::ShowAllPanels : static_cast<Action>(static_cast<int>(Action::ShowPanel1) + only - 1));
  }
  ImGui::SameLine();
  if (ImGui::Button("Layers")) ImGui::OpenPopup("layers");
  if (ImGui::BeginPopup("layers")) {
    for (std::size_t i = 0; i < kTraceLayerKinds.size(); ++i) {
      bool on = doc.layers.shown[i];
      if (ImGui::Checkbox(std::string(kTraceLayerKinds[i].name).c_str(), &on)) doc.layers.shown[i] = on;
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", std::string(kTraceLayerKinds[i].description).c_str());
    }
    ImGui::Checkbox("legend", &doc.layers.legend);
    ImGui::Separator();
    ImGui::TextUnformatted("map opacity");
    const char* hn[] = {"primary", "secondary", "tertiary"};
    for (int h = 0; h < 3; ++h) ImGui::SliderFloat(hn[h], &doc.layers.mapOpacity[h], 0.0f, 1.0f);
    ImGui::EndPopup();
  }
}

void drawReadout(ViewerApp& app) {
  const Selection& sel = app.doc.state.selection;
  const DebugSession* s = app.doc.session();
  if (!sel.cursorWorld || s == nullptr || s->problem() == nullptr) {
    ImGui::TextDisabled("move the cursor over the map: world position and cost in each map");
    return;
  }
  char buf[256];
  int n = std::snprintf(buf, sizeof buf, "x %.2f  y %.2f m ", sel.cursorWorld->x, sel.cursorWorld->y);
  const auto& world = s->problem()->world;
  for (std::size_t h = 0; h < world.size() && n < 200; ++h) {
    const auto cost = world.at(h).costAt(sel.cursorWorld->x, sel.cursorWorld->y);
    n += std::snprintf(buf + n, sizeof buf - n, "  h%zu %s", h, cost ? std::to_string(*cost).c_str() : "-");
  }
  if (const auto cell = s->cellAt(*sel.cursorWorld)) {
    std::snprintf(buf + n, sizeof buf - n, "   cell (%d, %d)", cell->x, cell->y);
  }
  ImGui::TextUnformatted(buf);
}

void handleMouse(ViewerApp& app, ImVec2 origin) {
  ViewerDocument& doc = app.doc;
  const ImGuiIO& io = ImGui::GetIO();
  const double mx = (io.MousePos.x - origin.x) * app.map.scale, my = (io.MousePos.y - origin.y) * app.map.scale;
  const auto hit = pickPanel(app.map.layouts, mx, my);
  Selection& sel = doc.state.selection;
  sel.hovered.reset();
  if (!hit) {
    sel.cursorWorld.reset();
    return;
  }
  sel.cursorWorld = hit->world;
  sel.cursorPanel = hit->panel;
  // Pixels per metre on the screen (the canvas may be drawn smaller than it is shown).
  const double scale = app.map.layouts[hit->panel].transform.scale / app.map.scale;
  const Eigen::Vector2d world(hit->world.x, hit->world.y);
  if (io.MouseWheel != 0.0f) doc.camera.zoomAt(world, std::pow(1.2, io.MouseWheel));
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Left, 2.0f)) doc.camera.pan({io.MouseDelta.x, io.MouseDelta.y}, scale);
  if (ImGui::IsMouseReleased(ImGuiMouseButton_Left) && ImGui::GetMouseDragDelta(ImGuiMouseButton_Left, 2.0f).x == 0.0f &&
      ImGui::GetMouseDragDelta(ImGuiMouseButton_Left, 2.0f).y == 0.0f) {
    doc.selectAt(hit->world, 10.0 / scale);
  }
  if (ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
    if (doc.session() != nullptr) {
      if (const auto c = doc.session()->cellAt(hit->world)) sel.cell = *c;
    }
    ImGui::OpenPopup("cell");
  }
  const DebugSession* s = doc.session();
  const TraceState* st = doc.currentState();
  if (s == nullptr || st == nullptr) return;
  PickOptions o;
  o.maxDistance = 8.0 / scale;
  o.context = st->activeContext();
  if (const auto n = s->nodeNear(doc.current(), hit->world, o)) {
    sel.hovered = *n;
    ImGui::BeginTooltip();
    for (const auto& line : nodeInfoLines(*s, *st, *n, o.context)) ImGui::TextUnformatted(line.c_str());
    ImGui::EndTooltip();
  }
}

void drawCellPopup(ViewerDocument& doc) {
  if (!ImGui::BeginPopup("cell")) return;
  const auto& cell = doc.state.selection.cell;
  if (cell) {
    ImGui::Text("cell (%d, %d)", cell->x, cell->y);
    if (ImGui::MenuItem("Break on this cell")) doc.breakpoints.add(Breakpoint::onCell(*cell));
    if (ImGui::MenuItem("Next event touching it") && doc.session()) {
      if (const auto k = doc.session()->nextTouchingCell(doc.current(), *cell)) doc.moveTo(*k);
    }
  } else {
    ImGui::TextDisabled("no lattice cell here");
  }
  ImGui::EndPopup();
}

}  // namespace

void drawMapWindow(ViewerApp& app, const WindowRect* tile) {
  placeWindow(tile);
  ViewerDocument& doc = app.doc;
  // No background: the canvas covers nearly all of it, and on llvmpipe every blended pixel counts;
  // the frame is cleared to the windows' background colour.
  constexpr ImGuiWindowFlags kFlags =
      ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoBackground;
  if (!ImGui::Begin("Map", &doc.state.windows.map, kFlags)) {
    ImGui::End();
    return;
  }
  drawToolbar(doc);
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const int w = std::max(16, static_cast<int>(avail.x));
  const int h = std::max(16, static_cast<int>(avail.y - ImGui::GetTextLineHeightWithSpacing()));
  MapWindowState& m = app.map;
  const double now = ImGui::GetTime();
  if (doc.current() != m.lastEvent) m.lastEvent = doc.current(), m.lastMove = now;
  const bool moving = m.adaptive && (doc.playback.playing() || now - m.lastMove < kSettleSeconds);
  auto built = doc.currentScene(moving);
  if (!built) {
    m.layouts.clear();
    m.error = built.error().message;
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.55f, 0.45f, 1.0f));
    ImGui::TextWrapped("%s", m.error.c_str());
    ImGui::PopStyleColor();
    ImGui::End();
    return;
  }
  m.error.clear();
  if (!doc.camera.fitted()) {
    if (const auto b = worldBounds(**built)) doc.camera.fit(*b);
  }
  if (!moving) {
    m.scale = 1.0;
  } else if (m.drawMs > kDrawBudgetMs) {
    m.scale = std::max(0.35, m.scale * std::sqrt(kDrawBudgetMs / m.drawMs));
  } else if (m.drawMs < 0.5 * kDrawBudgetMs) {
    m.scale = std::min(1.0, m.scale * 1.15);
  }
  // The canvas size in steps of 2^(-1/4): while it holds, the view holds, and the renderer extends
  // its cached tree masks instead of rasterising the whole tree again for a slightly other size.
  const double stepScale = std::pow(2.0, std::round(4.0 * std::log2(m.scale)) / 4.0);
  const int cw = std::max(16, static_cast<int>(w * stepScale)), ch = std::max(16, static_cast<int>(h * stepScale));
  // Draw only when something the canvas shows changed.
  char key[256];
  const auto region = doc.camera.region(panelAreaAspect(**built, 0, cw, ch));
  std::snprintf(key, sizeof key, "%llu %d %d %.9g %.9g %.9g %.9g %d %u %d %d %.3g %.3g %.3g %d",
                static_cast<unsigned long long>(doc.sceneVersion()), cw, ch, region.minX, region.minY, region.maxX,
                region.maxY, doc.state.selection.node ? static_cast<int>(*doc.state.selection.node) : -1,
                doc.state.selection.context, static_cast<int>(moving), static_cast<int>(doc.layers.legend),
                doc.layers.mapOpacity[0], doc.layers.mapOpacity[1], doc.layers.mapOpacity[2],
                static_cast<int>(doc.layers.hiddenNames().size()));
  if (m.drawnKey != key || m.canvas.texture() == 0) {
    m.shown = arrangeScene(**built, doc.camera, doc.layers, cw, ch);
    addSelectionLayers(doc, m.shown);
    const auto t0 = std::chrono::steady_clock::now();
    if (auto r = m.canvas.draw(app.renderer, m.shown, cw, ch); !r) {
      m.error = r.error().message;
      m.drawnKey.clear();
      ImGui::TextWrapped("cannot draw: %s", m.error.c_str());
      ImGui::End();
      return;
    }
    if (moving) glFinish();  // the draw's true cost steers the scale
    m.drawMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    m.layouts = layoutPanels(m.shown, cw, ch);
    m.drawnKey = key;
  }
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  m.originX = origin.x;
  m.originY = origin.y;
  m.canvas.show(static_cast<float>(w), static_cast<float>(h));
  if (ImGui::IsItemHovered()) {
    handleMouse(app, origin);
  } else {
    doc.state.selection.cursorWorld.reset();
  }
  drawCellPopup(doc);
  drawReadout(app);
  ImGui::End();
}

}  // namespace hyposcope::viewer
