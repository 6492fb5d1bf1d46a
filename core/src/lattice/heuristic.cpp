#include "hyposcope/lattice/heuristic.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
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
  // Breadth-first over the 8 neighbours: every step costs 1. Interior cells use linear offsets.
  const int w = frame.width;
  const int h = frame.height;
  const std::array<std::ptrdiff_t, 8> offsets{-w - 1, -w, -w + 1, -1, 1, w - 1, w, w + 1};
  const std::array<std::array<int, 2>, 8> steps{{{-1, -1}, {0, -1}, {1, -1}, {-1, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}}};
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::uint32_t i = queue[head];
    const int cx = static_cast<int>(i % static_cast<std::uint32_t>(w));
    const int cy = static_cast<int>(i / static_cast<std::uint32_t>(w));
    const std::uint32_t next = dist[i] + 1;
    const bool interior = cx > 0 && cy > 0 && cx < w - 1 && cy < h - 1;
    for (std::size_t k = 0; k < 8; ++k) {
      if (!interior) {
        const int nx = cx + steps[k][0];
        const int ny = cy + steps[k][1];
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
      }
      const auto j = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(i) + offsets[k]);
      if (free[j] == 0 || dist[j] != kUnreachableSteps) continue;
      dist[j] = next;
      queue.push_back(static_cast<std::uint32_t>(j));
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
