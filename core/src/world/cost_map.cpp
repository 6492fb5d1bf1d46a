#include "hyposcope/world/cost_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hyposcope {

Result<CostMap> CostMap::create(int width, int height, double resolution, Pose2 origin, std::uint8_t fill) {
  if (width <= 0 || height <= 0) {
    return makeError(ErrorKind::Invalid, "map size " + std::to_string(width) + "x" + std::to_string(height) +
                                             ": expected at least one cell in each direction");
  }
  if (width > kMaxMapSide || height > kMaxMapSide ||
      static_cast<std::int64_t>(width) * height > kMaxMapCells) {
    return makeError(ErrorKind::TooLarge, "map size " + std::to_string(width) + "x" + std::to_string(height) +
                                              " exceeds the limit (" + std::to_string(kMaxMapSide) +
                                              " cells per side, " + std::to_string(kMaxMapCells) + " cells)");
  }
  if (!std::isfinite(resolution) || resolution <= 0.0) {
    return makeError(ErrorKind::Invalid,
                     "resolution " + std::to_string(resolution) + ": expected a finite value > 0 (m/cell)");
  }
  if (!std::isfinite(origin.x) || !std::isfinite(origin.y) || !std::isfinite(origin.yaw)) {
    return makeError(ErrorKind::Invalid, "origin: expected finite x, y and yaw");
  }
  CostMap m;
  m.width_ = width;
  m.height_ = height;
  m.resolution_ = resolution;
  m.origin_ = origin;
  m.cells_.assign(static_cast<std::size_t>(width) * height, fill);
  return m;
}

void CostMap::setCellCost(int cx, int cy, std::uint8_t cost) {
  if (!inBounds(cx, cy)) throw std::out_of_range("CostMap::setCellCost outside the grid");
  cells_[static_cast<std::size_t>(cy) * width_ + cx] = cost;
}

std::optional<CellIndex> CostMap::worldToCell(double x, double y) const {
  if (!std::isfinite(x) || !std::isfinite(y) || cells_.empty()) return std::nullopt;
  const double dx = x - origin_.x;
  const double dy = y - origin_.y;
  const double c = std::cos(origin_.yaw);
  const double s = std::sin(origin_.yaw);
  const double lx = (c * dx + s * dy) / resolution_;
  const double ly = (-s * dx + c * dy) / resolution_;
  if (lx < 0.0 || ly < 0.0 || lx >= width_ || ly >= height_) return std::nullopt;
  return CellIndex{static_cast<int>(lx), static_cast<int>(ly)};
}

std::array<double, 2> CostMap::cellCenter(int cx, int cy) const {
  const double lx = (cx + 0.5) * resolution_;
  const double ly = (cy + 0.5) * resolution_;
  const double c = std::cos(origin_.yaw);
  const double s = std::sin(origin_.yaw);
  return {origin_.x + c * lx - s * ly, origin_.y + s * lx + c * ly};
}

std::optional<std::uint8_t> CostMap::costAt(double x, double y) const {
  const auto cell = worldToCell(x, y);
  if (!cell) return std::nullopt;
  return cellCostUnchecked(cell->x, cell->y);
}

Bounds2 CostMap::worldBounds() const {
  const double w = width_ * resolution_;
  const double h = height_ * resolution_;
  const double c = std::cos(origin_.yaw);
  const double s = std::sin(origin_.yaw);
  Bounds2 b{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
            -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const auto& [lx, ly] : {std::array<double, 2>{0, 0}, {w, 0}, {0, h}, {w, h}}) {
    const double x = origin_.x + c * lx - s * ly;
    const double y = origin_.y + s * lx + c * ly;
    b.minX = std::min(b.minX, x);
    b.minY = std::min(b.minY, y);
    b.maxX = std::max(b.maxX, x);
    b.maxY = std::max(b.maxY, y);
  }
  return b;
}

std::array<std::size_t, 256> CostMap::histogram() const {
  std::array<std::size_t, 256> h{};
  for (std::uint8_t v : cells_) ++h[v];
  return h;
}

}  // namespace hyposcope
