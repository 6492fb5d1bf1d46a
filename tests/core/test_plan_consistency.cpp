// Plan consistency: deviation between consecutive plans and the side-switch detector, on hand-made
// plans around a hand-made obstacle.
#include <gtest/gtest.h>

#include <cmath>

#include "hyposcope/drive/plan_consistency.hpp"
#include "planner_fixtures.hpp"

namespace hyposcope {
namespace {

// A 20 x 10 m grid (0.25 m cells) with a 2 x 2 m block centred at (10, 5).
CostMap gridWithBlock() {
  CostMap m = testing::blankMap(20, 10);
  testing::fillBox(m, 9.0, 4.0, 11.0, 6.0);
  return m;
}

// From (1, 5) to (19, 5), bulging to y = 5 + bulge around x = 10.
Path2 around(double bulge, double noise = 0.0) {
  Path2 p;
  for (int i = 0; i <= 90; ++i) {
    const double x = 1.0 + 0.2 * i;
    const double y = 5.0 + bulge * std::exp(-std::pow((x - 10.0) / 3.0, 2)) + noise * std::sin(7.0 * i);
    p.push_back({x, y});
  }
  return p;
}

TEST(PlanConsistency, ClustersAreTheConnectedLethalCells) {
  CostMap m = gridWithBlock();
  m.mutableData()[2 * m.width() + 2] = kLethalCost;   // a single cell: below minCells
  m.mutableData()[30 * m.width() + 70] = kUnknownCost;  // unknown is not an obstacle
  const auto clusters = obstacleClusters(m);
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_EQ(clusters[0].cells.size(), 64u);
  EXPECT_NEAR(clusters[0].minX, 9.125, 1e-9);
  EXPECT_NEAR(clusters[0].maxY, 5.875, 1e-9);
  EXPECT_EQ(obstacleClusters(m, 1).size(), 2u);
}

TEST(PlanConsistency, IdenticalPlansDeviateByNothingAndSwitchNothing) {
  const auto clusters = obstacleClusters(gridWithBlock());
  const PlanPairComparison c = comparePlans(around(2.5), around(2.5), clusters);
  EXPECT_NEAR(c.horizon, pathLength(around(2.5)), 1e-9);
  EXPECT_NEAR(c.meanDeviation, 0.0, 1e-9);
  EXPECT_NEAR(c.maxDeviation, 0.0, 1e-9);
  EXPECT_EQ(c.sideSwitches, 0);
}

TEST(PlanConsistency, SmallLateralNoiseIsNoSideSwitch) {
  const auto clusters = obstacleClusters(gridWithBlock());
  for (double bulge : {2.5, -2.5}) {
    const PlanPairComparison c = comparePlans(around(bulge), around(bulge, 0.15), clusters);
    EXPECT_EQ(c.sideSwitches, 0) << bulge;
    EXPECT_GT(c.meanDeviation, 0.01);
    EXPECT_LT(c.maxDeviation, 0.2);
  }
}

TEST(PlanConsistency, PassingTheBlockOnTheOtherSideIsOneSwitch) {
  const auto clusters = obstacleClusters(gridWithBlock());
  const PlanPairComparison c = comparePlans(around(2.5), around(-2.5), clusters);
  EXPECT_EQ(c.sideSwitches, 1);
  // At x = 10 the plans are 5 m apart vertically; the nearest point of the other lies on its slope.
  EXPECT_GT(c.maxDeviation, 4.0);
  EXPECT_LE(c.maxDeviation, 5.0 + 1e-9);
  // Either order, and starting the later plan part way along the earlier one.
  EXPECT_EQ(comparePlans(around(-2.5), around(2.5), clusters).sideSwitches, 1);
  Path2 later = around(-2.5);
  later.erase(later.begin(), later.begin() + 10);
  const PlanPairComparison part = comparePlans(around(2.5), later, clusters);
  EXPECT_EQ(part.sideSwitches, 1);
  EXPECT_NEAR(part.horizon, pathLength(later), 0.3);
  // A plan that bends away from the block on the same side passes it on the same side.
  EXPECT_EQ(comparePlans(around(2.5), around(4.0), clusters).sideSwitches, 0);
}

}  // namespace
}  // namespace hyposcope
