// Reverse-driving problems shared by test_reverse.cpp and test_reverse_scene.cpp.
#pragma once

#include <numbers>

#include "planner_fixtures.hpp"

namespace hyposcope::testing {

inline void enableReverse(Problem& p) {
  p.lattice.reverse = true;
  p.vehicle.maxReverseSpeed = 1.0;
  p.lattice.reverseSpeedLevels = {0.5, 1.0};
}

// The robot at (5, 5) faces +x; a wall across the whole map starts 1 m beyond its front bumper;
// the goal lies behind it.
inline Problem wallAhead(bool reverse) {
  CostMap m = blankMap(12.0, 10.0);
  const VehicleParams v;
  fillBox(m, 5.0 + v.length / 2 + 1.0, 0.0, 12.0, 10.0);
  Problem p = makeProblem({std::move(m)}, {5.0, 5.0, 0.0, 0.0}, 1.5, 5.0, 0.75);
  if (reverse) enableReverse(p);
  return p;
}

// The wall ahead, the goal up and to the left facing up: back out, then drive forward (a cusp).
inline Problem backOutAndTurn() {
  Problem p = wallAhead(true);
  p.goal.x = 2.5;
  p.goal.y = 8.5;
  p.goal.positionTolerance = 1.0;
  p.goal.heading = std::numbers::pi / 2;
  p.goal.headingTolerance = 0.4;
  return p;
}

}  // namespace hyposcope::testing
