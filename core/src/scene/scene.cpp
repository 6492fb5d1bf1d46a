#include "hyposcope/base/overloaded.hpp"
#include "hyposcope/scene/scene.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <utility>

namespace hyposcope {

// ---- Palettes ---------------------------------------------------------------------------------

Palette Palette::paper() {
  Palette p;
  p.background = {255, 255, 255, 255};
  p.expansions = {0, 0, 0, 255};
  p.open = {0, 160, 255, 255};
  p.revised = {140, 90, 40, 255};  // brown: apart from the orange divergence points
  p.invalid = {200, 0, 0, 255};
  p.divergence = {255, 120, 0, 255};
  p.solution = {0, 170, 0, 255};
  p.primarySolution = {220, 0, 0, 255};
  p.secondaryReroute = {220, 0, 220, 255};
  p.singleHypothesis = {220, 0, 220, 255};
  p.multiHypothesis = {0, 60, 255, 255};
  p.everyHypothesis = {230, 159, 0, 255};
  p.start = {0, 60, 255, 255};
  p.goal = {255, 140, 0, 255};
  p.hypothesisTints = {Rgba{0, 170, 0, 255}, Rgba{220, 0, 0, 255}, Rgba{0, 60, 255, 255}};
  return p;
}

Palette Palette::colorBlindSafe() {
  // Okabe & Ito (2008): black, orange, sky blue, bluish green, yellow, blue, vermillion, purple.
  constexpr Rgba kBlack{0, 0, 0, 255}, kOrange{230, 159, 0, 255}, kSky{86, 180, 233, 255},
      kGreen{0, 158, 115, 255}, kYellow{240, 228, 66, 255}, kBlue{0, 114, 178, 255},
      kVermillion{213, 94, 0, 255}, kPurple{204, 121, 167, 255};
  Palette p;
  p.background = {255, 255, 255, 255};
  p.expansions = kBlack;
  p.open = kSky;
  p.revised = kYellow;
  p.invalid = kVermillion;
  p.divergence = kOrange;
  p.solution = kGreen;
  p.primarySolution = kVermillion;
  p.secondaryReroute = kPurple;
  p.singleHypothesis = kOrange;
  p.multiHypothesis = kBlue;
  p.everyHypothesis = kVermillion;  // SH has the orange
  p.start = kBlue;
  p.goal = kOrange;
  p.hypothesisTints = {kGreen, kVermillion, kBlue};
  return p;
}

// ---- Colour maps ------------------------------------------------------------------------------

Rgba costColor(std::uint8_t cost, const ColorMap& map) {
  switch (map.kind) {
    case ColorMapKind::Grey: {
      if (cost == kFreeCost) return {255, 255, 255, 255};
      if (cost == kLethalCost) return {0, 0, 0, 255};
      if (cost == kUnknownCost) return kUnknownGrey;
      // 1 -> 235 (barely grey) ... 253 -> 110 (dark grey, still clearly not lethal black)
      const auto v = static_cast<std::uint8_t>(235 - (cost - 1) * 125 / 252);
      return {v, v, v, 255};
    }
    case ColorMapKind::Tint: {
      if (cost == kFreeCost || cost == kUnknownCost) return map.tint.withAlpha(0);
      if (cost == kLethalCost) return map.tint;
      const int alpha = 40 + (cost - 1) * 150 / 252;
      return map.tint.withAlpha(static_cast<std::uint8_t>(alpha * map.tint.a / 255));
    }
  }
  return {};
}

RgbaImage colorizeCostMap(const CostMap& map, const ColorMap& colorMap, float opacity) {
  std::array<Rgba, 256> lut{};
  const float o = std::clamp(opacity, 0.0f, 1.0f);
  for (int c = 0; c < 256; ++c) {
    Rgba col = costColor(static_cast<std::uint8_t>(c), colorMap);
    col.a = static_cast<std::uint8_t>(std::lround(col.a * o));
    lut[static_cast<std::size_t>(c)] = col;
  }
  RgbaImage img;
  img.width = map.width();
  img.height = map.height();
  img.pixels.resize(static_cast<std::size_t>(img.width) * img.height * 4);
  const auto& cells = map.data();
  for (int row = 0; row < img.height; ++row) {
    const std::size_t src = static_cast<std::size_t>(img.height - 1 - row) * img.width;
    std::uint8_t* dst = img.pixels.data() + static_cast<std::size_t>(row) * img.width * 4;
    for (int x = 0; x < img.width; ++x) {
      const Rgba& c = lut[cells[src + x]];
      dst[4 * x + 0] = c.r;
      dst[4 * x + 1] = c.g;
      dst[4 * x + 2] = c.b;
      dst[4 * x + 3] = c.a;
    }
  }
  return img;
}

// ---- Polylines --------------------------------------------------------------------------------

// Content ids: unique per mutation in this process, 0 reserved for "empty" or "unnamed".
std::uint64_t newContentId() {
  static std::atomic<std::uint64_t> counter{0};
  return counter.fetch_add(1, std::memory_order_relaxed) + 1;
}

PolylineLayer::PolylineLayer(PolylineLayer&& other) noexcept
    : style(std::move(other.style)), data_(std::move(other.data_)), contentId_(std::exchange(other.contentId_, 0)) {}

PolylineLayer& PolylineLayer::operator=(PolylineLayer&& other) noexcept {
  if (this == &other) return *this;
  style = std::move(other.style);
  data_ = std::move(other.data_);
  contentId_ = std::exchange(other.contentId_, 0);
  return *this;
}

PolylineLayer::Storage& PolylineLayer::writable() {
  if (!data_) {
    data_ = std::make_shared<Storage>();
  } else if (data_.use_count() > 1) {
    data_ = std::make_shared<Storage>(*data_);
  }
  return *data_;
}

const std::vector<Point2>& PolylineLayer::points() const {
  static const std::vector<Point2> kNone;
  return data_ ? data_->points : kNone;
}

void PolylineLayer::addPolyline(std::span<const Point2> points) {
  if (data_ && data_->points.size() + points.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw std::length_error("PolylineLayer: more than 2^32 points");
  }
  Storage& s = writable();
  contentId_ = newContentId();
  s.starts.push_back(static_cast<std::uint32_t>(s.points.size()));
  s.points.insert(s.points.end(), points.begin(), points.end());
  if (!s.colors.empty()) s.colors.push_back(style.color);
}

void PolylineLayer::addPolyline(std::span<const Point2> points, Rgba color) {
  Storage& s = writable();
  if (s.colors.empty()) s.colors.assign(s.starts.size(), style.color);
  addPolyline(points);
  data_->colors.back() = color;
}

void PolylineLayer::reserve(std::size_t polylines, std::size_t points) {
  Storage& s = writable();
  s.starts.reserve(polylines);
  s.points.reserve(points);
}

std::span<const Point2> PolylineLayer::polyline(std::size_t i) const {
  if (!data_) throw std::out_of_range("PolylineLayer::polyline: empty layer");
  const std::size_t begin = data_->starts.at(i);
  const std::size_t end = i + 1 < data_->starts.size() ? data_->starts[i + 1] : data_->points.size();
  return {data_->points.data() + begin, end - begin};
}

std::size_t PolylineLayer::segmentCount() const {
  if (!data_) return 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < data_->starts.size(); ++i) {
    const std::size_t len = polyline(i).size();
    n += len > 0 ? len - 1 : 0;
  }
  return n;
}

