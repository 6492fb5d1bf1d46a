// PEH, GEH and GEGRH on the paper's worked cases and over generated problems.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>

#include "planner_fixtures.hpp"

namespace hyposcope {
namespace {

using testing::blankMap;
using testing::fillBox;
using testing::fillDisc;
using testing::invalidJoins;
using testing::makeProblem;
using testing::randomProblem;

SolveResult solve(Mode mode, Problem p, double epsilon = 1.0, TraceSink* sink = nullptr) {
  p.planner.initialEpsilon = epsilon;
  return makePlanner(mode)->solve(p, StopCondition::none(), sink);
}

template <class T>
std::vector<std::pair<std::size_t, const T*>> eventsOf(const RecordingSink& sink, ContextId context = 0) {
  std::vector<std::pair<std::size_t, const T*>> out;
  for (std::size_t i = 0; i < sink.events().size(); ++i) {
    const Event& e = sink.events()[i];
    if (e.context != context) continue;
    if (const auto* p = std::get_if<T>(&e.payload)) out.push_back({i, p});
  }
  return out;
}

// Node id -> lattice state, from the edges the main search generated.
std::map<NodeId, LatticeState> nodeStates(const RecordingSink& sink) {
  std::map<NodeId, LatticeState> states;
  for (const auto& [i, s] : eventsOf<SearchStarted>(sink)) states[s->startNode] = s->start;
  for (const auto& [i, e] : eventsOf<EdgeGenerated>(sink)) {
    if (e->to != kNoNode) states[e->to] = e->toState;
  }
  return states;
}

double minDistanceToBox(const std::vector<TrajectoryPose>& traj, double x0, double y0, double x1, double y1) {
  double best = kInfiniteCost;
  for (const auto& p : traj) {
    const double dx = std::max({x0 - p.x, 0.0, p.x - x1});
    const double dy = std::max({y0 - p.y, 0.0, p.y - y1});
    best = std::min(best, std::hypot(dx, dy));
  }
  return best;
}

Problem pehProblem(std::vector<CostMap> maps, StartState start, double gx, double gy) {
  Problem p = makeProblem(std::move(maps), start, gx, gy, 1.5);
  p.planner.rerouteMaxExpansions = 2000;  // keeps PEH's many reroutes affordable in a test
  return p;
}

SolveResult solveBudget(Mode mode, const Problem& p, std::uint64_t expansions, RecordingSink& sink) {
  StopCondition stop;
  stop.maxExpansions = expansions;  // the worked cases need the first reroutes, not a full plan
  return makePlanner(mode)->solve(p, stop, &sink);
}

// Case 1: an obstacle only in the secondary map within one edge. PEH reroutes that edge in the
// secondary map from the edge's own start node, and the node's cost is the mean of the straight
// edge (primary) and the rerouted edge (secondary).
TEST(MultiHypothesis, Case1NodeCostIsTheMeanOfStraightAndReroutedEdge) {
  CostMap primary = blankMap(30.0, 16.0);
  CostMap secondary = primary;
  fillDisc(secondary, 9.6, 8.0, 0.25);  // crossed by edges out of lattice (4, 0) and (5, 0)
  const Problem p = pehProblem({primary, secondary}, {3.0, 8.0, 0.0, 1.0}, 26.0, 8.0);
  auto space = SearchSpace::build(p).value();
  RecordingSink sink;
  solveBudget(Mode::PEH, p, 150, sink);
  const auto states = nodeStates(sink);
  const auto& events = sink.events();
  // Per-hypothesis g of every node as the events report it.
  std::map<NodeId, std::vector<double>> gh;
  gh[0] = {0.0, 0.0};
  int checked = 0;
  for (std::size_t i = 0; i < events.size(); ++i) {
    if (events[i].context != 0) continue;
    if (const auto* c = std::get_if<NodeCostImproved>(&events[i].payload)) {
      ASSERT_EQ(c->perHypothesis.size(), 2u);
      gh[c->node] = c->perHypothesis;
      continue;
    }
    const auto* rs = std::get_if<RerouteStarted>(&events[i].payload);
    if (!rs || rs->target == kNoNode || rs->hypothesis != 1) continue;
    const RerouteFinished* done = nullptr;
    std::size_t j = i + 1;
    for (; j < events.size() && !done; ++j) {
      if (const auto* rf = std::get_if<RerouteFinished>(&events[j].payload); rf && rf->rerouteContext == rs->rerouteContext) {
        done = rf;
      }
    }
    ASSERT_NE(done, nullptr) << "every reroute must finish";
    if (!done->success) continue;
    // The edge P -> T this reroute replaced in the secondary map, and T's update through it.
    for (std::size_t k = j; k < events.size(); ++k) {
      if (events[k].context != 0) continue;
      if (std::holds_alternative<RerouteStarted>(events[k].payload) ||
          std::holds_alternative<NodeExpanded>(events[k].payload)) break;
      const auto* c = std::get_if<NodeCostImproved>(&events[k].payload);
      if (!c || c->node != rs->target) continue;
      const auto edge = testing::edgeBetween(space, states.at(c->parent), states.at(c->node));
      ASSERT_TRUE(edge.has_value());
      EXPECT_TRUE(edge->validityMask & 1u);
      // Case 1 proper: the edge itself collides in the secondary map. (Otherwise the parent is
      // inside the obstacle there and the reroute is Case 2's; the cost rule is the same.)
      if (!(edge->validityMask & 2u)) ++checked;
      const double primary = gh.at(c->parent)[0] + edge->duration[0];  // the straight edge
      const double rerouted = gh.at(rs->from)[1] + done->cost;         // the rerouted edge
      EXPECT_NEAR(c->perHypothesis[0], primary, 1e-9);
      EXPECT_NEAR(c->perHypothesis[1], rerouted, 1e-9);
      EXPECT_NEAR(c->g, (primary + rerouted) / 2.0, 1e-9);
      break;
    }
  }
  EXPECT_GT(checked, 0) << "no edge colliding only in the secondary map was rerouted";
}

// Case 2: an obstacle spanning several expansions in the secondary map. The reroute starts from
// the last node before it, found through the history, not from the target's parent.
TEST(MultiHypothesis, Case2RerouteStartsBeforeTheObstacle) {
  CostMap primary = blankMap(36.0, 20.0);
  CostMap secondary = primary;
  const double bx0 = 12.0, bx1 = 18.0, by0 = 8.0, by1 = 12.0;
  fillBox(secondary, bx0, by0, bx1, by1);
  const Problem p = pehProblem({primary, secondary}, {3.0, 10.0, 0.0, 1.0}, 32.0, 10.0);
  auto space = SearchSpace::build(p).value();
  RecordingSink sink;
  solveBudget(Mode::PEH, p, 400, sink);
  const auto states = nodeStates(sink);
  int lookBacks = 0;
  for (const auto& [i, rs] : eventsOf<RerouteStarted>(sink)) {
    if (rs->target == kNoNode || rs->hypothesis != 1) continue;
    const Pose2 from = space.pose(states.at(rs->from));
    const Pose2 to = space.pose(states.at(rs->target));
    // From before the obstacle to beyond it, on the straight line through it.
    if (from.x + 0.75 < bx0 && to.x - 0.75 > bx1 && std::abs(from.y - 10.0) < 1.0 && std::abs(to.y - 10.0) < 1.0) {
      ++lookBacks;
    }
  }
  EXPECT_GT(lookBacks, 0) << "no reroute bridged the obstacle from a node before it";
}

// The goal-edge figure: one obstacle only in the secondary map, between start and goal.
TEST(MultiHypothesis, GoalEdgeCostSitsBetweenShAndVeh) {
  CostMap primary = blankMap(36.0, 24.0);
  CostMap secondary = primary;
  const double bx0 = 14.0, bx1 = 20.0, by0 = 9.0, by1 = 15.0;
  fillBox(secondary, bx0, by0, bx1, by1);
  const Problem p = makeProblem({primary, secondary}, {3.0, 12.0, 0.0, 1.0}, 32.0, 12.0, 1.5);
  auto space = SearchSpace::build(p).value();
  const SolveResult sh = solve(Mode::SH, p);
  const SolveResult veh = solve(Mode::VEH, p);
  const SolveResult geh = solve(Mode::GEH, p);
  const SolveResult gegrh = solve(Mode::GEGRH, p);
  for (const auto* r : {&sh, &veh, &geh, &gegrh}) ASSERT_EQ(r->status, SolveStatus::Optimal) << r->message;
  const double dSh = minDistanceToBox(sh.trajectory, bx0, by0, bx1, by1);
  const double dVeh = minDistanceToBox(veh.trajectory, bx0, by0, bx1, by1);
  EXPECT_EQ(dSh, 0.0) << "SH drives through the secondary-only obstacle";
  EXPECT_GT(dVeh, 0.7) << "VEH keeps its footprint clear of it";
  for (const auto* r : {&geh, &gegrh}) {
    // The goal-edge cost averages the primary path and the secondary reroute: it lies between
    // the optimistic SH cost and the cautious VEH cost, and the trajectory stays primary-valid.
    EXPECT_GT(r->searchCost, sh.searchCost + 0.1);
    EXPECT_LT(r->searchCost, veh.searchCost - 0.1);
    EXPECT_EQ(invalidJoins(space, r->path, 1u), 0);
    EXPECT_GT(r->stats.reroutes, 0u);
  }
  EXPECT_GT(gegrh.stats.revisions, 0u);
  EXPECT_LE(gegrh.stats.expansions, geh.stats.expansions) << "revision focuses the search";
}

// The paper's goal-edge figure: a wall that only the secondary map has, reaching down from the
// map's edge across the straight line from start to goal, with open ground below it. SH drives
// straight through it, VEH goes round below it with its footprint clear, and the multi-hypothesis
// trajectory is the compromise the paper draws: it crosses the wall's lower edge, far less deep
// than SH's, because the secondary hypothesis's reroute from a divergence point near that edge is
// cheap. GEGRH shows it; GEH does not in this one-route world (docs/algorithms.md, "What the
// goal-edge case shows here"), and the test says so rather than leave it out; GEH shows it where
// the routes differ (GoalEdgeFigureGehCutsTheEdgeWhenRoutesDiffer below).
constexpr double kWallX0 = 22.0, kWallX1 = 30.0, kWallY0 = 6.0, kWallY1 = 24.0;  // open below y = 6

// The primary map given, the secondary is the same plus the wall.
Problem goalEdgeWorld(const CostMap& primary) {
  CostMap secondary = primary;
  fillBox(secondary, kWallX0, kWallY0, kWallX1, kWallY1);
  Problem p = makeProblem({primary, secondary}, {3.0, 12.0, 0.0, 1.0}, 44.0, 12.0, 1.5);
  // A slow vehicle (2 m/s) can turn away from the wall from a divergence point near it, so the
  // secondary reroute's cost depends on where the path meets the wall, as in the paper's grid.
  p.vehicle.maxSpeed = 2.0;
  p.lattice.speedLevels = {0.5, 1.0, 2.0};
  // The paper's figure is for the paper's Graph Revision and heuristic. With revision_scope
  // avoid, once the wall is marked no later path valid in the secondary may break it there, so
  // GEGRH cannot try a crossing nearer the edge and takes VEH's way round; with the mean
  // heuristic alone it keeps SH's line through the wall's middle (docs/algorithms.md, "GEGRH").
  p.planner.revisionScope = RevisionScope::State;
  p.planner.hypothesisHeuristic = HypothesisHeuristic::Union;
  return p;
}

Problem goalEdgeWall() { return goalEdgeWorld(blankMap(48.0, 24.0)); }

// How far above the wall's open lower edge a trajectory goes while inside the wall's x range
// (negative: it stays below the edge).
double heightAboveWallEdge(const SolveResult& r) {
  double most = -kInfiniteCost;
  for (const auto& q : r.trajectory) {
    if (q.x >= kWallX0 && q.x <= kWallX1) most = std::max(most, q.y - kWallY0);
  }
  return most;
}

TEST(MultiHypothesis, GoalEdgeFigureCrossesTheObstacleEdgeNotItsMiddle) {
  const double wx0 = kWallX0, wx1 = kWallX1, wy0 = kWallY0, wy1 = kWallY1;
  const Problem p = goalEdgeWall();
  auto space = SearchSpace::build(p).value();
  const auto heightAboveEdge = heightAboveWallEdge;
  const SolveResult sh = solve(Mode::SH, p);
  const SolveResult veh = solve(Mode::VEH, p);
  const SolveResult geh = solve(Mode::GEH, p);
  const SolveResult gegrh = solve(Mode::GEGRH, p);
  for (const auto* r : {&sh, &veh, &geh, &gegrh}) {
    ASSERT_EQ(r->status, SolveStatus::Optimal) << r->message;
    EXPECT_EQ(invalidJoins(space, r->path, 1u), 0) << "every final trajectory is valid in the primary map";
  }
  const double sh_h = heightAboveEdge(sh);
  const double vehClear = minDistanceToBox(veh.trajectory, wx0, wy0, wx1, wy1);
  EXPECT_NEAR(sh_h, 6.0, 0.3) << "SH drives straight through the middle of the wall";
  EXPECT_GT(vehClear, 0.7) << "VEH keeps its footprint clear of the wall";
  // GEGRH: nearer the wall than VEH (it enters it), but through its edge, not its middle.
  EXPECT_EQ(minDistanceToBox(gegrh.trajectory, wx0, wy0, wx1, wy1), 0.0);
  EXPECT_GT(heightAboveEdge(gegrh), 0.0);
  EXPECT_LT(heightAboveEdge(gegrh), 0.4 * sh_h) << "GEGRH crosses the wall near its edge";
  EXPECT_GT(gegrh.pathDuration, sh.pathDuration);
  EXPECT_LT(gegrh.pathDuration, veh.pathDuration);
  EXPECT_LT(gegrh.searchCost, geh.searchCost) << "revision found a cheaper compromise than GEH's candidates";
  // GEH: its averaged cost lies between SH's and VEH's, but every goal state it evaluates is
  // reached along the nominally cheapest (straight) path, which shares its secondary reroute; so
  // its trajectory is SH's. Checked so that a change in this behaviour is noticed and documented.
  EXPECT_GT(geh.searchCost, sh.searchCost);
  EXPECT_NEAR(heightAboveEdge(geh), sh_h, 0.3);
}

// GEH's goal-edge figure. On this lattice GEH chooses only between candidates that reach the goal
// along different lattice paths (above: every goal state of the open world is reached cheapest
// along the straight line, so every candidate shares one divergence point). The paper's grid
// gets such paths from ties; here a block that both maps have, ahead of the wall, makes two
// routes: over the block (cheaper in the primary, through the wall's upper half) and under it
// (into the wall's lower edge). SH takes the upper route, VEH the lower one below the wall, and
// GEH, after evaluating candidates from both routes, the lower route across the wall's edge.
constexpr double kBlockX0 = 10.0, kBlockX1 = 16.0, kBlockY0 = 7.5, kBlockY1 = 16.0;

Problem goalEdgeRoutes() {
  CostMap primary = blankMap(48.0, 24.0);
  fillBox(primary, kBlockX0, kBlockY0, kBlockX1, kBlockY1);
  return goalEdgeWorld(primary);
}

TEST(MultiHypothesis, GoalEdgeFigureGehCutsTheEdgeWhenRoutesDiffer) {
  const double wx0 = kWallX0, wx1 = kWallX1, wy0 = kWallY0, wy1 = kWallY1;
  const Problem p = goalEdgeRoutes();
  auto space = SearchSpace::build(p).value();
  const auto heightAboveEdge = heightAboveWallEdge;
  RecordingSink gehSink;
  const SolveResult sh = solve(Mode::SH, p);
  const SolveResult veh = solve(Mode::VEH, p);
  const SolveResult geh = solve(Mode::GEH, p, 1.0, &gehSink);
  for (const auto* r : {&sh, &veh, &geh}) {
    ASSERT_EQ(r->status, SolveStatus::Optimal) << r->message;
    EXPECT_EQ(invalidJoins(space, r->path, 1u), 0) << "every final trajectory is valid in the primary map";
  }
  const double shH = heightAboveEdge(sh);
  EXPECT_GT(shH, 0.5 * (wy1 - wy0)) << "SH drives over the block and through the wall's upper half";
  EXPECT_GT(minDistanceToBox(veh.trajectory, wx0, wy0, wx1, wy1), 0.7) << "VEH keeps its footprint clear";
  // GEH: nearer the wall than VEH (its trajectory enters the wall's box), through its lower edge.
  EXPECT_EQ(minDistanceToBox(geh.trajectory, wx0, wy0, wx1, wy1), 0.0);
  EXPECT_GT(heightAboveEdge(geh), 0.0);
  EXPECT_LT(heightAboveEdge(geh), 0.2 * shH) << "GEH crosses the wall at its edge, not where SH does";
  EXPECT_GT(geh.pathDuration, sh.pathDuration);
  EXPECT_LT(geh.pathDuration, veh.pathDuration);
  EXPECT_GT(geh.searchCost, sh.searchCost);
  EXPECT_LT(geh.searchCost, veh.searchCost);
  // How it got there, from the recorded events: GEH evaluated candidates with different
  // divergence points, the first evaluated candidate (SH's route) cost more than the solution,
  // and the solution is the cheapest evaluated candidate.
  std::set<NodeId> divergences;
  for (const auto& [i, d] : eventsOf<DivergenceFound>(gehSink)) divergences.insert(d->divergenceNode);
  EXPECT_GE(divergences.size(), 2u);
  const auto updates = eventsOf<GoalEdgeCostUpdated>(gehSink);
  ASSERT_FALSE(updates.empty());
  EXPECT_GT(updates.front().second->cost, geh.searchCost + 0.1);
  double cheapest = kInfiniteCost;
  for (const auto& [i, u] : updates) {
    if (u->candidate != kNoNode) cheapest = std::min(cheapest, u->cost);
  }
  EXPECT_NEAR(cheapest, geh.searchCost, 1e-9);
  // GEGRH reaches the same compromise here.
  const SolveResult gegrh = solve(Mode::GEGRH, p);
  ASSERT_EQ(gegrh.status, SolveStatus::Optimal) << gegrh.message;
  EXPECT_GT(heightAboveEdge(gegrh), 0.0);
  EXPECT_LT(heightAboveEdge(gegrh), 0.2 * shH);
  EXPECT_LE(gegrh.searchCost, geh.searchCost + 1e-9);
}

// The shipped examples (datasets/examples/goal_edge*, ROS maps drawn by draw_maps.py there) are
// the worlds built above: every mode plans the same trajectory on the file as on the world.
TEST(MultiHypothesis, GoalEdgeExampleFilesAreTheTestedWorlds) {
  const auto dir = std::filesystem::path(HYPOSCOPE_SOURCE_DIR) / "datasets/examples";
  const std::pair<const char*, Problem> cases[] = {{"goal_edge/goal_edge.json", goalEdgeWall()},
                                                   {"goal_edge_routes/goal_edge_routes.json", goalEdgeRoutes()}};
  for (const auto& [name, built] : cases) {
    auto file = readProblem(dir / name);
    ASSERT_TRUE(file.ok()) << file.error().describe();
    EXPECT_EQ(file->planner.initialEpsilon, 1.0) << name;
    EXPECT_EQ(file->planner.timeLimit, 0.0) << name;
    for (Mode m : {Mode::SH, Mode::VEH, Mode::GEH, Mode::GEGRH}) {
      const SolveResult a = solve(m, *file);
      const SolveResult b = solve(m, built);
      ASSERT_EQ(a.status, SolveStatus::Optimal) << name << " " << modeName(m) << ": " << a.message;
      EXPECT_NEAR(a.pathDuration, b.pathDuration, 1e-6) << name << " " << modeName(m);
      EXPECT_EQ(a.path, b.path) << name << " " << modeName(m);
    }
  }
}

// The failed-reroute policy (docs/algorithms.md, "The Rerouter"). A wall across the whole
// secondary map leaves that hypothesis no way to the goal: every reroute fails, the hypothesis is
// charged the path's own (colliding) cost plus failed_reroute_penalty, and the mean is taken as
// usual, so the solution's averaged cost is SH's plus half the penalty.
// Two maps, 40 m x 16 m; map `walled` (0 = primary, 1 = secondary) has a wall across its whole
// height between start and goal, the other is open.
Problem fullWallProblem(std::size_t walled, std::int64_t rerouteExpansions) {
  CostMap open = blankMap(40.0, 16.0);
  CostMap wall = open;
  fillBox(wall, 18.0, 0.0, 22.0, 16.0);
  std::vector<CostMap> maps{open, open};
  maps[walled] = wall;
  Problem p = makeProblem(std::move(maps), {3.0, 8.0, 0.0, 1.0}, 36.0, 8.0, 1.5);
  p.planner.rerouteMaxExpansions = rerouteExpansions;
  return p;
}

TEST(MultiHypothesis, FailedRerouteChargesThePenalty) {
  const Problem secondaryWalled = fullWallProblem(1, 1000);
  const SolveResult sh = solve(Mode::SH, secondaryWalled);
  ASSERT_EQ(sh.status, SolveStatus::Optimal);
  for (Mode m : {Mode::GEH, Mode::GEGRH}) {
    for (double penalty : {4.0, 10.0}) {
      Problem p = secondaryWalled;
      p.planner.failedReroutePenalty = penalty;
      RecordingSink sink;
      const SolveResult r = solve(m, p, 1.0, &sink);
      ASSERT_EQ(r.status, SolveStatus::Optimal) << modeName(m) << ": " << r.message;
      EXPECT_GT(r.stats.failedReroutes, 0u) << modeName(m);
      EXPECT_EQ(r.stats.failedReroutes, r.stats.reroutes) << modeName(m) << ": no reroute can succeed";
      for (const auto& [i, f] : eventsOf<RerouteFinished>(sink)) EXPECT_FALSE(f->success);
      const auto updates = eventsOf<GoalEdgeCostUpdated>(sink);
      ASSERT_FALSE(updates.empty());
      for (const auto& [i, u] : updates) {
        ASSERT_EQ(u->perHypothesisCost.size(), 2u);
        // Same terrain in both maps: the colliding path costs in the secondary what it costs in
        // the primary, plus the penalty; the goal-edge cost is the mean.
        EXPECT_NEAR(u->perHypothesisCost[1], u->perHypothesisCost[0] + penalty, 1e-6) << modeName(m);
        EXPECT_NEAR(u->cost, (u->perHypothesisCost[0] + u->perHypothesisCost[1]) / 2.0, 1e-9);
        EXPECT_NE(u->candidate, kNoNode) << "the primary trajectory is valid: the candidate stays";
      }
      if (m == Mode::GEH) {
        // GEH keeps SH's line; GEGRH's revisions may settle on a longer primary path.
        EXPECT_NEAR(r.pathDuration, sh.pathDuration, 1e-6);
        EXPECT_NEAR(r.searchCost, sh.pathDuration + penalty / 2.0, 1e-6) << "penalty " << penalty;
      } else {
        EXPECT_GE(r.searchCost, sh.pathDuration + penalty / 2.0 - 1e-6) << "penalty " << penalty;
      }
      EXPECT_EQ(invalidJoins(SearchSpace::build(p).value(), r.path, 1u), 0);
    }
  }
}

// The other way round: the wall only in the primary. SH has no path; the multi-hypothesis modes
// reach the goal through the secondary, but no primary reroute gets past the wall, so every
// candidate is dropped and there is no solution either.
TEST(MultiHypothesis, FailedPrimaryRerouteDropsTheCandidate) {
  const Problem primaryWalled = fullWallProblem(0, 3000);
  EXPECT_EQ(solve(Mode::SH, primaryWalled).status, SolveStatus::NoPath);
  for (Mode m : {Mode::GEH, Mode::GEGRH}) {
    RecordingSink sink;
    const SolveResult r = solve(m, primaryWalled, 1.0, &sink);
    EXPECT_EQ(r.status, SolveStatus::NoPath) << modeName(m) << ": " << r.message;
    const auto updates = eventsOf<GoalEdgeCostUpdated>(sink);
    ASSERT_FALSE(updates.empty()) << modeName(m) << ": the goal is reached through the secondary";
    for (const auto& [i, u] : updates) EXPECT_EQ(u->candidate, kNoNode) << modeName(m);
  }
}

TEST(MultiHypothesis, PropertiesOver200GeneratedProblems) {
  int solved = 0;
  for (std::uint64_t seed = 500; seed < 700; ++seed) {
    const std::size_t hyps = 2 + seed % 2;
    Problem p = randomProblem(seed, hyps);
    p.planner.rerouteMaxExpansions = 2000;
    auto space = SearchSpace::build(p).value();
    const SolveResult sh = solve(Mode::SH, p);
    std::map<Mode, SolveResult> results;
    // PEH reroutes on every colliding edge and is slow by design: it runs on every tenth problem
    // (20 of the 200) so the suite stays within CI's budget.
    std::vector<Mode> modes{Mode::VEH, Mode::GEH, Mode::GEGRH};
    if (seed % 10 == 0) modes.push_back(Mode::PEH);
    for (Mode m : modes) {
      RecordingSink sink;
      results[m] = solve(m, p, 1.0, m == Mode::GEGRH ? &sink : nullptr);
      if (m == Mode::GEGRH) {
        // Graph revision never re-expands a node marked invalid.
        std::set<NodeId> invalid;
        for (const Event& e : sink.events()) {
          if (e.context != 0) continue;
          if (const auto* g = std::get_if<GraphRevised>(&e.payload)) invalid.insert(g->divergenceNode);
          if (const auto* x = std::get_if<NodeExpanded>(&e.payload)) {
            EXPECT_FALSE(invalid.count(x->node)) << "seed " << seed << ": node " << x->node << " re-expanded";
          }
        }
      }
    }
    if (!hasSolution(sh.status)) {
      for (auto& [m, r] : results) EXPECT_FALSE(hasSolution(r.status)) << modeName(m) << " seed " << seed;
      continue;
    }
    ++solved;
    EXPECT_EQ(invalidJoins(space, sh.path, 1u), 0);
    for (auto& [m, r] : results) {
      if (!hasSolution(r.status)) continue;
      EXPECT_EQ(invalidJoins(space, r.path, 1u), 0) << modeName(m) << " seed " << seed;
      EXPECT_GE(r.pathDuration, sh.pathDuration - 1e-6) << modeName(m) << " seed " << seed;
    }
  }
  EXPECT_GT(solved, 150);
}

}  // namespace
}  // namespace hyposcope
