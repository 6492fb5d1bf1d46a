#include "hyposcope/lattice/planning_grid.hpp"

#include <algorithm>
#include <string>

namespace hyposcope {
namespace {

// Lethal over unknown over the highest traversable cost.
std::uint8_t combine(std::uint8_t a, std::uint8_t b) {
  if (a == kLethalCost || b == kLethalCost) return kLethalCost;
  if (a == kUnknownCost || b == kUnknownCost) return kUnknownCost;
  return std::max(a, b);
}

}  // namespace

Result<GridFrame> makeGridFrame(const WorldStack& world, double anchorX, double anchorY, double spacing) {
  if (world.size() == 0) return makeError(ErrorKind::Invalid, "planning grid: no maps");
  if (!std::isfinite(anchorX) || !std::isfinite(anchorY) || !(spacing > 0.0)) {
    return makeError(ErrorKind::Invalid, "planning grid: expected a finite anchor and a spacing > 0");
  }
  GridFrame f;
  f.cellsPerSpacing = std::max(1, static_cast<int>(std::lround(spacing / world.primary().resolution())));
  f.resolution = spacing / f.cellsPerSpacing;
  f.anchorX = anchorX;
  f.anchorY = anchorY;
  Bounds2 b = world.worldBounds();
  b.minX = std::min(b.minX, anchorX);
  b.minY = std::min(b.minY, anchorY);
  b.maxX = std::max(b.maxX, anchorX);
  b.maxY = std::max(b.maxY, anchorY);
  const double r = f.resolution;
  const double ox = std::ceil((anchorX - b.minX) / r - 0.5 - 1e-9);
  const double oy = std::ceil((anchorY - b.minY) / r - 0.5 - 1e-9);
  const double w = std::ceil((b.maxX - anchorX) / r + ox + 0.5 - 1e-9);
  const double h = std::ceil((b.maxY - anchorY) / r + oy + 0.5 - 1e-9);
  if (!(w >= 1 && h >= 1 && w <= kMaxMapSide && h <= kMaxMapSide && w * h <= static_cast<double>(kMaxMapCells))) {
    return makeError(ErrorKind::TooLarge, "planning grid: the maps' union needs " + std::to_string(w) + " x " +
                                              std::to_string(h) + " cells at " + std::to_string(r) +
                                              " m, above the limit");
  }
  f.originX = static_cast<int>(ox);
  f.originY = static_cast<int>(oy);
  f.width = static_cast<int>(w);
  f.height = static_cast<int>(h);
  return f;
}

std::vector<std::uint8_t> resampleMap(const CostMap& map, const GridFrame& frame) {
  std::vector<std::uint8_t> out(frame.cellCount(), kUnknownCost);
  const double c = std::cos(map.origin().yaw);
  const double s = std::sin(map.origin().yaw);
  const double inv = 1.0 / map.resolution();
  const int mw = map.width();
  const int mh = map.height();
  // Nearest: the source cell containing each target centre. Local map coordinates are affine in
  // the target cell index, so step them incrementally.
  for (int cy = 0; cy < frame.height; ++cy) {
    const auto c0 = frame.cellCenter(0, cy);
    const double dx0 = c0[0] - map.origin().x;
    const double dy0 = c0[1] - map.origin().y;
    double lx = (c * dx0 + s * dy0) * inv;
    double ly = (-s * dx0 + c * dy0) * inv;
    const double stepX = c * frame.resolution * inv;
    const double stepY = -s * frame.resolution * inv;
    std::uint8_t* row = out.data() + frame.index(0, cy);
    for (int cx = 0; cx < frame.width; ++cx, lx += stepX, ly += stepY) {
      if (lx < 0.0 || ly < 0.0 || lx >= mw || ly >= mh) continue;
      row[cx] = map.cellCostUnchecked(static_cast<int>(lx), static_cast<int>(ly));
    }
  }
  if (frame.resolution <= map.resolution() * (1.0 + 1e-9)) return out;
  // Coarser: every source cell also marks the target cell containing its centre.
  for (int j = 0; j < mh; ++j) {
    for (int i = 0; i < mw; ++i) {
      const auto p = map.cellCenter(i, j);
      const CellIndex t = frame.worldToCell(p[0], p[1]);
      if (!frame.inBounds(t.x, t.y)) continue;
      std::uint8_t& cell = out[frame.index(t.x, t.y)];
      cell = combine(cell, map.cellCostUnchecked(i, j));
    }
  }
  return out;
}

std::vector<std::uint8_t> effectiveCosts(const std::vector<std::uint8_t>& raw, UnknownPolicy policy,
                                         std::uint8_t unknownCost) {
  std::uint8_t unknown = kBlockedCost;
  if (policy == UnknownPolicy::Free) unknown = 0;
  if (policy == UnknownPolicy::Costly) unknown = std::min(unknownCost, kMaxTraversableCost);
  std::vector<std::uint8_t> out(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const std::uint8_t v = raw[i];
    out[i] = v == kUnknownCost ? unknown : (v == kLethalCost ? kBlockedCost : v);
  }
  return out;
}

Result<PlanningGrid> PlanningGrid::build(const WorldStack& world, double anchorX, double anchorY, double spacing) {
  auto frame = makeGridFrame(world, anchorX, anchorY, spacing);
  if (!frame.ok()) return frame.error();
  PlanningGrid g;
  g.frame_ = *frame;
  g.layers_.reserve(world.size());
  for (const CostMap& m : world.maps()) g.layers_.push_back(resampleMap(m, g.frame_));
  return g;
}

}  // namespace hyposcope
