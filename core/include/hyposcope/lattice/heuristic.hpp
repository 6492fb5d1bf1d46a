// The 2D part of the search heuristic: a multi-source, 8-connected, unit-step Dijkstra (a BFS) on
// the planning grid from every free cell that touches the goal disc. The step count D of a cell
// bounds the length of any continuous centre path from that cell's centre to the goal disc through
// free cells from below: length >= (D - 1) * resolution (docs/algorithms.md, "Heuristic and why
// it is admissible").
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "hyposcope/lattice/planning_grid.hpp"

namespace hyposcope {

inline constexpr std::uint32_t kUnreachableSteps = std::numeric_limits<std::uint32_t>::max();

// free[i] != 0 marks cell i (frame.index order) as passable. Returns the step count per cell,
// kUnreachableSteps where no 8-connected walk through free cells reaches a source. Sources are the
// free cells whose square intersects the closed disc (goalX, goalY, radius); they get 0.
[[nodiscard]] std::vector<std::uint32_t> goalStepDistances(const GridFrame& frame,
                                                           const std::vector<std::uint8_t>& free, double goalX,
                                                           double goalY, double radius);

// The lower bound in metres on the centre path length from a cell centre at distance `euclid`
// (m, to the goal disc) whose step count is `steps`: max(euclid, max(0, steps - 1) * resolution);
// infinite when unreachable.
[[nodiscard]] double pathLengthLowerBound(double euclid, std::uint32_t steps, double resolution);

}  // namespace hyposcope
