// How much successive plans of a closed-loop drive disagree: the lateral deviation between two
// consecutive plans over their common horizon, and side switches, where the two plans pass an
// obstacle cluster on different sides. Plain geometry on world-frame polylines and a grid of
// obstacle cells, so tests can check it on hand-made plans (docs/drives.md).
#pragma once

#include <cstdint>
#include <vector>

#include "hyposcope/world/cost_map.hpp"

namespace hyposcope {

struct PathPoint {
  double x = 0.0, y = 0.0;
};
using Path2 = std::vector<PathPoint>;

// Connected groups (8-neighbour) of obstacle cells, as cell centres in the world frame.
struct ObstacleCluster {
  std::vector<PathPoint> cells;
  double minX = 0, minY = 0, maxX = 0, maxY = 0;  // of the cell centres
};
// The lethal cells of `grid` (cost >= kLethalCost, unknown 255 excluded) grouped into clusters of
// at least minCells cells.
[[nodiscard]] std::vector<ObstacleCluster> obstacleClusters(const CostMap& grid, std::size_t minCells = 2);

struct PlanPairComparison {
  double horizon = 0.0;        // m of the later plan compared (the common part)
  double meanDeviation = 0.0;  // m, mean over the later plan's samples of the distance to the earlier
  double maxDeviation = 0.0;   // m
  int sideSwitches = 0;        // clusters passed on different sides by the two plans (0: no switch)
};

// Compares `earlier` (planned at one cycle) with `later` (planned at the next, from a pose on or
// near `earlier`). The common horizon runs from the point of `earlier` nearest later's start for
// as long as both plans go on (arc length, up to maxHorizon). A cluster counts as a side switch
// when at least half its cells lie inside the loop closed by the two plans' common parts: then one
// plan passes it on the left and the other on the right. Two collision-free plans a little apart
// enclose only a sliver that no obstacle cell fits in, so noise counts nothing.
[[nodiscard]] PlanPairComparison comparePlans(const Path2& earlier, const Path2& later,
                                              const std::vector<ObstacleCluster>& clusters,
                                              double maxHorizon = 1e9);

// Arc length of a polyline.
[[nodiscard]] double pathLength(const Path2& path);

}  // namespace hyposcope
