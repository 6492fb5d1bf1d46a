// Appends an edge's dense poses to a trajectory (SearchSpace::edgeTrajectory replaces its output).
#pragma once

#include <vector>

#include "hyposcope/lattice/search_space.hpp"

namespace hyposcope::search {

inline void appendEdgeTrajectory(const SearchSpace& space, const LatticeState& from, std::uint16_t primitive,
                                 std::uint8_t endSpeed, std::size_t hypothesis, std::vector<TrajectoryPose>& out) {
  std::vector<TrajectoryPose> edge;
  space.edgeTrajectory(from, primitive, endSpeed, hypothesis, edge);
  // Consecutive edges share their joint pose; keep it once.
  const std::size_t skip = (!out.empty() && !edge.empty() && out.back().x == edge.front().x &&
                            out.back().y == edge.front().y) ? 1 : 0;
  out.insert(out.end(), edge.begin() + static_cast<std::ptrdiff_t>(skip), edge.end());
}

}  // namespace hyposcope::search
