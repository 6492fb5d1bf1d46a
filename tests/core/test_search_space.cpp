#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <numbers>
#include <queue>
#include <thread>
#include <unordered_map>

#include "hyposcope/lattice/search_space.hpp"
#include "search_space_fixtures.hpp"

namespace hyposcope {
namespace {

using testing_fixtures::blockRect;
using testing_fixtures::freeMap;
using testing_fixtures::goalAt;
using testing_fixtures::makeProblem;

// Time along a straight of length len from v0 to v1 under the default limits (a = 1, d = 2 m/s^2,
// top 4 m/s): accelerate, cruise if the top speed is reached, brake (the time-optimal profile).
double straightTime(double v0, double v1, double len, double cap = 4.0) {
  const double a = 1.0, d = 2.0;
  const double s = (v1 * v1 - v0 * v0 + 2.0 * d * len) / (2.0 * (a + d));
  const double peak = std::min(cap, std::sqrt(v0 * v0 + 2.0 * a * s));
  const double accel = (peak * peak - v0 * v0) / (2.0 * a);
  const double brake = (peak * peak - v1 * v1) / (2.0 * d);
  return (peak - v0) / a + (peak - v1) / d + (len - accel - brake) / peak;
}

const EdgeEval* findEdge(const std::vector<EdgeEval>& edges, std::int32_t dx, std::int32_t dy, int endHeading,
                         int endSpeed) {
  for (const auto& e : edges) {
    if (e.to.x == dx && e.to.y == dy && e.to.heading == endHeading && e.to.speed == endSpeed) return &e;
  }
  return nullptr;
}

TEST(SearchSpace, BuildSnapsTheStartAndAnchorsTheLattice) {
  Problem p = makeProblem({freeMap(40, 40, 0.25)}, {3.1, 4.2, 0.4, 1.6}, goalAt(8.0, 5.0));
  auto ss = SearchSpace::build(p);
  ASSERT_TRUE(ss.ok()) << ss.error().describe();
  const LatticeState s = ss->startState();
  EXPECT_EQ(s.x, 0);
  EXPECT_EQ(s.y, 0);
  EXPECT_EQ(s.heading, 1);  // 0.4 rad is nearest atan(1/2)
  EXPECT_EQ(s.speed, 2);    // 1.6 m/s is nearest 2.0 of {0.5, 1, 2, 3, 4}
  const Pose2 start = ss->pose(s);
  EXPECT_DOUBLE_EQ(start.x, 3.1);
  EXPECT_DOUBLE_EQ(start.y, 4.2);
  EXPECT_DOUBLE_EQ(ss->pose({2, -1, 4, 0}).x, 5.1);
  EXPECT_DOUBLE_EQ(ss->pose({2, -1, 4, 0}).y, 3.2);
  EXPECT_DOUBLE_EQ(ss->speed(s), 2.0);
  // Lattice points sit at cell centres of the planning grid (k = 4 cells per metre).
  const GridFrame& f = ss->gridFrame();
  EXPECT_EQ(f.cellsPerSpacing, 4);
  EXPECT_DOUBLE_EQ(f.resolution, 0.25);
  const auto c = f.cellCenter(f.originX + 8, f.originY - 4);
  EXPECT_NEAR(c[0], 5.1, 1e-12);
  EXPECT_NEAR(c[1], 3.2, 1e-12);
}

TEST(SearchSpace, ZeroTopSpeedAndInvalidParametersAreErrors) {
  Problem p = makeProblem({freeMap(40, 40, 0.25)}, {2, 2, 0, 0}, goalAt(8, 8));
  p.vehicle.maxSpeed = 0.0;
  EXPECT_EQ(SearchSpace::build(p).error().kind, ErrorKind::Invalid);
  p.vehicle.maxSpeed = 0.3;  // below every speed level: no usable speed at all
  EXPECT_EQ(SearchSpace::build(p).error().kind, ErrorKind::Invalid);
  p.vehicle.maxSpeed = 4.0;
  p.lattice.speedLevels = {};
  EXPECT_EQ(SearchSpace::build(p).error().kind, ErrorKind::Invalid);
  p.lattice.speedLevels = {1.0};
  p.vehicle.minTurningRadius = 500.0;
  EXPECT_FALSE(SearchSpace::build(p).ok());
}

TEST(SearchSpace, SuccessorsCoverEveryPrimitiveAndEndSpeed) {
  Problem p = makeProblem({freeMap(80, 80, 0.25)}, {10, 10, 0, 1.0}, goalAt(15, 10));
  auto ss = SearchSpace::build(p).value();
  std::vector<EdgeEval> out;
  ss.successors(ss.startState(), out);
  const std::size_t prims = ss.controlSet().idsFrom(0).size();
  ASSERT_EQ(out.size(), prims * p.lattice.speedLevels.size());
  std::size_t kept = 0;
  for (const auto& e : out) {
    EXPECT_EQ(e.validityMask, 1u);
    EXPECT_NE(e.verdict, EdgeVerdict::OutsideMap);
    if (e.verdict == EdgeVerdict::Kept) {
      ++kept;
      EXPECT_TRUE(e.usableIn(0));
      EXPECT_GE(e.duration[0], ss.controlSet().at(e.primitive).length / p.vehicle.maxSpeed);
    } else {
      EXPECT_EQ(e.verdict, EdgeVerdict::Kinodynamic);
      EXPECT_EQ(e.duration[0], kInfiniteCost);
    }
  }
  EXPECT_GT(kept, prims);  // constant speed everywhere plus some changes
  // 1 m straight from 1 m/s back to 1 m/s: speed up, then brake (about 0.79 s, not 1 s).
  const EdgeEval* e = findEdge(out, 1, 0, 0, 1);
  ASSERT_NE(e, nullptr);
  EXPECT_NEAR(e->duration[0], straightTime(1.0, 1.0, 1.0), 1e-3);
  EXPECT_LT(e->duration[0], 1.0);
  // 1 -> 4 m/s needs 7.5 m at 1 m/s^2: infeasible on every primitive.
  for (const auto& x : out) {
    if (x.to.speed == 4) {
      EXPECT_EQ(x.verdict, EdgeVerdict::Kinodynamic);
    }
  }
  // evaluate() agrees with successors().
  const EdgeEval single = ss.evaluate(ss.startState(), e->primitive, 1);
  EXPECT_EQ(single.to, e->to);
  EXPECT_EQ(single.duration[0], e->duration[0]);
  EXPECT_EQ(single.validityMask, e->validityMask);
}

TEST(SearchSpace, ValidityMasksFollowEachHypothesis) {
  // Three 20 m x 20 m maps; an obstacle 2 m ahead of the start in hypotheses 0 and 2 only.
  CostMap h0 = freeMap(80, 80, 0.25);
  CostMap h1 = freeMap(80, 80, 0.25);
  CostMap h2 = freeMap(80, 80, 0.25);
  blockRect(h0, 12.0, 9.5, 12.5, 10.5);
  blockRect(h2, 12.0, 9.5, 12.5, 10.5);
  Problem p = makeProblem({h0, h1, h2}, {10, 10, 0, 1.0}, goalAt(18, 10));
  auto ss = SearchSpace::build(p).value();
  EXPECT_EQ(ss.numHypotheses(), 3u);
  std::vector<EdgeEval> out;
  ss.successors(ss.startState(), out);
  const EdgeEval* shortStraight = findEdge(out, 1, 0, 0, 1);
  const EdgeEval* longStraight = findEdge(out, 4, 0, 0, 1);
  ASSERT_NE(shortStraight, nullptr);
  ASSERT_NE(longStraight, nullptr);
  // Footprint front reaches 1 + 0.75 = 1.75 m: clear of the block at 2 m.
  EXPECT_EQ(shortStraight->validityMask, 0b111u);
  EXPECT_EQ(longStraight->validityMask, 0b010u);
  EXPECT_EQ(longStraight->feasibleMask, 0b010u);
  EXPECT_EQ(longStraight->duration[0], kInfiniteCost);
  EXPECT_EQ(longStraight->duration[2], kInfiniteCost);
  EXPECT_NEAR(longStraight->duration[1], straightTime(1.0, 1.0, 4.0), 1e-3);
  EXPECT_EQ(ss.stateValidityMask(ss.startState()), 0b111u);
  EXPECT_EQ(ss.stateValidityMask({2, 0, 0, 0}), 0b010u);
  EXPECT_EQ(ss.stateValidityMask({2, 3, 0, 0}), 0b111u);
}

TEST(SearchSpace, TerrainCostSlowsTheEdgeInThatHypothesisOnly) {
  CostMap h0 = freeMap(80, 80, 0.25);
  CostMap h1 = freeMap(80, 80, 0.25);
  blockRect(h1, 9.0, 8.0, 16.0, 12.0, kMaxTraversableCost);
  Problem p = makeProblem({h0, h1}, {10, 10, 0, 1.0}, goalAt(18, 10));
  auto ss = SearchSpace::build(p).value();
  const LatticeState fast{0, 0, 0, 3};  // 3 m/s
  std::vector<EdgeEval> out;
  ss.successors(fast, out);
  const EdgeEval* e = findEdge(out, 4, 0, 0, 3);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->validityMask, 0b11u);
  EXPECT_EQ(e->feasibleMask, 0b01u);  // the terrain cap is 1 m/s in hypothesis 1
  EXPECT_NEAR(e->duration[0], straightTime(3.0, 3.0, 4.0), 1e-3);
  const EdgeEval* slow = findEdge(out, 4, 0, 0, 1);  // 3 -> 1 m/s
  ASSERT_NE(slow, nullptr);
  EXPECT_TRUE(slow->usableIn(0));
  EXPECT_FALSE(slow->usableIn(1));  // v0 = 3 m/s is already above the 1 m/s cap at the start
  std::vector<EdgeEval> crawl;
  ss.successors({0, 0, 0, 1}, crawl);
  const EdgeEval* c = findEdge(crawl, 4, 0, 0, 1);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->feasibleMask, 0b11u);
  EXPECT_NEAR(c->duration[1], 4.0, 1e-9);  // held at the 1 m/s terrain cap all the way
  EXPECT_NEAR(c->duration[0], straightTime(1.0, 1.0, 4.0), 1e-3);
}

