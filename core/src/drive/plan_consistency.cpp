#include "hyposcope/drive/plan_consistency.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hyposcope {

namespace {

double dist(PathPoint a, PathPoint b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Distance from p to segment ab, and the parameter t in [0, 1] of the nearest point.
double segmentDistance(PathPoint p, PathPoint a, PathPoint b, double& t) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  t = len2 > 0.0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

// The nearest point of a polyline to p: its distance, and its arc length along the polyline.
double nearestOnPath(const Path2& path, PathPoint p, double& arc) {
  double best = std::numeric_limits<double>::infinity(), s = 0.0;
  arc = 0.0;
  if (path.size() == 1) return dist(p, path[0]);
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    double t = 0.0;
    const double d = segmentDistance(p, path[i], path[i + 1], t);
    const double len = dist(path[i], path[i + 1]);
    if (d < best) best = d, arc = s + t * len;
    s += len;
  }
  return best;
}

// The part of a polyline between arc lengths from and to (clamped), end points interpolated.
Path2 subPath(const Path2& path, double from, double to) {
  Path2 out;
  double s = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double len = dist(path[i], path[i + 1]);
    const double s1 = s + len;
    auto at = [&](double q) {
      const double t = len > 0.0 ? (q - s) / len : 0.0;
      return PathPoint{path[i].x + t * (path[i + 1].x - path[i].x), path[i].y + t * (path[i + 1].y - path[i].y)};
    };
    if (s1 >= from && s <= to) {
      if (out.empty()) out.push_back(at(std::max(from, s)));
      if (s1 <= to) out.push_back(path[i + 1]);
      else out.push_back(at(to));
    }
    s = s1;
  }
  return out;
}

// Winding number of a closed polygon around p (non-zero: inside).
int winding(const Path2& loop, PathPoint p) {
  int w = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const PathPoint a = loop[i], b = loop[(i + 1) % loop.size()];
    const double cross = (b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y);
    if (a.y <= p.y) {
      if (b.y > p.y && cross > 0) ++w;
    } else if (b.y <= p.y && cross < 0) {
      --w;
    }
  }
  return w;
}

}  // namespace

double pathLength(const Path2& path) {
  double s = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) s += dist(path[i], path[i + 1]);
  return s;
}

std::vector<ObstacleCluster> obstacleClusters(const CostMap& grid, std::size_t minCells) {
  const int w = grid.width(), h = grid.height();
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
  auto lethal = [&](int x, int y) {
    const std::uint8_t c = grid.cellCostUnchecked(x, y);
    return c >= kLethalCost && c != kUnknownCost;
  };
  std::vector<ObstacleCluster> out;
  std::vector<std::pair<int, int>> stack;
  for (int y0 = 0; y0 < h; ++y0) {
    for (int x0 = 0; x0 < w; ++x0) {
      const std::size_t i0 = static_cast<std::size_t>(y0) * w + x0;
      if (seen[i0] || !lethal(x0, y0)) continue;
      ObstacleCluster c;
      c.minX = c.minY = std::numeric_limits<double>::infinity();
      c.maxX = c.maxY = -std::numeric_limits<double>::infinity();
      seen[i0] = 1;
      stack.assign(1, {x0, y0});
      while (!stack.empty()) {
        const auto [x, y] = stack.back();
        stack.pop_back();
        const auto centre = grid.cellCenter(x, y);
        c.cells.push_back({centre[0], centre[1]});
        c.minX = std::min(c.minX, centre[0]), c.maxX = std::max(c.maxX, centre[0]);
        c.minY = std::min(c.minY, centre[1]), c.maxY = std::max(c.maxY, centre[1]);
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = x + dx, ny = y + dy;
            if (!grid.inBounds(nx, ny)) continue;
            const std::size_t n = static_cast<std::size_t>(ny) * w + nx;
            if (seen[n] || !lethal(nx, ny)) continue;
            seen[n] = 1;
            stack.push_back({nx, ny});
          }
        }
      }
      if (c.cells.size() >= minCells) out.push_back(std::move(c));
    }
  }
  return out;
}

PlanPairComparison comparePlans(const Path2& earlier, const Path2& later,
                                const std::vector<ObstacleCluster>& clusters, double maxHorizon) {
  PlanPairComparison r;
  if (earlier.size() < 2 || later.size() < 2) return r;
  double startArc = 0.0;
  (void)nearestOnPath(earlier, later.front(), startArc);
  const double horizon = std::min({maxHorizon, pathLength(earlier) - startArc, pathLength(later)});
  if (!(horizon > 0.0)) return r;
  r.horizon = horizon;
  const Path2 a = subPath(earlier, startArc, startArc + horizon);
  const Path2 b = subPath(later, 0.0, horizon);
  double sum = 0.0;
  for (const PathPoint& p : b) {
    double arc = 0.0;
    const double d = nearestOnPath(a, p, arc);
    sum += d;
    r.maxDeviation = std::max(r.maxDeviation, d);
  }
  r.meanDeviation = sum / static_cast<double>(b.size());

  // The loop: the earlier plan's common part forwards, the later's backwards (closing segments
  // join their ends).
  Path2 loop = a;
  loop.insert(loop.end(), b.rbegin(), b.rend());
  double minX = 1e300, minY = 1e300, maxX = -1e300, maxY = -1e300;
  for (const PathPoint& p : loop) {
    minX = std::min(minX, p.x), maxX = std::max(maxX, p.x);
    minY = std::min(minY, p.y), maxY = std::max(maxY, p.y);
  }
  for (const ObstacleCluster& c : clusters) {
    if (c.maxX < minX || c.minX > maxX || c.maxY < minY || c.minY > maxY) continue;
    std::size_t inside = 0;
    for (const PathPoint& p : c.cells) inside += winding(loop, p) != 0 ? 1 : 0;
    if (2 * inside >= c.cells.size() && inside > 0) ++r.sideSwitches;
  }
  return r;
}

}  // namespace hyposcope
