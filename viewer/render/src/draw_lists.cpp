#include "draw_lists.hpp"

#include <algorithm>
#include <cmath>

#include "font5x7.hpp"
#include "hyposcope/render/geometry.hpp"

namespace hyposcope::render {

void appendSegment(std::array<double, 2> a, std::array<double, 2> b, float widthPx, Rgba color,
                   std::vector<SegmentInstance>& out) {
  out.push_back({static_cast<float>(a[0]), static_cast<float>(a[1]), static_cast<float>(b[0]),
                 static_cast<float>(b[1]), 0.0f, std::max(widthPx, 1.0f) / 2.0f, rgba8(color)});
}

void appendPolylines(const PolylineLayer& layer, const ViewTransform& t, std::vector<SegmentInstance>& out) {
  out.reserve(out.size() + layer.points().size());
  const float hw = std::max(layer.style.widthPx, 1.0f) / 2.0f;
  for (std::size_t i = 0; i < layer.polylineCount(); ++i) {
    const auto pts = layer.polyline(i);
    if (pts.size() < 2) continue;
    const Rgba8 col = rgba8(layer.color(i));
    double dist = 0.0;
    auto prev = t.toPixel(pts[0]);
    for (std::size_t k = 1; k < pts.size(); ++k) {
      const auto cur = t.toPixel(pts[k]);
      out.push_back({static_cast<float>(prev[0]), static_cast<float>(prev[1]), static_cast<float>(cur[0]),
                     static_cast<float>(cur[1]), static_cast<float>(dist), hw, col});
      dist += std::hypot(cur[0] - prev[0], cur[1] - prev[1]);
      prev = cur;
    }
  }
}

void expandSegments(const std::vector<SegmentInstance>& segs, std::vector<LineVertex>& out) {
  out.resize(segs.size() * 4);
  LineVertex* v = out.data();
  for (const SegmentInstance& s : segs) {
    float dx = s.x1 - s.x0, dy = s.y1 - s.y0;
    const float len = std::sqrt(dx * dx + dy * dy);
    if (len > 1e-4f) {
      dx /= len;
      dy /= len;
    } else {
      dx = 1.0f;
      dy = 0.0f;
    }
    const float hw = s.halfWidth;
    const float nx = -dy * hw, ny = dx * hw, ex = dx * hw, ey = dy * hw;
    const float a = s.dist0 - hw, b = s.dist0 + len + hw;
    *v++ = {s.x0 - ex - nx, s.y0 - ey - ny, a, s.color};
    *v++ = {s.x0 - ex + nx, s.y0 - ey + ny, a, s.color};
    *v++ = {s.x1 + ex - nx, s.y1 + ey - ny, b, s.color};
    *v++ = {s.x1 + ex + nx, s.y1 + ey + ny, b, s.color};
  }
}

void appendMarker(std::array<double, 2> c, const Marker& m, std::vector<MarkerInstance>& out) {
  const bool outlined = m.outlineWidthPx > 0.0f && m.outline.a > 0;
  out.push_back({static_cast<float>(c[0]), static_cast<float>(c[1]), std::max(m.radiusPx, 0.5f),
                 outlined ? m.outlineWidthPx : 0.0f, rgba8(m.color), rgba8(m.outline),
                 static_cast<float>(static_cast<int>(m.shape))});
}

void appendMarkers(const PointLayer& layer, const ViewTransform& t, std::vector<MarkerInstance>& out) {
  out.reserve(out.size() + layer.markers.size());
  for (const Marker& m : layer.markers) appendMarker(t.toPixel(m.position), m, out);
}

void appendPolygonFills(const PolygonLayer& layer, const ViewTransform& t, std::vector<TriVertex>& out) {
  std::vector<Vec2f> px;
  for (const Polygon& poly : layer.polygons) {
    if (!poly.fill || poly.fill->a == 0) continue;
    px.clear();
    for (const Point2& p : poly.points) {
      const auto q = t.toPixel(p);
      px.push_back({static_cast<float>(q[0]), static_cast<float>(q[1])});
    }
    const Rgba8 col = rgba8(*poly.fill);
    for (std::uint32_t idx : triangulatePolygon(px)) out.push_back({px[idx][0], px[idx][1], col});
  }
}

void appendPolygonOutlines(const PolygonLayer& layer, const ViewTransform& t, std::vector<SegmentInstance>& out) {
  for (const Polygon& poly : layer.polygons) {
    if (poly.strokeWidthPx <= 0.0f || poly.stroke.a == 0 || poly.points.size() < 2) continue;
    for (std::size_t k = 0; k < poly.points.size(); ++k) {
      appendSegment(t.toPixel(poly.points[k]), t.toPixel(poly.points[(k + 1) % poly.points.size()]),
                    poly.strokeWidthPx, poly.stroke, out);
    }
  }
}

void appendRect(const PixelRect& r, Rgba color, std::vector<TriVertex>& out) {
  const float x0 = static_cast<float>(r.x), y0 = static_cast<float>(r.y);
  const float x1 = static_cast<float>(r.x + r.width), y1 = static_cast<float>(r.y + r.height);
  const Rgba8 c = rgba8(color);
  out.insert(out.end(), {TriVertex{x0, y0, c}, {x1, y0, c}, {x1, y1, c}, {x0, y0, c}, {x1, y1, c}, {x0, y1, c}});
}

void appendRectOutline(const PixelRect& r, float widthPx, Rgba color, std::vector<SegmentInstance>& out) {
  const std::array<double, 2> a{r.x, r.y}, b{r.x + r.width, r.y}, c{r.x + r.width, r.y + r.height}, d{r.x, r.y + r.height};
  appendSegment(a, b, widthPx, color, out);
  appendSegment(b, c, widthPx, color, out);
  appendSegment(c, d, widthPx, color, out);
  appendSegment(d, a, widthPx, color, out);
}

void appendText(const std::string& text, std::array<double, 2> topLeft, float sizePx, Rgba color,
                std::vector<GlyphInstance>& out) {
  const int s = textScale(sizePx);
  // Snap to whole pixels so the bitmap font stays crisp.
  const float x = std::round(static_cast<float>(topLeft[0]));
  const float y = std::round(static_cast<float>(topLeft[1]));
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == ' ') continue;
    out.push_back({x + static_cast<float>(i * kGlyphCellW * s), y, static_cast<float>(s),
                   static_cast<float>(glyphIndex(text[i])), rgba8(color)});
  }
}

void appendLabels(const TextLayer& layer, const ViewTransform& t, std::vector<GlyphInstance>& out) {
  for (const TextLabel& l : layer.labels) appendText(l.text, labelTopLeft(l, t), l.sizePx, l.color, out);
}

std::array<TexVertex, 6> imageQuad(const CostMap& m, const ViewTransform& t) {
  const double c = std::cos(m.origin().yaw), s = std::sin(m.origin().yaw);
  const double w = m.width() * m.resolution(), h = m.height() * m.resolution();
  auto corner = [&](double lx, double ly, float u, float v) {
    const auto p = t.toPixel(m.origin().x + c * lx - s * ly, m.origin().y + s * lx + c * ly);
    return TexVertex{static_cast<float>(p[0]), static_cast<float>(p[1]), u, v};
  };
  const TexVertex bl = corner(0, 0, 0, 1), br = corner(w, 0, 1, 1), tr = corner(w, h, 1, 0), tl = corner(0, h, 0, 0);
  return {bl, br, tr, bl, tr, tl};
}

}  // namespace hyposcope::render