TEST(SearchSpace, RotatedAndShiftedSecondaryMapsAreResampled) {
  // Hypothesis 1 is rotated by 90 degrees and shifted; its lethal cell block lands 3 m ahead.
  CostMap h0 = freeMap(80, 80, 0.25);
  auto h1 = CostMap::create(40, 40, 0.5, {30.0, 0.0, std::numbers::pi / 2}).value();
  // Local (lx, ly) -> world (30 - ly, lx). World x in [12.5, 13.5], y in [9.5, 10.5] is
  // local ly in [16.5, 17.5], lx in [9.5, 10.5]: cells x 19..20, y 33..34.
  for (int cx = 19; cx <= 20; ++cx) {
    for (int cy = 33; cy <= 34; ++cy) h1.setCellCost(cx, cy, kLethalCost);
  }
  Problem p = makeProblem({h0, h1}, {10, 10, 0, 1.0}, goalAt(18, 10));
  auto ss = SearchSpace::build(p).value();
  std::vector<EdgeEval> out;
  ss.successors(ss.startState(), out);
  EXPECT_EQ(findEdge(out, 1, 0, 0, 1)->validityMask, 0b11u);
  EXPECT_EQ(findEdge(out, 4, 0, 0, 1)->validityMask, 0b01u);
  EXPECT_EQ(ss.stateValidityMask({3, 0, 0, 0}), 0b01u);
  EXPECT_EQ(ss.stateValidityMask({3, 4, 0, 0}), 0b11u);
}

