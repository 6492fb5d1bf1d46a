// Small hand-made and generated planning problems shared by the planner tests.
#pragma once

#include <cmath>
#include <optional>
#include <vector>

#include "hyposcope/search/planner.hpp"
#include "hyposcope/problem/problem.hpp"
#include "hyposcope/base/rng.hpp"
#include "hyposcope/lattice/search_space.hpp"

namespace hyposcope::testing {

inline CostMap blankMap(double width, double height, double resolution = 0.25, Pose2 origin = {}) {
  return CostMap::create(static_cast<int>(std::lround(width / resolution)),
                         static_cast<int>(std::lround(height / resolution)), resolution, origin)
      .value();
}

// Marks every cell whose centre lies in the axis-aligned box [x0, x1] x [y0, y1] (world frame).
inline void fillBox(CostMap& m, double x0, double y0, double x1, double y1, std::uint8_t cost = kLethalCost) {
  for (int cy = 0; cy < m.height(); ++cy) {
    for (int cx = 0; cx < m.width(); ++cx) {
      const auto c = m.cellCenter(cx, cy);
      if (c[0] >= x0 && c[0] <= x1 && c[1] >= y0 && c[1] <= y1) m.setCellCost(cx, cy, cost);
    }
  }
}

inline void fillDisc(CostMap& m, double x, double y, double r, std::uint8_t cost = kLethalCost) {
  for (int cy = 0; cy < m.height(); ++cy) {
    for (int cx = 0; cx < m.width(); ++cx) {
      const auto c = m.cellCenter(cx, cy);
      if (std::hypot(c[0] - x, c[1] - y) <= r) m.setCellCost(cx, cy, cost);
    }
  }
}

inline Problem makeProblem(std::vector<CostMap> maps, StartState start, double goalX, double goalY,
                           double tolerance = 1.0) {
  Problem p;
  p.name = "test";
  p.world = WorldStack::create(std::move(maps)).value();
  p.start = start;
  p.goal.x = goalX;
  p.goal.y = goalY;
  p.goal.positionTolerance = tolerance;
  p.planner.timeLimit = 0.0;  // no deadline: tests must not depend on the machine's speed
  return p;
}

// A random cluttered problem: 24 m x 16 m, start on the left, goal on the right, discs that
// differ between hypotheses (some only in older maps, some moved).
inline Problem randomProblem(std::uint64_t seed, std::size_t hyps) {
  Rng rng(seed);
  std::vector<CostMap> maps;
  struct Disc {
    double x, y, r;
    std::uint32_t presentMask;
  };
  std::vector<Disc> discs;
  const int n = 6 + static_cast<int>(rng.below(8));
  for (int i = 0; i < n; ++i) {
    Disc d{rng.uniform(5.0, 19.0), rng.uniform(1.0, 15.0), rng.uniform(0.5, 1.6), 0};
    for (std::size_t h = 0; h < hyps; ++h) {
      if (rng.chance(0.7)) d.presentMask |= 1u << h;
    }
    discs.push_back(d);
  }
  for (std::size_t h = 0; h < hyps; ++h) {
    CostMap m = blankMap(24.0, 16.0);
    for (const auto& d : discs) {
      if ((d.presentMask >> h) & 1u) fillDisc(m, d.x, d.y, d.r);
    }
    maps.push_back(std::move(m));
  }
  return makeProblem(std::move(maps), {2.5, 8.0, 0.0, 1.0}, 21.0, 8.0, 1.5);
}

// The primitive that leads from a to b, or nullopt.
inline std::optional<EdgeEval> edgeBetween(const SearchSpace& space, const LatticeState& a, const LatticeState& b) {
  std::vector<EdgeEval> out;
  space.successors(a, out);
  for (const auto& e : out) {
    if (e.to == b) return e;
  }
  return std::nullopt;
}

// Checks that consecutive states of a path are joined by edges whose validity masks include
// `requiredMask`; returns the number of joins that are not.
inline int invalidJoins(const SearchSpace& space, const std::vector<LatticeState>& path, std::uint32_t requiredMask) {
  int bad = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const auto e = edgeBetween(space, path[i - 1], path[i]);
    if (!e || (e->validityMask & requiredMask) != requiredMask) ++bad;
  }
  return bad;
}

}  // namespace hyposcope::testing
