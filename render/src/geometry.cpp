#include "hyposcope/render/geometry.hpp"

#include <cmath>
#include <algorithm>
#include <numeric>

namespace hyposcope::render {

double signedArea2(std::span<const Vec2f> p) {
  double a = 0.0;
  for (std::size_t i = 0, n = p.size(); i < n; ++i) {
    const Vec2f& u = p[i];
    const Vec2f& v = p[(i + 1) % n];
    a += static_cast<double>(u[0]) * v[1] - static_cast<double>(v[0]) * u[1];
  }
  return a;
}

namespace {
double cross(const Vec2f& a, const Vec2f& b, const Vec2f& c) {
  return (static_cast<double>(b[0]) - a[0]) * (static_cast<double>(c[1]) - a[1]) -
         (static_cast<double>(b[1]) - a[1]) * (static_cast<double>(c[0]) - a[0]);
}
bool insideTriangle(const Vec2f& p, const Vec2f& a, const Vec2f& b, const Vec2f& c) {
  return cross(a, b, p) >= 0.0 && cross(b, c, p) >= 0.0 && cross(c, a, p) >= 0.0;
}
}  // namespace

std::vector<std::uint32_t> triangulatePolygon(std::span<const Vec2f> points) {
  std::vector<std::uint32_t> out;
  const std::size_t n = points.size();
  if (n < 3 || std::abs(signedArea2(points)) < 1e-12) return out;
  // Work on a counter-clockwise index ring.
  std::vector<std::uint32_t> ring(n);
  std::iota(ring.begin(), ring.end(), 0u);
  if (signedArea2(points) < 0.0) std::reverse(ring.begin(), ring.end());
  out.reserve((n - 2) * 3);
  std::size_t guard = 0;
  std::size_t i = 0;
  while (ring.size() > 3 && guard < 2 * n * n) {
    ++guard;
    const std::size_t m = ring.size();
    const std::uint32_t ia = ring[(i + m - 1) % m], ib = ring[i % m], ic = ring[(i + 1) % m];
    const Vec2f &a = points[ia], &b = points[ib], &c = points[ic];
    bool ear = cross(a, b, c) > 0.0;  // convex corner
    for (std::size_t k = 0; ear && k < m; ++k) {
      const std::uint32_t ik = ring[k];
      if (ik == ia || ik == ib || ik == ic) continue;
      if (insideTriangle(points[ik], a, b, c)) ear = false;
    }
    if (ear) {
      out.insert(out.end(), {ia, ib, ic});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i % m));
      i = i % ring.size();
    } else {
      i = (i + 1) % m;
    }
  }
  if (ring.size() == 3 && cross(points[ring[0]], points[ring[1]], points[ring[2]]) > 0.0) {
    out.insert(out.end(), {ring[0], ring[1], ring[2]});
  }
  return out;
}

}  // namespace hyposcope::render