TEST(SearchSpace, OutsideTheGridIsOutsideMap) {
  Problem p = makeProblem({freeMap(40, 40, 0.25)}, {7.5, 5.0, 0, 1.0}, goalAt(2, 5));
  auto ss = SearchSpace::build(p).value();
  std::vector<EdgeEval> out;
  ss.successors(ss.startState(), out);
  // The map ends at x = 10 m: the 4 m straight's footprint (to 7.5 + 4.75) leaves it, the 1 m
  // straight's (to 9.25) does not.
  const EdgeEval* far = findEdge(out, 4, 0, 0, 1);
  ASSERT_NE(far, nullptr);
  EXPECT_EQ(far->verdict, EdgeVerdict::OutsideMap);
  EXPECT_EQ(far->validityMask, 0u);
  EXPECT_EQ(far->duration[0], kInfiniteCost);
  EXPECT_NE(findEdge(out, 1, 0, 0, 1)->verdict, EdgeVerdict::OutsideMap);
  EXPECT_EQ(ss.stateValidityMask({100, 0, 0, 0}), 0u);
}

TEST(SearchSpace, UnknownPolicyDecidesUnknownCells) {
  CostMap h0 = freeMap(80, 80, 0.25);
  blockRect(h0, 12.0, 9.0, 13.0, 11.0, kUnknownCost);
  Problem p = makeProblem({h0}, {10, 10, 0, 1.0}, goalAt(18, 10));
  std::vector<EdgeEval> out;
  p.planner.unknownPolicy = UnknownPolicy::Lethal;
  SearchSpace::build(p).value().successors({0, 0, 0, 1}, out);
  EXPECT_EQ(findEdge(out, 4, 0, 0, 1)->validityMask, 0u);
  p.planner.unknownPolicy = UnknownPolicy::Free;
  SearchSpace::build(p).value().successors({0, 0, 0, 3}, out);
  EXPECT_NEAR(findEdge(out, 4, 0, 0, 3)->duration[0], straightTime(3.0, 3.0, 4.0), 1e-3);
  p.planner.unknownPolicy = UnknownPolicy::Costly;
  p.planner.unknownCost = kMaxTraversableCost;  // cap = 1 m/s
  SearchSpace::build(p).value().successors({0, 0, 0, 3}, out);
  EXPECT_EQ(findEdge(out, 4, 0, 0, 3)->validityMask, 1u);
  EXPECT_EQ(findEdge(out, 4, 0, 0, 3)->feasibleMask, 0u);
  EXPECT_EQ(findEdge(out, 4, 0, 0, 3)->verdict, EdgeVerdict::Kinodynamic);
}