// ---- Layers and panels ------------------------------------------------------------------------

namespace {

struct BoundsAccumulator {
  Bounds2 b{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
            -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  bool any = false;
  void add(double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    b.minX = std::min(b.minX, x);
    b.minY = std::min(b.minY, y);
    b.maxX = std::max(b.maxX, x);
    b.maxY = std::max(b.maxY, y);
    any = true;
  }
  void add(Point2 p) { add(p.x, p.y); }
  void add(const Bounds2& o) {
    add(o.minX, o.minY);
    add(o.maxX, o.maxY);
  }
};

void addLayerBounds(const Layer& layer, BoundsAccumulator& acc) {
  std::visit(Overloaded{
                 [&](const ImageLayer& l) {
                   if (l.map && !l.map->empty()) acc.add(l.map->worldBounds());
                 },
                 [&](const PolylineLayer& l) {
                   for (const Point2& p : l.points()) acc.add(p);
                 },
                 [&](const PointLayer& l) {
                   for (const Marker& m : l.markers) acc.add(m.position);
                 },
                 [&](const PolygonLayer& l) {
                   for (const Polygon& poly : l.polygons)
                     for (const Point2& p : poly.points) acc.add(p);
                 },
                 [&](const TextLayer& l) {
                   for (const TextLabel& t : l.labels) acc.add(t.anchor);
                 },
             },
             layer.content);
}

}  // namespace

std::size_t primitiveCount(const Layer& layer) {
  return std::visit(Overloaded{
                        [](const ImageLayer& l) -> std::size_t { return l.map ? 1 : 0; },
                        [](const PolylineLayer& l) -> std::size_t { return l.polylineCount(); },
                        [](const PointLayer& l) -> std::size_t { return l.markers.size(); },
                        [](const PolygonLayer& l) -> std::size_t { return l.polygons.size(); },
                        [](const TextLayer& l) -> std::size_t { return l.labels.size(); },
                    },
                    layer.content);
}

Layer* Panel::findLayer(std::string_view path) {
  for (Layer& l : layers)
    if (l.path == path) return &l;
  return nullptr;
}

const Layer* Panel::findLayer(std::string_view path) const {
  for (const Layer& l : layers)
    if (l.path == path) return &l;
  return nullptr;
}

bool layerPathUnder(std::string_view path, std::string_view prefix) {
  if (path.size() < prefix.size() || path.substr(0, prefix.size()) != prefix) return false;
  return path.size() == prefix.size() || prefix.empty() || path[prefix.size()] == '/';
}

std::optional<Bounds2> worldBounds(const Panel& panel) {
  BoundsAccumulator acc;
  for (const Layer& l : panel.layers)
    if (l.visible) addLayerBounds(l, acc);
  if (!acc.any) return std::nullopt;
  return acc.b;
}

std::optional<Bounds2> worldBounds(const Scene& scene) {
  BoundsAccumulator acc;
  for (const Panel& p : scene.panels)
    if (auto b = worldBounds(p)) acc.add(*b);
  if (!acc.any) return std::nullopt;
  return acc.b;
}

// ---- Layout -----------------------------------------------------------------------------------

ViewTransform fitRegion(const Bounds2& region, const PixelRect& viewport) {
  const double rw = std::max(region.maxX - region.minX, 1e-9);
  const double rh = std::max(region.maxY - region.minY, 1e-9);
  const double s = std::max(std::min(viewport.width / rw, viewport.height / rh), 1e-12);
  const double left = viewport.x + (viewport.width - rw * s) / 2.0;
  const double top = viewport.y + (viewport.height - rh * s) / 2.0;
  return {s, left - region.minX * s, top + region.maxY * s};
}

Bounds2 grownToAspect(const Bounds2& region, const PixelRect& viewport) {
  if (!(viewport.width > 0.0 && viewport.height > 0.0)) return region;
  const double aspect = viewport.width / viewport.height;
  const double cx = (region.minX + region.maxX) / 2.0, cy = (region.minY + region.maxY) / 2.0;
  double w = region.maxX - region.minX, h = region.maxY - region.minY;
  if (w < h * aspect) w = h * aspect;
  else h = w / aspect;
  return {cx - w / 2.0, cy - h / 2.0, cx + w / 2.0, cy + h / 2.0};
}

namespace {
Bounds2 panelRegion(const Panel& panel) {
  Bounds2 r = panel.region ? *panel.region : worldBounds(panel).value_or(Bounds2{0.0, 0.0, 1.0, 1.0});
  if (!(r.maxX - r.minX > 0.0)) { r.minX -= 0.5; r.maxX += 0.5; }
  if (!(r.maxY - r.minY > 0.0)) { r.minY -= 0.5; r.maxY += 0.5; }
  return r;
}
}  // namespace

Result<void> checkImageSize(int width, int height) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width < 1 || height < 1) {
    return makeError(ErrorKind::Invalid, "image size " + size + ": expected at least 1 pixel per side");
  }
  if (width > kMaxImageSide || height > kMaxImageSide) {
    return makeError(ErrorKind::TooLarge, "image size " + size + " exceeds the limit of " +
                                              std::to_string(kMaxImageSide) + " pixels per side");
  }
  return {};
}

