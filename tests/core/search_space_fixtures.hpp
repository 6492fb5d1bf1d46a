// Small hand-made worlds for the search space tests.
#pragma once

#include <cmath>
#include <vector>

#include "hyposcope/world/cost_map.hpp"
#include "hyposcope/problem/problem.hpp"

namespace hyposcope::testing_fixtures {

// A free map of w x h cells with its corner at the world origin.
inline CostMap freeMap(int w, int h, double res, std::uint8_t fill = kFreeCost) {
  return CostMap::create(w, h, res, {0.0, 0.0, 0.0}, fill).value();
}

// Sets every cell whose centre lies in [x0, x1] x [y0, y1] (world metres, unrotated map).
inline void blockRect(CostMap& m, double x0, double y0, double x1, double y1, std::uint8_t cost = kLethalCost) {
  for (int cy = 0; cy < m.height(); ++cy) {
    for (int cx = 0; cx < m.width(); ++cx) {
      const auto c = m.cellCenter(cx, cy);
      if (c[0] >= x0 && c[0] <= x1 && c[1] >= y0 && c[1] <= y1) m.setCellCost(cx, cy, cost);
    }
  }
}

inline GoalRegion goalAt(double x, double y, double tolerance = 1.5) {
  GoalRegion g;
  g.x = x;
  g.y = y;
  g.positionTolerance = tolerance;
  return g;
}

inline Problem makeProblem(std::vector<CostMap> maps, StartState start, GoalRegion goal) {
  Problem p;
  p.name = "test";
  p.world = WorldStack::create(std::move(maps)).value();
  p.start = start;
  p.goal = goal;
  return p;
}

}  // namespace hyposcope::testing_fixtures