TEST(SearchSpace, GoalTestUsesPositionAndOptionalHeading) {
  Problem p = makeProblem({freeMap(80, 80, 0.25)}, {5, 5, 0, 1.0}, goalAt(10, 5));
  p.goal.positionTolerance = 1.0;
  auto any = SearchSpace::build(p).value();
  EXPECT_TRUE(any.isGoal({5, 0, 7, 0}));
  EXPECT_TRUE(any.isGoal({4, 0, 0, 0}));
  EXPECT_FALSE(any.isGoal({4, 1, 0, 0}));  // sqrt(2) > 1
  EXPECT_FALSE(any.isGoal({3, 0, 0, 0}));
  EXPECT_TRUE(any.goalReachableInPrimary());
  p.goal.heading = std::numbers::pi / 2;
  p.goal.headingTolerance = 0.5;
  auto headed = SearchSpace::build(p).value();
  EXPECT_TRUE(headed.isGoal({5, 0, 4, 0}));
  EXPECT_TRUE(headed.isGoal({5, 0, 3, 0}));   // 63.4 deg, within 0.5 rad of 90
  EXPECT_FALSE(headed.isGoal({5, 0, 2, 0}));  // 45 deg
  EXPECT_FALSE(headed.isGoal({5, 0, 12, 0}));
  // A goal inside an obstacle in the primary is not reachable.
  CostMap blocked = freeMap(80, 80, 0.25);
  blockRect(blocked, 8.0, 3.0, 12.0, 7.0);
  Problem q = makeProblem({blocked}, {5, 5, 0, 1.0}, goalAt(10, 5));
  q.goal.positionTolerance = 0.5;
  EXPECT_FALSE(SearchSpace::build(q).value().goalReachableInPrimary());
}

TEST(SearchSpace, TrajectoryFollowsThePrimitiveWithItsProfile) {
  Problem p = makeProblem({freeMap(80, 80, 0.25)}, {10, 10, 0, 1.0}, goalAt(15, 10));
  auto ss = SearchSpace::build(p).value();
  const auto ids = ss.controlSet().idsFrom(0);
  const std::uint16_t longStraight = ids[1];
  std::vector<TrajectoryPose> traj;
  ss.edgeTrajectory({0, 0, 0, 1}, longStraight, 2, 0, traj);  // 1 -> 2 m/s over 4 m
  const Primitive& prim = ss.controlSet().at(longStraight);
  ASSERT_EQ(traj.size(), prim.samples.size());
  EXPECT_FLOAT_EQ(traj.front().x, 10.0f);
  EXPECT_FLOAT_EQ(traj.back().x, 14.0f);
  EXPECT_FLOAT_EQ(traj.front().speed, 1.0f);
  EXPECT_FLOAT_EQ(traj.back().speed, 2.0f);
  // Time-optimal: accelerate at 1 m/s^2, then brake at 2 m/s^2 to arrive at 2 m/s. The crossing
  // is where 1 + 2 s = 4 + 4 (4 - s), s = 19 / 6 m, at sqrt(1 + 19 / 3) = 2.71 m/s.
  float top = 0.f;
  for (const auto& t : traj) top = std::max(top, t.speed);
  EXPECT_NEAR(top, std::sqrt(1.0 + 19.0 / 3.0), 0.05);
  for (std::size_t i = 1; i < traj.size(); ++i) {
    const double ds = traj[i].x - traj[i - 1].x;
    const double dv2 = double(traj[i].speed) * traj[i].speed - double(traj[i - 1].speed) * traj[i - 1].speed;
    EXPECT_LE(dv2, 2.0 * 1.0 * ds + 1e-4);
    EXPECT_GE(dv2, -2.0 * 2.0 * ds - 1e-4);
  }
}

