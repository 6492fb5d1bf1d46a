#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "hyposcope/lattice/control_set.hpp"
#include "hyposcope/world/cost_map.hpp"
#include "hyposcope/lattice/kinodynamics.hpp"

namespace hyposcope {
namespace {

constexpr double kTol = 1e-7;

// Independent feasibility check: propagate the interval of speeds reachable at each sample from
// v0 (v^2 may grow by at most 2 a ds and shrink by at most 2 d ds per step, and never exceed the
// sample's cap, recomputed here from the sample curvature). Feasible iff v1 is in the final interval.
bool bruteFeasible(const Primitive& p, const VehicleParams& v, double v0, double v1, double terrainCap) {
  auto cap = [&](const PrimitiveSample& s) {
    double c = std::min(v.maxSpeed, terrainCap);
    if (s.curvature != 0.0) c = std::min(c, std::sqrt(v.maxLateralAcceleration / std::abs(s.curvature)));
    return c;
  };
  if (v0 > cap(p.samples[0]) + kSpeedTolerance) return false;
  double lo = v0, hi = v0;
  for (std::size_t i = 1; i < p.samples.size(); ++i) {
    const double ds = p.samples[i].s - p.samples[i - 1].s;
    const double c = cap(p.samples[i]);
    hi = std::min(c, std::sqrt(hi * hi + 2.0 * v.maxAcceleration * ds));
    lo = std::sqrt(std::max(0.0, lo * lo - 2.0 * v.maxDeceleration * ds));
    if (lo > c + kSpeedTolerance) return false;
  }
  return v1 >= lo - kSpeedTolerance && v1 <= hi + kSpeedTolerance;
}

TEST(Kinodynamics, TerrainCapIsLinearInCostDownToTheFloor) {
  VehicleParams v;
  EXPECT_DOUBLE_EQ(terrainSpeedCap(v, 0), 4.0);
  EXPECT_DOUBLE_EQ(terrainSpeedCap(v, kMaxTraversableCost), 1.0);
  EXPECT_NEAR(terrainSpeedCap(v, 100), 4.0 * (1.0 - 0.75 * 100.0 / 253.0), 1e-12);
  EXPECT_GT(terrainSpeedCap(v, 10), terrainSpeedCap(v, 11));
}

TEST(Kinodynamics, EveryEdgeOfTheControlSetRespectsItsLimits) {
  const VehicleParams v;
  const LatticeParams l;
  const ControlSet cs = ControlSet::build(v, l).value();
  std::size_t feasible = 0, infeasible = 0;
  std::vector<double> speeds;
  for (const Primitive& p : cs.all()) {
    const ProfileInputs in = makeProfileInputs(p, v);
    ASSERT_EQ(in.samples(), p.samples.size());
    for (std::uint8_t cost : {std::uint8_t{0}, std::uint8_t{90}, std::uint8_t{200}, kMaxTraversableCost}) {
      const double terrain = terrainSpeedCap(v, cost);
      for (double v0 : l.speedLevels) {
        for (double v1 : l.speedLevels) {
          const EdgeKinematics k = integrateEdge(in, v, v0, v1, terrain);
          const EdgeKinematics kp = edgeSpeedProfile(in, v, v0, v1, terrain, speeds);
          ASSERT_EQ(k.feasible, kp.feasible);
          EXPECT_EQ(k.feasible, bruteFeasible(p, v, v0, v1, terrain))
              << "primitive " << p.id << " " << v0 << " -> " << v1 << " cost " << int(cost);
          if (!k.feasible) {
            ++infeasible;
            EXPECT_EQ(k.duration, std::numeric_limits<double>::infinity());
            continue;
          }
          ++feasible;
          EXPECT_DOUBLE_EQ(k.duration, kp.duration);
          ASSERT_EQ(speeds.size(), p.samples.size());
          EXPECT_NEAR(speeds.front(), v0, kTol);
          EXPECT_NEAR(speeds.back(), v1, kTol);
          double duration = 0.0, top = 0.0;
          for (std::size_t i = 0; i < speeds.size(); ++i) {
            const auto& s = p.samples[i];
            top = std::max(top, speeds[i]);
            EXPECT_LE(speeds[i], terrain + kTol);
            EXPECT_LE(speeds[i], v.maxSpeed + kTol);
            EXPECT_LE(speeds[i] * speeds[i] * std::abs(s.curvature), v.maxLateralAcceleration + kTol) << p.id;
            if (i == 0) continue;
            const double ds = s.s - p.samples[i - 1].s;
            const double dv2 = speeds[i] * speeds[i] - speeds[i - 1] * speeds[i - 1];
            EXPECT_LE(dv2, 2.0 * v.maxAcceleration * ds + kTol);
            EXPECT_GE(dv2, -2.0 * v.maxDeceleration * ds - kTol);
            duration += 2.0 * ds / (speeds[i] + speeds[i - 1]);
          }
          EXPECT_NEAR(k.duration, duration, 1e-9);
          EXPECT_NEAR(k.maxSpeed, top, 1e-12);
          EXPECT_GE(k.duration, p.length / v.maxSpeed - 1e-12);
        }
      }
    }
  }
  // Both outcomes occur, so neither branch above is vacuous.
  EXPECT_GT(feasible, 1000u);
  EXPECT_GT(infeasible, 1000u);
}

TEST(Kinodynamics, TightArcsCapTheSpeed) {
  const VehicleParams v;
  const ControlSet cs = ControlSet::build(v, {}).value();
  for (const Primitive& p : cs.all()) {
    if (p.maxAbsCurvature == 0.0) continue;
    const double cap = std::sqrt(v.maxLateralAcceleration * (1.0 / p.maxAbsCurvature));
    const ProfileInputs in = makeProfileInputs(p, v);
    const double faster = std::min(v.maxSpeed, cap + 0.3);
    if (faster > cap) {
      // Entering and leaving above the arc's cap is impossible when the arc touches an end.
      const bool arcAtStart = p.samples.front().curvature != 0.0;
      const bool arcAtEnd = p.samples.back().curvature != 0.0;
      if (arcAtStart) {
        EXPECT_FALSE(integrateEdge(in, v, faster, 0.5, v.maxSpeed).feasible) << p.id;
      }
      if (arcAtEnd) {
        EXPECT_FALSE(integrateEdge(in, v, 0.5, faster, v.maxSpeed).feasible) << p.id;
      }
    }
    EXPECT_LE(integrateEdge(in, v, 0.5, 0.5, v.maxSpeed).maxSpeed, cap + 1e-9);
  }
}

TEST(Kinodynamics, StraightDurationsMatchTheClosedForm) {
  VehicleParams v;
  Primitive p;
  const int n = 100;  // 10 m straight
  for (int i = 0; i <= n; ++i) p.samples.push_back({0.1 * i, 0.0, 0.0, 0.0, 0.1 * i});
  const ProfileInputs in = makeProfileInputs(p, v);
  // 0.5 -> 4 m/s needs (16 - 0.25) / 2 = 7.875 m; then 2.125 m at 4 m/s.
  const EdgeKinematics k = integrateEdge(in, v, 0.5, 4.0, v.maxSpeed);
  ASSERT_TRUE(k.feasible);
  // (The cap is reached between two samples, so the sampled profile differs by ~1e-5 s.)
  EXPECT_NEAR(k.duration, 3.5 + 2.125 / 4.0, 1e-4);
  EXPECT_DOUBLE_EQ(k.maxSpeed, 4.0);
  // 4 -> 0.5 m/s brakes over 3.94 m: feasible; 0.5 -> 4 over a 5 m straight is not.
  EXPECT_TRUE(integrateEdge(in, v, 4.0, 0.5, v.maxSpeed).feasible);
  Primitive shortP;
  for (int i = 0; i <= 50; ++i) shortP.samples.push_back({0.1 * i, 0.0, 0.0, 0.0, 0.1 * i});
  EXPECT_FALSE(integrateEdge(makeProfileInputs(shortP, v), v, 0.5, 4.0, v.maxSpeed).feasible);
  // Terrain cap below the start speed: infeasible; at it: constant speed.
  EXPECT_FALSE(integrateEdge(in, v, 2.0, 1.0, 1.5).feasible);
  const EdgeKinematics crawl = integrateEdge(in, v, 1.0, 1.0, 1.0);
  ASSERT_TRUE(crawl.feasible);
  EXPECT_NEAR(crawl.duration, 10.0, 1e-9);
}

}  // namespace
}  // namespace hyposcope
