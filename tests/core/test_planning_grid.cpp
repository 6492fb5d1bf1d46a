#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "hyposcope/lattice/heuristic.hpp"
#include "hyposcope/lattice/planning_grid.hpp"

namespace hyposcope {
namespace {

WorldStack stack(std::vector<CostMap> maps) { return WorldStack::create(std::move(maps)).value(); }

TEST(PlanningGrid, ResolutionDividesTheSpacingAndLatticePointsAreCellCentres) {
  auto m = CostMap::create(100, 50, 0.3, {0.0, 0.0, 0.0}).value();  // 30 m x 15 m
  const GridFrame f = makeGridFrame(stack({m}), 4.0, 5.0, 1.0).value();
  EXPECT_EQ(f.cellsPerSpacing, 3);  // round(1 / 0.3)
  EXPECT_NEAR(f.resolution, 1.0 / 3.0, 1e-12);
  const CellIndex c = f.latticeToCell(2, -1);
  const auto centre = f.cellCenter(c.x, c.y);
  EXPECT_NEAR(centre[0], 6.0, 1e-12);
  EXPECT_NEAR(centre[1], 4.0, 1e-12);
  EXPECT_EQ(f.worldToCell(6.0, 4.0), c);
  // The grid covers the map: both corners are inside.
  const CellIndex lo = f.worldToCell(0.01, 0.01);
  const CellIndex hi = f.worldToCell(29.99, 14.99);
  EXPECT_TRUE(f.inBounds(lo.x, lo.y));
  EXPECT_TRUE(f.inBounds(hi.x, hi.y));
  EXPECT_FALSE(f.inBounds(f.worldToCell(-0.5, 1.0).x, 0));
  // Spacing finer than the map: one cell per lattice step.
  EXPECT_EQ(makeGridFrame(stack({m}), 4.0, 5.0, 0.1).value().cellsPerSpacing, 1);
}

TEST(PlanningGrid, CoarserResamplingKeepsEveryLethalCell) {
  auto primary = CostMap::create(40, 40, 0.25, {0.0, 0.0, 0.0}).value();
  auto fine = CostMap::create(200, 200, 0.05, {0.013, -0.021, 0.1}).value();  // rotated, shifted
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pick(0, 199);
  std::vector<std::array<double, 2>> lethal;
  for (int i = 0; i < 40; ++i) {
    const int cx = pick(rng), cy = pick(rng);
    fine.setCellCost(cx, cy, kLethalCost);
    lethal.push_back(fine.cellCenter(cx, cy));
  }
  fine.setCellCost(10, 10, 120);
  const GridFrame f = makeGridFrame(stack({primary, fine}), 5.0, 5.0, 1.0).value();
  ASSERT_EQ(f.cellsPerSpacing, 4);
  const auto out = resampleMap(fine, f);
  for (const auto& p : lethal) {
    const CellIndex c = f.worldToCell(p[0], p[1]);
    ASSERT_TRUE(f.inBounds(c.x, c.y));
    EXPECT_EQ(out[f.index(c.x, c.y)], kLethalCost);
  }
  const auto q = fine.cellCenter(10, 10);
  const CellIndex c = f.worldToCell(q[0], q[1]);
  EXPECT_GE(out[f.index(c.x, c.y)], 120);
  // Far outside the rotated map: unknown.
  EXPECT_EQ(out[f.index(f.width - 1, 0)], kUnknownCost);
}

TEST(PlanningGrid, FinerResamplingIsNearest) {
  auto primary = CostMap::create(20, 20, 0.5, {0.0, 0.0, 0.0}).value();
  auto coarse = CostMap::create(10, 10, 1.0, {0.0, 0.0, 0.0}).value();
  coarse.setCellCost(3, 4, kLethalCost);  // world [3, 4] x [4, 5]
  coarse.setCellCost(5, 5, 77);
  const GridFrame f = makeGridFrame(stack({primary, coarse}), 0.25, 0.25, 1.0).value();
  ASSERT_EQ(f.cellsPerSpacing, 2);
  const auto out = resampleMap(coarse, f);
  for (int cy = 0; cy < f.height; ++cy) {
    for (int cx = 0; cx < f.width; ++cx) {
      const auto p = f.cellCenter(cx, cy);
      const auto expected = coarse.costAt(p[0], p[1]);
      EXPECT_EQ(out[f.index(cx, cy)], expected.value_or(kUnknownCost)) << cx << "," << cy;
    }
  }
}

TEST(PlanningGrid, UnknownPolicyMapsUnknownCells) {
  const std::vector<std::uint8_t> raw{0, 17, kMaxTraversableCost, kLethalCost, kUnknownCost};
  EXPECT_EQ(effectiveCosts(raw, UnknownPolicy::Lethal, 200), (std::vector<std::uint8_t>{0, 17, 253, 254, 254}));
  EXPECT_EQ(effectiveCosts(raw, UnknownPolicy::Free, 200), (std::vector<std::uint8_t>{0, 17, 253, 254, 0}));
  EXPECT_EQ(effectiveCosts(raw, UnknownPolicy::Costly, 200), (std::vector<std::uint8_t>{0, 17, 253, 254, 200}));
}

TEST(PlanningGrid, GoalStepsMatchANaiveRelaxation) {
  GridFrame f;
  f.resolution = 0.5;
  f.width = 30;
  f.height = 20;
  std::mt19937 rng(3);
  std::bernoulli_distribution wall(0.25);
  std::vector<std::uint8_t> free(f.cellCount());
  for (auto& c : free) c = wall(rng) ? 0 : 1;
  const double gx = 7.3, gy = 4.1, radius = 1.0;
  const auto steps = goalStepDistances(f, free, gx, gy, radius);
  // Naive: sources by sampling each square densely, then relax until nothing changes.
  std::vector<std::uint32_t> ref(f.cellCount(), kUnreachableSteps);
  for (int cy = 0; cy < f.height; ++cy) {
    for (int cx = 0; cx < f.width; ++cx) {
      const auto c = f.cellCenter(cx, cy);
      bool touches = false;
      for (int a = 0; a <= 20 && !touches; ++a) {
        for (int b = 0; b <= 20 && !touches; ++b) {
          const double x = c[0] - 0.25 + 0.025 * a, y = c[1] - 0.25 + 0.025 * b;
          touches = std::hypot(x - gx, y - gy) <= radius;
        }
      }
      if (touches && free[f.index(cx, cy)]) ref[f.index(cx, cy)] = 0;
    }
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (int cy = 0; cy < f.height; ++cy) {
      for (int cx = 0; cx < f.width; ++cx) {
        if (!free[f.index(cx, cy)]) continue;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            if (!f.inBounds(cx + dx, cy + dy)) continue;
            const std::uint32_t n = ref[f.index(cx + dx, cy + dy)];
            if (n != kUnreachableSteps && n + 1 < ref[f.index(cx, cy)]) {
              ref[f.index(cx, cy)] = n + 1;
              changed = true;
            }
          }
        }
      }
    }
  }
  EXPECT_EQ(steps, ref);
  EXPECT_GT(std::count(steps.begin(), steps.end(), 0u), 0);
  EXPECT_GT(std::count(steps.begin(), steps.end(), kUnreachableSteps), 0);
  EXPECT_DOUBLE_EQ(pathLengthLowerBound(2.0, 7, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(pathLengthLowerBound(4.0, 7, 0.5), 4.0);
  EXPECT_DOUBLE_EQ(pathLengthLowerBound(0.0, 0, 0.5), 0.0);
  EXPECT_TRUE(std::isinf(pathLengthLowerBound(0.0, kUnreachableSteps, 0.5)));
}

}  // namespace
}  // namespace hyposcope
