// One hypothesis of the world: a grid of costs on the ROS costmap_2d scale, placed in the
// common world frame by its origin (x, y, yaw of cell (0,0)'s outer corner).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hyposcope/base/result.hpp"

namespace hyposcope {

// The ROS cost scale. 0 is free; 1..253 are traversable at a cost; 254 is lethal; 255 unknown.
inline constexpr std::uint8_t kFreeCost = 0;
inline constexpr std::uint8_t kMaxTraversableCost = 253;
inline constexpr std::uint8_t kLethalCost = 254;
inline constexpr std::uint8_t kUnknownCost = 255;

// Size limits, checked before any allocation. A map larger than this is refused with
// ErrorKind::TooLarge: 2^28 cells is 256 MiB of costs, and no side may exceed 2^16 cells.
inline constexpr std::int64_t kMaxMapSide = 65536;
inline constexpr std::int64_t kMaxMapCells = std::int64_t{1} << 28;

struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  bool operator==(const Pose2&) const = default;
};

struct CellIndex {
  int x = 0;
  int y = 0;
  bool operator==(const CellIndex&) const = default;
};

struct Bounds2 {
  double minX = 0.0, minY = 0.0, maxX = 0.0, maxY = 0.0;
  [[nodiscard]] bool contains(double x, double y) const {
    return x >= minX && x <= maxX && y >= minY && y <= maxY;
  }
};

class CostMap {
 public:
  CostMap() = default;

  // Checks the size limits, a finite positive resolution and a finite origin.
  [[nodiscard]] static Result<CostMap> create(int width, int height, double resolution, Pose2 origin,
                                              std::uint8_t fill = kFreeCost);

  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  [[nodiscard]] double resolution() const { return resolution_; }
  [[nodiscard]] const Pose2& origin() const { return origin_; }
  [[nodiscard]] std::size_t cellCount() const { return cells_.size(); }
  [[nodiscard]] bool empty() const { return cells_.empty(); }

  [[nodiscard]] bool inBounds(int cx, int cy) const {
    return cx >= 0 && cy >= 0 && cx < width_ && cy < height_;
  }
  // Cost of a cell, or nullopt outside the grid.
  [[nodiscard]] std::optional<std::uint8_t> cellCost(int cx, int cy) const {
    if (!inBounds(cx, cy)) return std::nullopt;
    return cells_[static_cast<std::size_t>(cy) * width_ + cx];
  }
  // Unchecked access for hot loops; the caller has checked inBounds().
  [[nodiscard]] std::uint8_t cellCostUnchecked(int cx, int cy) const {
    return cells_[static_cast<std::size_t>(cy) * width_ + cx];
  }
  // Throws std::out_of_range outside the grid (a programmer error).
  void setCellCost(int cx, int cy, std::uint8_t cost);

  // The cell containing a world point, or nullopt when the point is outside the grid.
  [[nodiscard]] std::optional<CellIndex> worldToCell(double x, double y) const;
  // World coordinates of a cell's centre (the cell need not be inside the grid).
  [[nodiscard]] std::array<double, 2> cellCenter(int cx, int cy) const;
  // Cost at a world point, or nullopt outside the grid.
  [[nodiscard]] std::optional<std::uint8_t> costAt(double x, double y) const;
  // Axis-aligned world bounds of the (possibly rotated) grid.
  [[nodiscard]] Bounds2 worldBounds() const;

  // Row-major costs; row 0 is cell row y = 0, the row nearest the origin (the bottom of a ROS image).
  [[nodiscard]] const std::vector<std::uint8_t>& data() const { return cells_; }
  [[nodiscard]] std::vector<std::uint8_t>& mutableData() { return cells_; }

  // Number of cells per cost value 0..255.
  [[nodiscard]] std::array<std::size_t, 256> histogram() const;

  bool operator==(const CostMap&) const = default;

 private:
  int width_ = 0;
  int height_ = 0;
  double resolution_ = 0.0;
  Pose2 origin_;
  std::vector<std::uint8_t> cells_;
};

}  // namespace hyposcope