// Exact cost-to-go over the explicit lattice graph (every state reachable from the start), by a
// reverse Dijkstra from the goal states. An edge counts when usable(e) and costs cost(e).
struct CostToGo {
  std::vector<LatticeState> states;
  std::vector<double> cost;
};
CostToGo bruteForceCostToGo(const SearchSpace& ss, const std::function<bool(const EdgeEval&)>& usable,
                            const std::function<double(const EdgeEval&)>& cost) {
  CostToGo r;
  std::unordered_map<std::uint64_t, std::size_t> index;
  std::vector<std::vector<std::pair<std::size_t, double>>> reverse;  // to -> (from, cost)
  auto intern = [&](const LatticeState& s) {
    auto [it, inserted] = index.try_emplace(packState(s), r.states.size());
    if (inserted) {
      r.states.push_back(s);
      reverse.emplace_back();
    }
    return it->second;
  };
  intern(ss.startState());
  std::vector<EdgeEval> out;
  for (std::size_t i = 0; i < r.states.size(); ++i) {
    const LatticeState s = r.states[i];
    if (ss.isGoal(s)) continue;  // the search stops at the goal
    ss.successors(s, out);
    for (const auto& e : out) {
      if (e.verdict != EdgeVerdict::Kept || !usable(e)) continue;
      const std::size_t j = intern(e.to);
      reverse[j].push_back({i, cost(e)});
    }
  }
  r.cost.assign(r.states.size(), kInfiniteCost);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  for (std::size_t i = 0; i < r.states.size(); ++i) {
    if (ss.isGoal(r.states[i])) {
      r.cost[i] = 0.0;
      open.push({0.0, i});
    }
  }
  while (!open.empty()) {
    const auto [c, i] = open.top();
    open.pop();
    if (c > r.cost[i]) continue;
    for (const auto& [from, w] : reverse[i]) {
      if (c + w < r.cost[from]) {
        r.cost[from] = c + w;
        open.push({c + w, from});
      }
    }
  }
  return r;
}

// A wall at x = 9..10 m between start and goal: hypothesis 0 leaves a gap at the top (y > 13 m),
// hypothesis 1 at the bottom (y < 3 m).
Problem wallProblem() {
  CostMap h0 = freeMap(80, 64, 0.25);
  CostMap h1 = freeMap(80, 64, 0.25);
  blockRect(h0, 9.0, 0.0, 10.0, 13.0);
  blockRect(h1, 9.0, 3.0, 10.0, 16.0);
  Problem p = makeProblem({h0, h1}, {7.0, 8.0, std::numbers::pi / 2, 1.0}, goalAt(12.0, 8.0, 1.0));
  return p;
}

void expectAdmissible(const SearchSpace& ss, const CostToGo& truth, const std::function<double(const LatticeState&)>& h,
                      const char* what) {
  std::size_t finite = 0;
  for (std::size_t i = 0; i < truth.states.size(); ++i) {
    if (truth.cost[i] == kInfiniteCost) continue;
    ++finite;
    EXPECT_LE(h(truth.states[i]), truth.cost[i] + 1e-9)
        << what << " at (" << truth.states[i].x << "," << truth.states[i].y << ")";
  }
  EXPECT_GT(finite, 100u) << what;
  (void)ss;
}

