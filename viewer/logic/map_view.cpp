#include "map_view.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace hyposcope::viewer {

void MapCamera::fit(const Bounds2& content) {
  content_ = content;
  userMoved_ = false;
}

std::pair<Eigen::Vector2d, double> MapCamera::view(double aspect) const {
  if (!(aspect > 0.0) || !std::isfinite(aspect)) aspect = 1.0;
  if (content_ && !userMoved_) {
    const Eigen::Vector2d lo(content_->minX, content_->minY), hi(content_->maxX, content_->maxY);
    const Eigen::Vector2d half = (0.5 * (hi - lo)).cwiseMax(1e-3);
    return {0.5 * (lo + hi), 1.05 * std::max(half.y(), half.x() / aspect)};
  }
  return {center_, halfHeight_};
}

Bounds2 MapCamera::region(double aspect) const {
  if (!(aspect > 0.0) || !std::isfinite(aspect)) aspect = 1.0;
  lastAspect_ = aspect;
  const auto [c, hh] = view(aspect);
  const Eigen::Vector2d half(hh * aspect, hh);
  const Eigen::Vector2d lo = c - half, hi = c + half;
  return {lo.x(), lo.y(), hi.x(), hi.y()};
}

void MapCamera::takeOver() {
  if (userMoved_) return;
  std::tie(center_, halfHeight_) = view(lastAspect_);
  userMoved_ = true;
}

void MapCamera::pan(Eigen::Vector2d pixelDelta, double pixelsPerMetre) {
  if (!(pixelsPerMetre > 0.0)) return;
  takeOver();
  // Pixel y runs down, world y up.
  center_ -= Eigen::Vector2d(pixelDelta.x(), -pixelDelta.y()) / pixelsPerMetre;
}

void MapCamera::zoomAt(Eigen::Vector2d anchor, double factor) {
  if (!(factor > 0.0) || !std::isfinite(factor)) return;
  takeOver();
  const double next = std::clamp(halfHeight_ / factor, 0.05, 1.0e6);
  const double applied = halfHeight_ / next;
  center_ = anchor + (center_ - anchor) / applied;
  halfHeight_ = next;
}

double panelAreaAspect(const Scene& scene, std::size_t p, int width, int height) {
  const int n = static_cast<int>(scene.panels.size());
  if (n == 0 || p >= scene.panels.size() || width <= 0 || height <= 0) return 1.0;
  const int cols = scene.layout.columns > 0 ? std::min(scene.layout.columns, n) : n;
  const int rows = (n + cols - 1) / cols;
  const double m = std::max(0, scene.layout.marginPx);
  const double title = scene.panels[p].title.empty() ? 0.0 : std::max(0, scene.layout.titlePx);
  const double w = std::max(1.0, static_cast<double>(width) / cols - 2 * m);
  const double h = std::max(1.0, static_cast<double>(height) / rows - 2 * m - title);
  return w / h;
}

Eigen::Affine2d toAffine(const ViewTransform& t) {
  Eigen::Affine2d a = Eigen::Affine2d::Identity();
  a.linear() << t.scale, 0.0, 0.0, -t.scale;
  a.translation() << t.offsetX, t.offsetY;
  return a;
}

std::vector<ScenePanelSpec> panelSpecs(std::uint32_t hypotheses, const PanelArrangement& a) {
  const std::uint32_t n = std::clamp<std::uint32_t>(hypotheses, 1, 3);
  std::vector<ScenePanelSpec> out;
  if (a.overlay) {
    ScenePanelSpec p;
    for (std::uint32_t h = 0; h < n; ++h) p.hypotheses.push_back(h);
    p.title = n > 1 ? "overlaid" : "";
    out.push_back(p);
    return out;
  }
  // Short titles: the renderer's font does not shrink, and three panels share the width.
  static constexpr const char* kTitles[] = {"primary (h0)", "secondary (h1)", "tertiary (h2)"};
  for (std::uint32_t h = 0; h < n; ++h) {
    if (a.only && *a.only != h) continue;
    out.push_back({{h}, kTitles[h]});
  }
  if (out.empty()) out.push_back({{0}, kTitles[0]});  // "3" on a two-hypothesis trace shows the first
  return out;
}

bool LayerVisibility::set(std::string_view kind, bool on) {
  if (kind == "legend") {
    legend = on;
    return true;
  }
  const auto i = traceLayerKindIndex(kind);
  if (!i) return false;
  shown[*i] = on;
  return true;
}

std::vector<std::string> LayerVisibility::hiddenNames() const {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < shown.size(); ++i) {
    if (!shown[i]) out.emplace_back(kTraceLayerKinds[i].name);
  }
  return out;  // the legend is not a layer kind: arrangeScene() hides it
}

Scene arrangeScene(const Scene& built, const MapCamera& camera, const LayerVisibility& layers, int width, int height) {
  Scene s = built;
  s.legend.visible = s.legend.visible && layers.legend;
  if (s.panels.empty() || width <= 0 || height <= 0) return s;
  for (std::size_t p = 0; p < s.panels.size(); ++p) {
    if (camera.fitted()) s.panels[p].region = camera.region(panelAreaAspect(s, p, width, height));
    // Maps "panel<p>/maps/h<k>": the k-th map of the panel takes hypothesis k's opacity.
    for (Layer& l : s.panels[p].layers) {
      auto* img = std::get_if<ImageLayer>(&l.content);
      if (img == nullptr) continue;
      const auto pos = l.path.rfind("/h");
      if (pos == std::string::npos) continue;
      const int h = std::atoi(l.path.c_str() + pos + 2);
      if (h >= 0 && h < 3) img->opacity = layers.mapOpacity[static_cast<std::size_t>(h)];
    }
  }
  return s;
}

std::optional<PanelHit> pickPanel(const std::vector<PanelLayout>& layouts, double x, double y) {
  for (std::size_t p = 0; p < layouts.size(); ++p) {
    if (!layouts[p].viewport.contains(x, y)) continue;
    const Eigen::Vector2d w = toAffine(layouts[p].transform).inverse() * Eigen::Vector2d(x, y);
    return PanelHit{p, {w.x(), w.y()}};
  }
  return std::nullopt;
}

}  // namespace hyposcope::viewer
