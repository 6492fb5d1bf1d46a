// Footprint rasterisation by scanlines: for each row of cells, the x-extent of the rectangle
// clipped to the row's band gives exactly the cells the rectangle overlaps in that row.
#include "hyposcope/lattice/swath.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace hyposcope {

CellOffset cellOf(double x, double y, double resolution) {
  return {static_cast<std::int32_t>(std::floor(x / resolution + 0.5)),
          static_cast<std::int32_t>(std::floor(y / resolution + 0.5))};
}

void appendFootprintCells(double x, double y, double heading, double length, double width, double resolution,
                          std::vector<CellOffset>& out) {
  // Corners in cell units; cell (i, j) spans [i - 0.5, i + 0.5] x [j - 0.5, j + 0.5].
  const double inv = 1.0 / resolution;
  const double cx = x * inv, cy = y * inv;
  const double hl = 0.5 * length * inv, hw = 0.5 * width * inv;
  const double c = std::cos(heading), s = std::sin(heading);
  const std::array<std::array<double, 2>, 4> p{{{cx + c * hl - s * hw, cy + s * hl + c * hw},
                                                {cx - c * hl - s * hw, cy - s * hl + c * hw},
                                                {cx - c * hl + s * hw, cy - s * hl - c * hw},
                                                {cx + c * hl + s * hw, cy + s * hl - c * hw}}};
  double ymin = p[0][1], ymax = p[0][1];
  for (const auto& q : p) {
    ymin = std::min(ymin, q[1]);
    ymax = std::max(ymax, q[1]);
  }
  // Rows whose open band (j - 0.5, j + 0.5) meets (ymin, ymax).
  const int j0 = static_cast<int>(std::floor(ymin + 0.5));
  const int j1 = static_cast<int>(std::ceil(ymax + 0.5)) - 1;
  for (int j = j0; j <= j1; ++j) {
    const double lo = std::max(ymin, j - 0.5);
    const double hi = std::min(ymax, j + 0.5);
    if (!(hi > lo)) continue;
    double xmin = std::numeric_limits<double>::infinity();
    double xmax = -xmin;
    for (int e = 0; e < 4; ++e) {
      const auto& a = p[static_cast<std::size_t>(e)];
      const auto& b = p[static_cast<std::size_t>((e + 1) % 4)];
      // The part of edge a-b inside the band [lo, hi].
      const double ya = a[1], yb = b[1];
      if (std::max(ya, yb) < lo || std::min(ya, yb) > hi) continue;
      if (ya == yb) {
        xmin = std::min({xmin, a[0], b[0]});
        xmax = std::max({xmax, a[0], b[0]});
        continue;
      }
      const double t0 = std::clamp((lo - ya) / (yb - ya), 0.0, 1.0);
      const double t1 = std::clamp((hi - ya) / (yb - ya), 0.0, 1.0);
      for (double t : {t0, t1}) {
        const double xe = a[0] + t * (b[0] - a[0]);
        xmin = std::min(xmin, xe);
        xmax = std::max(xmax, xe);
      }
    }
    if (!(xmax >= xmin)) continue;
    // Cells whose open span (i - 0.5, i + 0.5) meets [xmin, xmax] with positive length.
    const int i0 = static_cast<int>(std::floor(xmin + 0.5));
    const int i1 = static_cast<int>(std::ceil(xmax + 0.5)) - 1;
    for (int i = i0; i <= i1; ++i) out.push_back({i, j});
  }
}

namespace {

void sortUnique(std::vector<CellOffset>& v) {
  std::sort(v.begin(), v.end(), rowMajorLess);
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

void finish(Swath& w) {
  sortUnique(w.cells);
  sortUnique(w.centres);
  w.minDx = w.maxDx = w.cells.front().dx;
  w.minDy = w.maxDy = w.cells.front().dy;
  for (const auto& c : w.cells) {
    w.minDx = std::min(w.minDx, c.dx);
    w.maxDx = std::max(w.maxDx, c.dx);
    w.minDy = std::min(w.minDy, c.dy);
    w.maxDy = std::max(w.maxDy, c.dy);
  }
}

}  // namespace

Swath computeSwath(const Primitive& primitive, const VehicleParams& vehicle, double resolution) {
  Swath w;
  for (const auto& s : primitive.samples) {
    appendFootprintCells(s.x, s.y, s.heading, vehicle.length, vehicle.width, resolution, w.cells);
    w.centres.push_back(cellOf(s.x, s.y, resolution));
  }
  if (primitive.samples.empty()) w.centres.push_back({0, 0});
  w.cells.insert(w.cells.end(), w.centres.begin(), w.centres.end());
  finish(w);
  return w;
}

Swath rotateSwath(const Swath& swath, int quarterTurns) {
  Swath w = swath;
  const int q = ((quarterTurns % 4) + 4) % 4;
  auto rot = [q](CellOffset c) {
    for (int i = 0; i < q; ++i) c = {-c.dy, c.dx};
    return c;
  };
  for (auto& c : w.cells) c = rot(c);
  for (auto& c : w.centres) c = rot(c);
  finish(w);
  return w;
}

Swath computeFootprint(double heading, const VehicleParams& vehicle, double resolution) {
  Swath w;
  appendFootprintCells(0.0, 0.0, heading, vehicle.length, vehicle.width, resolution, w.cells);
  w.centres.push_back({0, 0});
  w.cells.push_back({0, 0});
  finish(w);
  return w;
}

}  // namespace hyposcope