TEST(SearchSpace, HeuristicIsAdmissibleAgainstBruteForceOptimalCosts) {
  auto ss = SearchSpace::build(wallProblem()).value();
  ss.prepareHeuristic(FreeSpace::Primary);
  ss.prepareHeuristic(FreeSpace::Any);
  ss.prepareHeuristic(FreeSpace::Every);
  ss.prepareHeuristicFor(1);
  auto minUsable = [](const EdgeEval& e) {
    double c = kInfiniteCost;
    for (std::size_t h = 0; h < 2; ++h) {
      if (e.usableIn(h)) c = std::min(c, e.duration[h]);
    }
    return c;
  };
  const CostToGo primary = bruteForceCostToGo(
      ss, [](const EdgeEval& e) { return e.usableIn(0); }, [](const EdgeEval& e) { return e.duration[0]; });
  expectAdmissible(ss, primary, [&](const LatticeState& s) { return ss.heuristic(s, FreeSpace::Primary); }, "primary");
  const CostToGo inH1 = bruteForceCostToGo(
      ss, [](const EdgeEval& e) { return e.usableIn(1); }, [](const EdgeEval& e) { return e.duration[1]; });
  expectAdmissible(ss, inH1, [&](const LatticeState& s) { return ss.heuristicIn(s, 1); }, "hypothesis 1");
  const CostToGo any = bruteForceCostToGo(ss, [](const EdgeEval& e) { return e.feasibleMask != 0; }, minUsable);
  expectAdmissible(ss, any, [&](const LatticeState& s) { return ss.heuristic(s, FreeSpace::Any); }, "any");
  // Every: the walls together close the corridor to the vehicle (only the planning grid's unknown
  // border rows, traversable under the default Costly policy, stay open to the 2D search), and
  // Every's free set is the smallest of the three.
  EXPECT_GE(ss.heuristic(ss.startState(), FreeSpace::Every), ss.heuristic(ss.startState(), FreeSpace::Primary));
  const CostToGo every = bruteForceCostToGo(
      ss, [](const EdgeEval& e) { return e.feasibleMask == 0b11u; }, minUsable);
  EXPECT_EQ(every.cost[0], kInfiniteCost);
  const std::size_t start = 0;
  EXPECT_EQ(primary.states[start], ss.startState());
  // The wall makes the 2D search matter: the heuristic at the start beats the straight line bound.
  const double straight = (5.0 - 1.0) / ss.vehicle().maxSpeed;
  EXPECT_GT(ss.heuristic(ss.startState(), FreeSpace::Primary), straight + 0.5);
  EXPECT_LT(primary.cost[start], kInfiniteCost);
  EXPECT_LE(ss.heuristic(ss.startState(), FreeSpace::Primary), primary.cost[start]);
  EXPECT_LE(ss.heuristic(ss.startState(), FreeSpace::Any), ss.heuristic(ss.startState(), FreeSpace::Primary));
  // Without a prepared table: the straight-line bound.
  auto fresh = SearchSpace::build(wallProblem()).value();
  EXPECT_NEAR(fresh.heuristic(fresh.startState(), FreeSpace::Primary), straight, 1e-12);
}

TEST(SearchSpace, TwoSearchSpacesBuiltConcurrentlyAgree) {
  CostMap h0 = freeMap(160, 160, 0.25);
  CostMap h1 = freeMap(160, 160, 0.25);
  blockRect(h0, 14.0, 8.0, 16.0, 30.0);
  blockRect(h1, 20.0, 0.0, 22.0, 25.0, 120);
  const Problem p = makeProblem({h0, h1}, {10, 10, 0.3, 1.0}, goalAt(30, 30));
  std::vector<EdgeEval> a, b;
  double ha = 0.0, hb = 0.0;
  auto work = [&p](std::vector<EdgeEval>& out, double& h) {
    auto ss = SearchSpace::build(p).value();
    ss.prepareHeuristic(FreeSpace::Any);
    h = ss.heuristic(ss.startState(), FreeSpace::Any);
    std::vector<EdgeEval> edges;
    for (int x = 0; x < 20; ++x) {
      for (int hd = 0; hd < kNumHeadings; ++hd) {
        ss.successors({x, x / 2, static_cast<std::uint8_t>(hd), static_cast<std::uint8_t>(x % 5)}, edges);
        out.insert(out.end(), edges.begin(), edges.end());
      }
    }
  };
  std::thread ta(work, std::ref(a), std::ref(ha));
  std::thread tb(work, std::ref(b), std::ref(hb));
  ta.join();
  tb.join();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(ha, hb);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].to, b[i].to);
    EXPECT_EQ(a[i].validityMask, b[i].validityMask);
    EXPECT_EQ(a[i].duration, b[i].duration);
    EXPECT_EQ(a[i].verdict, b[i].verdict);
  }
}

}  // namespace
}  // namespace hyposcope
