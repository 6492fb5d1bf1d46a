// The planning grid: every hypothesis resampled once into one grid aligned with the lattice, so
// that a primitive's swath is a fixed list of cell offsets and collision checking is a lookup.
//
// The lattice is anchored at the start: lattice (0, 0) is the centre of cell (originX, originY),
// and lattice (i, j) is the centre of cell (originX + i k, originY + j k), where the resolution is
// spacing / k with k = max(1, round(spacing / primary resolution)). The grid covers the union of
// the maps' bounds (and the anchor). Resampling (docs/search_space.md, "Planning grid"):
//  - to an equal or finer resolution: nearest (the source cell containing the target centre);
//  - to a coarser resolution: the nearest value combined with every source cell whose centre lies
//    in the target cell, taking lethal over unknown over the highest cost, so lethal never
//    disappears;
//  - a target cell whose centre lies outside a map and that covers none of its cells is unknown.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "hyposcope/world/cost_map.hpp"
#include "hyposcope/problem/params.hpp"
#include "hyposcope/base/result.hpp"
#include "hyposcope/world/world_stack.hpp"

namespace hyposcope {

// Effective cost of a planning-grid cell: 0..253 traversable, kBlockedCost not.
inline constexpr std::uint8_t kBlockedCost = kLethalCost;

struct GridFrame {
  double resolution = 1.0;  // m per cell
  int cellsPerSpacing = 1;  // k
  int width = 0;
  int height = 0;
  int originX = 0;  // cell of lattice (0, 0)
  int originY = 0;
  double anchorX = 0.0;  // world position of lattice (0, 0)
  double anchorY = 0.0;

  [[nodiscard]] bool inBounds(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width && cy < height; }
  [[nodiscard]] std::size_t index(int cx, int cy) const {
    return static_cast<std::size_t>(cy) * static_cast<std::size_t>(width) + static_cast<std::size_t>(cx);
  }
  [[nodiscard]] std::size_t cellCount() const { return static_cast<std::size_t>(width) * height; }
  // The cell containing a world point (possibly outside the grid).
  [[nodiscard]] CellIndex worldToCell(double x, double y) const {
    return {static_cast<int>(std::floor((x - anchorX) / resolution + 0.5)) + originX,
            static_cast<int>(std::floor((y - anchorY) / resolution + 0.5)) + originY};
  }
  [[nodiscard]] std::array<double, 2> cellCenter(int cx, int cy) const {
    return {anchorX + (cx - originX) * resolution, anchorY + (cy - originY) * resolution};
  }
  [[nodiscard]] CellIndex latticeToCell(std::int32_t i, std::int32_t j) const {
    return {originX + i * cellsPerSpacing, originY + j * cellsPerSpacing};
  }
};

class PlanningGrid {
 public:
  PlanningGrid() = default;
  // Fails with TooLarge when the union of the maps needs more than kMaxMapCells cells.
  [[nodiscard]] static Result<PlanningGrid> build(const WorldStack& world, double anchorX, double anchorY,
                                                  double spacing);

  [[nodiscard]] const GridFrame& frame() const { return frame_; }
  [[nodiscard]] std::size_t numHypotheses() const { return layers_.size(); }
  // Resampled costs of hypothesis h on the ROS scale (255 unknown), row-major.
  [[nodiscard]] const std::vector<std::uint8_t>& costs(std::size_t h) const { return layers_.at(h); }

 private:
  GridFrame frame_;
  std::vector<std::vector<std::uint8_t>> layers_;
};

// The grid frame for a world stack anchored at (anchorX, anchorY) (exposed for tests).
[[nodiscard]] Result<GridFrame> makeGridFrame(const WorldStack& world, double anchorX, double anchorY,
                                              double spacing);
// Resamples one map into a frame (rules in the file comment).
[[nodiscard]] std::vector<std::uint8_t> resampleMap(const CostMap& map, const GridFrame& frame);
// Maps raw costs to effective costs under an unknown policy: unknown becomes kBlockedCost (Lethal),
// 0 (Free) or unknownCost (Costly); lethal becomes kBlockedCost; 0..253 stay.
[[nodiscard]] std::vector<std::uint8_t> effectiveCosts(const std::vector<std::uint8_t>& raw, UnknownPolicy policy,
                                                       std::uint8_t unknownCost);

}  // namespace hyposcope