std::vector<PanelLayout> layoutPanels(const Scene& scene, int width, int height) {
  std::vector<PanelLayout> out;
  const int n = static_cast<int>(scene.panels.size());
  if (n == 0 || width <= 0 || height <= 0) return out;
  const int cols = scene.layout.columns > 0 ? std::min(scene.layout.columns, n) : n;
  const int rows = (n + cols - 1) / cols;
  const double cellW = static_cast<double>(width) / cols;
  const double cellH = static_cast<double>(height) / rows;
  const double m = std::max(0, scene.layout.marginPx);
  for (int i = 0; i < n; ++i) {
    const Panel& panel = scene.panels[static_cast<std::size_t>(i)];
    PanelLayout l;
    l.cell = {(i % cols) * cellW, (i / cols) * cellH, cellW, cellH};
    const double titleH = panel.title.empty() ? 0.0 : std::max(0, scene.layout.titlePx);
    l.title = {l.cell.x + m, l.cell.y + m, std::max(0.0, cellW - 2 * m), titleH};
    const PixelRect area{l.cell.x + m, l.cell.y + m + titleH, std::max(1.0, cellW - 2 * m),
                         std::max(1.0, cellH - 2 * m - titleH)};
    l.region = panelRegion(panel);
    if (scene.layout.fillArea) l.region = grownToAspect(l.region, area);
    l.transform = fitRegion(l.region, area);
    const auto tl = l.transform.toPixel(l.region.minX, l.region.maxY);
    const auto br = l.transform.toPixel(l.region.maxX, l.region.minY);
    l.viewport = {tl[0], tl[1], br[0] - tl[0], br[1] - tl[1]};
    out.push_back(l);
  }
  return out;
}

