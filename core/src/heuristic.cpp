#include "hyposcope/heuristic.hpp"

#include <algorithm>
#include <cmath>

namespace hyposcope {

std::vector<std::uint32_t> goalStepDistances(const GridFrame& frame, const std::vector<std::uint8_t>& free,
                                             double goalX, double goalY, double radius) {
  std::vector<std::uint32_t> dist(frame.cellCount(), kUnreachableSteps);
  std::vector<std::uint32_t> queue;
  queue.reserve(1024);
  // Sources: free cells whose closed square meets the closed goal disc.
  const double r = frame.resolution;
  const CellIndex lo = frame.worldToCell(goalX - radius, goalY - radius);
  const CellIndex hi = frame.worldToCell(goalX + radius, goalY + radius);
  for (int cy = std::max(0, lo.y - 1); cy <= std::min(frame.height - 1, hi.y + 1); ++cy) {
    for (int cx = std::max(0, lo.x - 1); cx <= std::min(frame.width - 1, hi.x + 1); ++cx) {
      const auto c = frame.cellCenter(cx, cy);
      const double nx = std::clamp(goalX, c[0] - 0.5 * r, c[0] + 0.5 * r);
      const double ny = std::clamp(goalY, c[1] - 0.5 * r, c[1] + 0.5 * r);
      const std::size_t i = frame.index(cx, cy);
      if (free[i] == 0 || std::hypot(nx - goalX, ny - goalY) > radius + 1e-9) continue;
      dist[i] = 0;
      queue.push_back(static_cast<std::uint32_t>(i));
    }
  }
  // Breadth-first over the 8 neighbours: every step costs 1.
  const int w = frame.width;
  const int h = frame.height;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::uint32_t i = queue[head];
    const int cx = static_cast<int>(i % static_cast<std::uint32_t>(w));
    const int cy = static_cast<int>(i / static_cast<std::uint32_t>(w));
    const std::uint32_t next = dist[i] + 1;
    for (int dy = -1; dy <= 1; ++dy) {
      const int ny = cy + dy;
      if (ny < 0 || ny >= h) continue;
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = cx + dx;
        if (nx < 0 || nx >= w || (dx == 0 && dy == 0)) continue;
        const std::size_t j = frame.index(nx, ny);
        if (free[j] == 0 || dist[j] != kUnreachableSteps) continue;
        dist[j] = next;
        queue.push_back(static_cast<std::uint32_t>(j));
      }
    }
  }
  return dist;
}

double pathLengthLowerBound(double euclid, std::uint32_t steps, double resolution) {
  if (steps == kUnreachableSteps) return std::numeric_limits<double>::infinity();
  const double grid = steps > 1 ? static_cast<double>(steps - 1) * resolution : 0.0;
  return std::max(std::max(euclid, 0.0), grid);
}

}  // namespace hyposcope
