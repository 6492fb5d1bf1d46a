#include "draw_lists.hpp"

#include <algorithm>
#include <cmath>

#include "hyposcope/render/geometry.hpp"

namespace hyposcope::render {

void appendSegment(std::array<double, 2> a, std::array<double, 2> b, float widthPx, Rgba color,
                   std::vector<SegmentRecord>& out) {
  out.push_back({static_cast<float>(a[0]), static_cast<float>(a[1]), static_cast<float>(b[0]), static_cast<float>(b[1]),
                 0.0f, kCapJoin, kCapJoin, std::max(widthPx, 1.0f) / 2.0f, rgba8(color)});
}

Point2 recordOrigin(const PolylineLayer& layer) {
  const auto& pts = layer.points();
  if (pts.empty()) return {};
  double x0 = pts[0].x, x1 = x0, y0 = pts[0].y, y1 = y0;
  for (const Point2& p : pts) {
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  return {(x0 + x1) / 2, (y0 + y1) / 2};
}

std::size_t writePolylineRecords(const PolylineLayer& layer, Point2 origin, SegmentRecord* out) {
  constexpr double kMitreCos = 0.1;  // turns of up to ~84 degrees join with a mitre
  const float hw = std::max(layer.style.widthPx, 1.0f) / 2.0f;
  SegmentRecord* o = out;
  const std::size_t polylines = layer.polylineCount();
  for (std::size_t i = 0; i < polylines; ++i) {
    const auto pts = layer.polyline(i);
    const std::size_t n = pts.size();
    if (n < 2) continue;
    const Rgba8 col = rgba8(layer.color(i));
    const Point2* p = pts.data();
    SegmentRecord* first = o;
    double dist = 0.0;
    double prevUx = 0.0, prevUy = 0.0;
    for (std::size_t k = 1; k < n; ++k) {
      const double dx = p[k].x - p[k - 1].x, dy = p[k].y - p[k - 1].y;
      const double len2 = dx * dx + dy * dy;
      if (len2 <= 0.0) continue;
      float startJoin = kCapJoin;
      double len = 0.0, ux = 0.0, uy = 0.0;
      if (n > 2) {  // single segments (the common case in search trees) need no direction
        len = std::sqrt(len2);
        ux = dx / len, uy = dy / len;
        if (o != first) {
          const double c = prevUx * ux + prevUy * uy;
          if (c > kMitreCos) {
            startJoin = static_cast<float>((prevUx * uy - prevUy * ux) / (1.0 + c));  // tan(turn / 2)
            o[-1].endJoin = o[-2].endJoin = startJoin;
          }
        }
      }
      const SegmentRecord r{static_cast<float>(p[k - 1].x - origin.x), static_cast<float>(p[k - 1].y - origin.y),
                            static_cast<float>(p[k].x - origin.x),     static_cast<float>(p[k].y - origin.y),
                            static_cast<float>(dist), startJoin, kCapJoin, hw, col};
      o[0] = r;
      o[1] = r;
      o += 2;
      dist += len;
      prevUx = ux, prevUy = uy;
    }
    if (o == first) {  // every point the same: one capped dot
      const float x = static_cast<float>(p[0].x - origin.x), y = static_cast<float>(p[0].y - origin.y);
      const SegmentRecord r{x, y, x, y, 0.0f, kCapJoin, kCapJoin, hw, col};
      o[0] = r;
      o[1] = r;
      o += 2;
    }
  }
  return static_cast<std::size_t>(o - out) / 2;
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

void appendPolygonOutlines(const PolygonLayer& layer, const ViewTransform& t, std::vector<SegmentRecord>& out) {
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

void appendRectOutline(const PixelRect& r, float widthPx, Rgba color, std::vector<SegmentRecord>& out) {
  const std::array<double, 2> a{r.x, r.y}, b{r.x + r.width, r.y}, c{r.x + r.width, r.y + r.height}, d{r.x, r.y + r.height};
  appendSegment(a, b, widthPx, color, out);
  appendSegment(b, c, widthPx, color, out);
  appendSegment(c, d, widthPx, color, out);
  appendSegment(d, a, widthPx, color, out);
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