ScaleBarLayout scaleBarLayout(const PanelLayout& panel, float textPx) {
  ScaleBarLayout s;
  const double targetM = panel.viewport.width / 5.0 / panel.transform.scale;
  const double decade = std::pow(10.0, std::floor(std::log10(std::max(targetM, 1e-9))));
  double len = decade;
  for (double f : {2.0, 5.0})
    if (f * decade <= targetM) len = f * decade;
  s.lengthM = len;
  const double px = len * panel.transform.scale;
  s.from = {panel.viewport.x + 10.0, panel.viewport.y + panel.viewport.height - 10.0};
  s.to = {s.from[0] + px, s.from[1]};
  char buf[32];
  if (len >= 1000.0) std::snprintf(buf, sizeof buf, "%g km", len / 1000.0);
  else std::snprintf(buf, sizeof buf, "%g m", len);
  s.label = buf;
  const double textH = textHeightPx(textPx);
  s.labelTopLeft = {s.from[0], s.from[1] - 6 - textH};
  // Padding of 4 px around the label, the bar (2 px thick) and its 4 px end ticks.
  constexpr double kPad = 4.0;
  const double x0 = s.from[0] - kPad;
  const double x1 = std::max(s.to[0], s.from[0] + textWidthPx(s.label, textPx)) + kPad;
  const double y0 = s.labelTopLeft[1] - kPad;
  const double y1 = s.from[1] + 1.0 + kPad;
  s.box = {x0, y0, x1 - x0, y1 - y0};
  return s;
}

