// Reverse driving (docs/search_space.md, "Reverse motion"): the wall a metre ahead, the boxed-in
// start, speed and acceleration limits through every cusp from the trajectory samples, optimality
// against a plain Dijkstra (the heuristic stays admissible), collision-freedom over 200 generated
// problems in SH and over fewer in the other modes, and reverse off planning the shipped problems
// exactly as before (the problem file round trip is in test_problem_io.cpp, the pictures in
// test_reverse_scene.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <queue>
#include <unordered_map>

#include "hyposcope/lattice/control_set.hpp"
#include "planner_fixtures.hpp"
#include "reverse_fixtures.hpp"
#include "planning_fingerprint.hpp"
#include "temp_dir_test.hpp"

namespace hyposcope {
namespace {

using testing::blankMap;
using testing::fillBox;
using testing::fillDisc;
using testing::invalidJoins;
using testing::makeProblem;
using testing::backOutAndTurn;
using testing::enableReverse;
using testing::wallAhead;

SolveResult solve(Mode mode, const Problem& p, double epsilon = 1.0, std::uint64_t maxExpansions = 200000) {
  Problem q = p;
  q.planner.initialEpsilon = epsilon;
  StopCondition stop;
  stop.maxExpansions = maxExpansions;  // by default a bound these small problems never reach when they solve
  return makePlanner(mode)->solve(q, stop, nullptr);
}

// The trajectory's speeds obey the vehicle's limits between every two samples, and the speed
// changes sign only through a standstill sample (a cusp). Returns the number of cusps.
int checkSpeedLimits(const Problem& p, const std::vector<TrajectoryPose>& t, const std::string& what) {
  const VehicleParams& v = p.vehicle;
  int cusps = 0;
  int lastSign = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double s = t[i].speed;
    EXPECT_LE(s, v.maxSpeed + 1e-4) << what << " sample " << i;
    EXPECT_GE(s, -v.maxReverseSpeed - 1e-4) << what << " sample " << i;
    const int sign = s > 1e-6 ? 1 : s < -1e-6 ? -1 : 0;
    if (sign != 0 && lastSign != 0 && sign != lastSign) {
      ++cusps;
      EXPECT_EQ(t[i - 1].speed, 0.0f) << what << ": direction changed at sample " << i << " without stopping";
    }
    if (sign != 0) lastSign = sign;
    if (i == 0) continue;
    const double ds = std::hypot(t[i].x - t[i - 1].x, t[i].y - t[i - 1].y);
    if (ds < 1e-6) continue;
    // v^2 changes by at most 2 a ds between samples (constant acceleration); the chord is a
    // little shorter than the arc, hence the 2% slack.
    const double dv2 = double(t[i].speed) * t[i].speed - double(t[i - 1].speed) * t[i - 1].speed;
    EXPECT_LE(dv2, 2.0 * v.maxAcceleration * ds * 1.02 + 1e-4) << what << " sample " << i;
    EXPECT_GE(dv2, -2.0 * v.maxDeceleration * ds * 1.02 - 1e-4) << what << " sample " << i;
  }
  return cusps;
}

// Every trajectory pose's footprint (inset by 5 cm) misses the lethal cells of the map: checked
// on the map itself, not through the planner's swaths.
bool footprintsFree(const CostMap& map, const VehicleParams& v, const std::vector<TrajectoryPose>& t) {
  const double hl = v.length / 2 - 0.05, hw = v.width / 2 - 0.05;
  for (const auto& q : t) {
    const double c = std::cos(q.heading), s = std::sin(q.heading);
    for (double a = -hl; a <= hl + 1e-9; a += hl / 6) {
      for (double b = -hw; b <= hw + 1e-9; b += hw / 6) {
        const auto cost = map.costAt(q.x + a * c - b * s, q.y + a * s + b * c);
        if (!cost || *cost == kLethalCost) return false;
      }
    }
  }
  return true;
}

TEST(Reverse, AWallAMetreAheadIsLeftInReverse) {
  const SolveResult off = solve(Mode::SH, wallAhead(false));
  EXPECT_EQ(off.status, SolveStatus::NoPath) << off.message;

  const Problem p = wallAhead(true);
  const SolveResult on = solve(Mode::SH, p);
  ASSERT_EQ(on.status, SolveStatus::Optimal) << on.message;
  auto space = SearchSpace::build(p).value();
  EXPECT_EQ(invalidJoins(space, on.path, 1u), 0);
  bool reversed = false;
  for (const auto& s : on.path) reversed = reversed || space.reversing(s);
  EXPECT_TRUE(reversed);
  EXPECT_TRUE(footprintsFree(p.world.at(0), p.vehicle, on.trajectory));
  checkSpeedLimits(p, on.trajectory, "wall");
}

TEST(Reverse, BackingOutAndTurningMakesACuspWithinTheLimits) {
  const Problem p = backOutAndTurn();
  const SolveResult r = solve(Mode::SH, p);
  ASSERT_EQ(r.status, SolveStatus::Optimal) << r.message;
  EXPECT_GE(checkSpeedLimits(p, r.trajectory, "back out"), 1);
  EXPECT_TRUE(footprintsFree(p.world.at(0), p.vehicle, r.trajectory));
}

TEST(Reverse, ABoxedInStartSaysSo) {
  for (const bool reverse : {false, true}) {
    CostMap m = blankMap(12.0, 10.0);
    const VehicleParams v;
    fillBox(m, 5.0 + v.length / 2 + 0.3, 0.0, 12.0, 10.0);   // a wall 0.3 m ahead
    fillBox(m, 0.0, 0.0, 5.0 - v.length / 2 - 0.3, 10.0);    // and 0.3 m behind
    Problem p = makeProblem({std::move(m)}, {5.0, 5.0, 0.0, 0.0}, 5.0, 9.0, 0.5);
    if (reverse) enableReverse(p);
    const SolveResult r = solve(Mode::SH, p);
    EXPECT_EQ(r.status, SolveStatus::NoPath);
    EXPECT_NE(r.message.find("boxed in"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find(reverse ? "forward or reverse" : "reverse driving is off"), std::string::npos)
        << r.message;
    EXPECT_LE(r.stats.expansions, 1u);
  }
}

// Boxed in in the newest map only: the older map is free, so the multi-hypothesis modes could
// search its free space, but no trajectory the robot can drive leaves the start; they stop at once
// as SH does (before this, GEGRH spent its whole budget dropping every goal it reached).
TEST(Reverse, AStartBoxedInInTheNewestMapStopsEveryMultiHypothesisMode) {
  CostMap newest = blankMap(12.0, 10.0);
  const VehicleParams v;
  // Thin walls 0.3 m ahead and behind, across the map: the goal beyond is free but out of reach.
  fillBox(newest, 5.0 + v.length / 2 + 0.3, 0.0, 5.0 + v.length / 2 + 0.8, 10.0);
  fillBox(newest, 5.0 - v.length / 2 - 0.8, 0.0, 5.0 - v.length / 2 - 0.3, 10.0);
  const Problem p = makeProblem({std::move(newest), blankMap(12.0, 10.0)}, {5.0, 5.0, 0.0, 0.0}, 10.0, 5.0, 0.5);
  for (Mode m : {Mode::PEH, Mode::GEH, Mode::GEGRH}) {
    const SolveResult r = solve(m, p);
    SCOPED_TRACE(std::string(modeName(m)) + ": " + r.message);
    EXPECT_EQ(r.status, SolveStatus::NoPath);
    EXPECT_NE(r.message.find("boxed in"), std::string::npos);
    EXPECT_NE(r.message.find("in the primary (newest) map"), std::string::npos);
    EXPECT_EQ(r.stats.expansions, 0u);
  }
  // The same start with the older map as the newest: solved, it is the newest map that decides.
  Problem swapped = p;
  swapped.world = WorldStack::create({p.world.at(1), p.world.at(0)}).value();
  EXPECT_TRUE(hasSolution(solve(Mode::GEGRH, swapped).status));
}

TEST(Reverse, ControlSetAddsReversePrimitivesAfterTheForwardOnes) {
  LatticeParams l;
  const VehicleParams v;
  const auto forward = ControlSet::build(v, l).value();
  l.reverse = true;
  const auto both = ControlSet::build(v, l).value();
  ASSERT_GT(both.size(), forward.size());
  for (std::size_t i = 0; i < both.size(); ++i) {
    const Primitive& p = both.at(static_cast<std::uint16_t>(i));
    EXPECT_EQ(p.reverse, i >= forward.size());
    if (i < forward.size()) {
      EXPECT_EQ(p.dx, forward.at(static_cast<std::uint16_t>(i)).dx);  // forward ids unchanged
      continue;
    }
    // Driven backwards: the motion points away from the heading the vehicle faces.
    const double h = headingAngle(p.startHeading);
    EXPECT_LT(p.dx * std::cos(h) + p.dy * std::sin(h), 0.0) << "primitive " << i;
  }
}

// Plain Dijkstra over the same lattice, written independently of the engine.
double dijkstraCost(const Problem& problem) {
  auto space = SearchSpace::build(problem).value();
  using Item = std::pair<double, LatticeState>;
  auto cmp = [](const Item& a, const Item& b) { return a.first > b.first; };
  std::priority_queue<Item, std::vector<Item>, decltype(cmp)> q(cmp);
  std::unordered_map<LatticeState, double, LatticeStateHash> dist;
  dist[space.startState()] = 0.0;
  q.push({0.0, space.startState()});
  std::vector<EdgeEval> out;
  while (!q.empty()) {
    auto [d, u] = q.top();
    q.pop();
    if (d > dist[u]) continue;
    if (space.isGoal(u)) return d;
    space.successors(u, out);
    for (const auto& e : out) {
      if (e.verdict != EdgeVerdict::Kept || !e.usableIn(0)) continue;
      const double nd = d + e.duration[0];
      auto it = dist.find(e.to);
      if (it == dist.end() || nd < it->second) {
        dist[e.to] = nd;
        q.push({nd, e.to});
      }
    }
  }
  return kInfiniteCost;
}

// A small cluttered map (14 m x 10 m) with the robot at rest, facing any lattice heading, and in
// half of the problems a wall across its way 0.5 to 1.5 m ahead of the bumper.
Problem reverseProblem(std::uint64_t seed, std::size_t hyps) {
  Rng rng(seed);
  const VehicleParams v;
  // The start on a cell centre: the planning grid then holds the map's cells exactly (off-centre,
  // it samples the nearest cell, up to half a cell off: docs/search_space.md, "Planning grid").
  auto centre = [](double v) { return (std::floor(v / 0.25) + 0.5) * 0.25; };
  const double sx = centre(rng.uniform(4.0, 10.0)), sy = centre(rng.uniform(3.0, 7.0));
  const double heading = headingAngle(static_cast<int>(rng.below(kNumHeadings)));
  std::vector<CostMap> maps;
  const int discs = 3 + static_cast<int>(rng.below(5));
  std::vector<std::array<double, 3>> shapes;
  for (int i = 0; i < discs; ++i) shapes.push_back({rng.uniform(0.0, 14.0), rng.uniform(0.0, 10.0), rng.uniform(0.4, 1.2)});
  const bool wall = rng.chance(0.5);
  const double gap = v.length / 2 + rng.uniform(0.5, 1.5);
  for (std::size_t h = 0; h < hyps; ++h) {
    CostMap m = blankMap(14.0, 10.0);
    for (const auto& d : shapes) {
      if (std::hypot(d[0] - sx, d[1] - sy) > d[2] + 1.2 && (h == 0 || rng.chance(0.7))) fillDisc(m, d[0], d[1], d[2]);
    }
    if (wall) {  // a row of discs 0.4 m apart across the heading: a wall with no gap
      for (double w = -2.5; w <= 2.5; w += 0.4) {
        fillDisc(m, sx + (gap + 0.3) * std::cos(heading) - w * std::sin(heading),
                 sy + (gap + 0.3) * std::sin(heading) + w * std::cos(heading), 0.3);
      }
    }
    maps.push_back(std::move(m));
  }
  const double gx = sx < 7.0 ? rng.uniform(10.0, 12.5) : rng.uniform(1.5, 4.0);
  Problem p = makeProblem(std::move(maps), {sx, sy, heading, 0.0}, gx, rng.uniform(2.0, 8.0), 1.0);
  p.planner.unknownPolicy = UnknownPolicy::Lethal;  // off the map is not drivable, as footprintsFree checks
  enableReverse(p);
  return p;
}

TEST(Reverse, AraStarAtEpsilonOneMatchesDijkstraWithReverseEdges) {
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const Problem p = reverseProblem(seed, 1);
    const SolveResult r = solve(Mode::SH, p, 1.0);
    if (r.status == SolveStatus::InvalidStart || r.status == SolveStatus::InvalidGoal) continue;
    const double reference = dijkstraCost(p);
    if (!std::isfinite(reference)) {
      EXPECT_EQ(r.status, SolveStatus::NoPath) << "seed " << seed;
      continue;
    }
    ASSERT_EQ(r.status, SolveStatus::Optimal) << "seed " << seed << ": " << r.message;
    EXPECT_NEAR(r.searchCost, reference, 1e-6) << "seed " << seed;
    ++compared;
  }
  EXPECT_GE(compared, 6);
}

TEST(Reverse, SolutionsAreCollisionFreeAndWithinLimitsOver200Problems) {
  int solved = 0, reversing = 0, cusps = 0;
  for (std::uint64_t seed = 1000; seed < 1200; ++seed) {
    const Problem p = reverseProblem(seed, 1);
    const SolveResult r = solve(Mode::SH, p, 2.0);
    if (!hasSolution(r.status)) continue;
    ++solved;
    const std::string what = "seed " + std::to_string(seed);
    auto space = SearchSpace::build(p).value();
    EXPECT_EQ(invalidJoins(space, r.path, 1u), 0) << what;
    EXPECT_TRUE(footprintsFree(p.world.at(0), p.vehicle, r.trajectory)) << what;
    cusps += checkSpeedLimits(p, r.trajectory, what);
    reversing += std::any_of(r.trajectory.begin(), r.trajectory.end(), [](const TrajectoryPose& q) { return q.speed < 0.0f; });
  }
  EXPECT_GT(solved, 150);
  // The problems make the planner reverse and change direction, not only drive forward.
  EXPECT_GT(reversing, 20);
  EXPECT_GT(cusps, 10);
}

TEST(Reverse, EveryModeAndTheReroutesPlanWithReverseMotion) {
  for (const Mode mode : kAllModes) {
    for (const RerouteSearch reroutes : {RerouteSearch::Forward, RerouteSearch::Backward}) {
      if (reroutes == RerouteSearch::Backward && !isMultiHypothesis(mode)) continue;
      int solved = 0, reversed = 0;
      for (std::uint64_t seed = 2000; seed < 2008; ++seed) {
        Problem p = reverseProblem(seed, 2);
        p.planner.goalReroutes = reroutes;
        // PEH reroutes at every edge a secondary map disputes: short reroutes keep it to seconds.
        p.planner.rerouteMaxExpansions = mode == Mode::PEH ? 200 : 2000;
        // The first solutions are what this checks; the budget stops the slow modes' refinement.
        const SolveResult r = solve(mode, p, 2.0, mode == Mode::PEH ? 800 : 3000);
        if (!hasSolution(r.status)) continue;
        ++solved;
        const std::string what = std::string(modeName(mode)) + " seed " + std::to_string(seed);
        EXPECT_TRUE(footprintsFree(p.world.at(0), p.vehicle, r.trajectory)) << what;
        checkSpeedLimits(p, r.trajectory, what);
        reversed += std::any_of(r.trajectory.begin(), r.trajectory.end(), [](const TrajectoryPose& q) { return q.speed < 0.0f; });
      }
      EXPECT_GE(solved, 4) << modeName(mode);
      EXPECT_GE(reversed, 1) << modeName(mode);
    }
  }
}

// Reverse off, the planner gives exactly what it gave before reverse driving existed on shipped
// field221 and demo problems in every mode: status, counters, cost, path and trajectory.
TEST(Reverse, OffPlansTheShippedProblemsAsBefore) {
  const std::filesystem::path root(HYPOSCOPE_SOURCE_DIR);
  const auto expected = nlohmann::json::parse(testing::slurp(root / "tests/data/planning_fingerprint.json"));
  const auto actual = testing::planningFingerprint(root / "datasets");
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i) EXPECT_EQ(actual[i], expected[i]) << actual[i].dump();
}

TEST(Reverse, ReverseFasterThanForwardIsRejected) {
  Problem p = wallAhead(true);
  p.vehicle.maxReverseSpeed = p.vehicle.maxSpeed + 1.0;
  const auto space = SearchSpace::build(p);
  ASSERT_FALSE(space.ok());
  EXPECT_NE(space.error().message.find("max_reverse_speed"), std::string::npos);
}

}  // namespace
}  // namespace hyposcope