namespace {
// Points of the panel's visible lines and markers (a marker counts once per pixel of its radius,
// so covering the start or goal weighs like covering a stretch of path) inside `box`.
std::size_t coveredPrimitives(const Panel& panel, const ViewTransform& t, const PixelRect& box) {
  std::size_t n = 0;
  for (const Layer& layer : panel.layers) {
    if (!layer.visible || layer.role == LayerRole::Tree) continue;
    if (const auto* lines = std::get_if<PolylineLayer>(&layer.content)) {
      for (const Point2& q : lines->points()) {
        const auto px = t.toPixel(q);
        n += box.contains(px[0], px[1]) ? 1 : 0;
      }
    } else if (const auto* points = std::get_if<PointLayer>(&layer.content)) {
      for (const Marker& m : points->markers) {
        const auto px = t.toPixel(m.position);
        const double r = m.radiusPx;
        const PixelRect grown{box.x - r, box.y - r, box.width + 2 * r, box.height + 2 * r};
        if (grown.contains(px[0], px[1])) n += 1 + static_cast<std::size_t>(r);
      }
    } else if (const auto* polys = std::get_if<PolygonLayer>(&layer.content)) {
      for (const Polygon& poly : polys->polygons) {
        for (const Point2& q : poly.points) {
          const auto px = t.toPixel(q);
          n += box.contains(px[0], px[1]) ? 1 : 0;
        }
      }
    }
  }
  return n;
}
}  // namespace

std::optional<LegendLayout> legendLayout(const Scene& scene, const std::vector<PanelLayout>& panels) {
  if (!scene.legend.visible || scene.legend.entries.empty() || panels.empty()) return std::nullopt;
  const PixelRect& vp = panels.back().viewport;
  const float size = scene.layout.textPx;
  const double pad = 6.0, swatchW = 18.0, gap = 6.0;
  const double rowH = std::max(textHeightPx(size), 10.0) + 4.0;
  double maxText = 0.0;
  for (const LegendEntry& e : scene.legend.entries) maxText = std::max(maxText, textWidthPx(e.label, size));
  LegendLayout l;
  const double w = pad + swatchW + gap + maxText + pad;
  const double h = 2 * pad + rowH * static_cast<double>(scene.legend.entries.size()) - 4.0;
  auto boxAt = [&](LegendCorner c) {
    const bool right = c == LegendCorner::TopRight || c == LegendCorner::BottomRight;
    const bool bottom = c == LegendCorner::BottomRight || c == LegendCorner::BottomLeft;
    return PixelRect{right ? vp.x + vp.width - w - 6.0 : vp.x + 6.0, bottom ? vp.y + vp.height - h - 6.0 : vp.y + 6.0, w, h};
  };
  LegendCorner corner = scene.legend.corner;
  if (corner == LegendCorner::Auto) {
    corner = LegendCorner::TopRight;
    std::size_t least = std::numeric_limits<std::size_t>::max();
    for (LegendCorner c : {LegendCorner::TopRight, LegendCorner::TopLeft, LegendCorner::BottomRight, LegendCorner::BottomLeft}) {
      if (c == LegendCorner::BottomLeft && scene.panels.back().scaleBar) continue;
      const std::size_t covered = coveredPrimitives(scene.panels.back(), panels.back().transform, boxAt(c));
      if (covered < least) {
        least = covered;
        corner = c;
      }
    }
  }
  l.box = boxAt(corner);
  for (std::size_t i = 0; i < scene.legend.entries.size(); ++i) {
    const double y = l.box.y + pad + rowH * static_cast<double>(i);
    const double th = textHeightPx(size);
    l.rows.push_back({{l.box.x + pad, y, swatchW, th}, {l.box.x + pad + swatchW + gap, y}});
  }
  return l;
}

std::array<double, 2> labelTopLeft(const TextLabel& label, const ViewTransform& t) {
  const auto p = t.toPixel(label.anchor);
  const double w = textWidthPx(label.text, label.sizePx);
  double x = p[0] + label.offsetXPx;
  if (label.align == TextAlign::Center) x -= w / 2.0;
  if (label.align == TextAlign::Right) x -= w;
  return {x, p[1] + label.offsetYPx - textHeightPx(label.sizePx) / 2.0};
}

}  // namespace hyposcope
