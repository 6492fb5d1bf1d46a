// SH and VEH: ARA* against a plain Dijkstra, collision-freedom, the epsilon bound, concurrency
// and bad input.
#include <gtest/gtest.h>

#include <map>
#include <queue>
#include <thread>
#include <unordered_map>

#include "planner_fixtures.hpp"

namespace hyposcope {
namespace {

using testing::blankMap;
using testing::fillBox;
using testing::invalidJoins;
using testing::makeProblem;
using testing::randomProblem;

// Plain Dijkstra over the same lattice, written independently of the engine.
double dijkstraCost(const Problem& problem, std::uint32_t requiredMask) {
  auto space = SearchSpace::build(problem).value();
  using Item = std::pair<double, LatticeState>;
  auto cmp = [](const Item& a, const Item& b) { return a.first > b.first; };
  std::priority_queue<Item, std::vector<Item>, decltype(cmp)> q(cmp);
  std::unordered_map<LatticeState, double, LatticeStateHash> dist;
  const LatticeState s = space.startState();
  dist[s] = 0.0;
  q.push({0.0, s});
  std::vector<EdgeEval> out;
  while (!q.empty()) {
    auto [d, u] = q.top();
    q.pop();
    if (d > dist[u]) continue;
    if (space.isGoal(u)) return d;
    space.successors(u, out);
    for (const auto& e : out) {
      if (e.verdict != EdgeVerdict::Kept || (e.validityMask & requiredMask) != requiredMask) continue;
      if (!std::isfinite(e.duration[0])) continue;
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

SolveResult solve(Mode mode, Problem p, double epsilon = 1.0, TraceSink* sink = nullptr) {
  p.planner.initialEpsilon = epsilon;
  return makePlanner(mode)->solve(p, StopCondition::none(), sink);
}

TEST(Planner, AraStarAtEpsilonOneMatchesDijkstra) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const Problem p = randomProblem(seed, 2);
    const double reference = dijkstraCost(p, 1u);
    const SolveResult r = solve(Mode::SH, p, 1.0);
    if (!std::isfinite(reference)) {
      EXPECT_EQ(r.status, SolveStatus::NoPath) << "seed " << seed;
      continue;
    }
    ASSERT_EQ(r.status, SolveStatus::Optimal) << "seed " << seed << ": " << r.message;
    EXPECT_NEAR(r.searchCost, reference, 1e-6) << "seed " << seed;
    EXPECT_NEAR(r.pathDuration, reference, 1e-6) << "seed " << seed;
    // VEH against Dijkstra restricted to edges valid in both maps.
    const double vehRef = dijkstraCost(p, 3u);
    const SolveResult v = solve(Mode::VEH, p, 1.0);
    if (std::isfinite(vehRef)) {
      ASSERT_EQ(v.status, SolveStatus::Optimal) << "seed " << seed;
      EXPECT_NEAR(v.searchCost, vehRef, 1e-6) << "seed " << seed;
    } else {
      EXPECT_EQ(v.status, SolveStatus::NoPath) << "seed " << seed;
    }
  }
}

TEST(Planner, SolutionsAreCollisionFreeOver200Problems) {
  int solvedSh = 0, solvedVeh = 0;
  for (std::uint64_t seed = 100; seed < 300; ++seed) {
    const std::size_t hyps = 2 + seed % 2;
    const Problem p = randomProblem(seed, hyps);
    auto space = SearchSpace::build(p).value();
    const SolveResult sh = solve(Mode::SH, p, 2.0);
    if (hasSolution(sh.status)) {
      ++solvedSh;
      EXPECT_EQ(invalidJoins(space, sh.path, 1u), 0) << "SH seed " << seed;
      EXPECT_TRUE(space.isGoal(sh.path.back()));
      EXPECT_EQ(sh.path.front(), space.startState());
    }
    const SolveResult veh = solve(Mode::VEH, p, 2.0);
    if (hasSolution(veh.status)) {
      ++solvedVeh;
      EXPECT_EQ(invalidJoins(space, veh.path, (1u << hyps) - 1), 0) << "VEH seed " << seed;
      // VEH's edges are a subset of SH's: it can never be faster.
      ASSERT_TRUE(hasSolution(sh.status));
      EXPECT_GE(veh.pathDuration, sh.pathDuration - 1e-6) << "seed " << seed;
    }
  }
  // The generated problems must exercise the planner, not all fail.
  EXPECT_GT(solvedSh, 150);
  EXPECT_GT(solvedVeh, 50);
}

TEST(Planner, EveryPublishedSolutionRespectsItsEpsilonBound) {
  for (std::uint64_t seed = 20; seed < 40; ++seed) {
    const Problem p = randomProblem(seed, 2);
    const SolveResult optimal = solve(Mode::SH, p, 1.0);
    if (!hasSolution(optimal.status)) continue;
    RecordingSink sink;
    const SolveResult r = solve(Mode::SH, p, 3.0, &sink);
    ASSERT_EQ(r.status, SolveStatus::Optimal);
    int published = 0;
    for (const Event& e : sink.events()) {
      if (const auto* s = std::get_if<SolutionImproved>(&e.payload)) {
        ++published;
        EXPECT_LE(s->cost, s->epsilon * optimal.searchCost + 1e-6) << "seed " << seed;
      }
    }
    EXPECT_GE(published, 1);
    EXPECT_NEAR(r.searchCost, optimal.searchCost, 1e-6);
  }
}

TEST(Planner, TwoPlannersInParallelGiveTheSameResultsAsAlone) {
  const Problem a = randomProblem(7, 3);
  const Problem b = randomProblem(8, 3);
  const SolveResult aloneA = solve(Mode::VEH, a, 2.0);
  const SolveResult aloneB = solve(Mode::SH, b, 2.0);
  SolveResult parA, parB;
  std::thread ta([&] { parA = solve(Mode::VEH, a, 2.0); });
  std::thread tb([&] { parB = solve(Mode::SH, b, 2.0); });
  ta.join();
  tb.join();
  EXPECT_EQ(parA.status, aloneA.status);
  EXPECT_EQ(parA.path, aloneA.path);
  EXPECT_EQ(parA.stats.expansions, aloneA.stats.expansions);
  EXPECT_EQ(parB.path, aloneB.path);
  EXPECT_EQ(parB.stats.expansions, aloneB.stats.expansions);
}

TEST(Planner, BadInputGivesAStatusNotACrash) {
  // Start in collision.
  CostMap m = blankMap(20.0, 10.0);
  fillBox(m, 1.0, 4.0, 4.0, 6.0);
  EXPECT_EQ(solve(Mode::SH, makeProblem({m}, {2.5, 5.0, 0.0, 0.0}, 17.0, 5.0)).status, SolveStatus::InvalidStart);
  // Goal in collision.
  CostMap g = blankMap(20.0, 10.0);
  fillBox(g, 14.0, 2.0, 20.0, 8.0);
  EXPECT_EQ(solve(Mode::SH, makeProblem({g}, {2.5, 5.0, 0.0, 0.0}, 17.0, 5.0)).status, SolveStatus::InvalidGoal);
  // Goal outside every map.
  EXPECT_EQ(solve(Mode::VEH, makeProblem({blankMap(20.0, 10.0)}, {2.5, 5.0, 0.0, 0.0}, 50.0, 5.0)).status,
            SolveStatus::InvalidGoal);
  // Zero top speed.
  Problem z = makeProblem({blankMap(20.0, 10.0)}, {2.5, 5.0, 0.0, 0.0}, 17.0, 5.0);
  z.vehicle.maxSpeed = 0.0;
  const SolveResult zr = solve(Mode::SH, z);
  EXPECT_EQ(zr.status, SolveStatus::InvalidProblem);
  EXPECT_NE(zr.message.find("max_speed"), std::string::npos) << zr.message;
  // An empty control set is refused with an error, not planned with.
  const auto empty = ControlSet::fromPrimitives({});
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.error().message.find("no primitives"), std::string::npos);
  // A turning radius no turn can satisfy leaves only straights: still a definite answer, not a hang.
  Problem e = makeProblem({blankMap(20.0, 10.0)}, {2.5, 5.0, 0.0, 0.0}, 17.0, 5.0);
  e.vehicle.minTurningRadius = 100.0;
  const SolveResult er = solve(Mode::SH, e);
  ASSERT_EQ(er.status, SolveStatus::Optimal) << er.message;
  for (const LatticeState& s : er.path) EXPECT_EQ(s.heading, 0) << "only straight primitives remain";
  // A wall across the map: the space is exhausted, not a hang.
  CostMap w = blankMap(20.0, 10.0);
  fillBox(w, 9.0, 0.0, 10.0, 10.0);
  EXPECT_EQ(solve(Mode::SH, makeProblem({w}, {2.5, 5.0, 0.0, 0.0}, 17.0, 5.0)).status, SolveStatus::NoPath);
}

TEST(Planner, DeadlineStopsTheSearchWithItsBestSolution) {
  const Problem p = randomProblem(11, 3);
  StopCondition stop;
  stop.maxExpansions = 5;  // an expansion budget is deterministic, unlike a clock
  const SolveResult r = makePlanner(Mode::SH)->solve(p, stop, nullptr);
  EXPECT_TRUE(r.status == SolveStatus::TimeLimitNoSolution || r.status == SolveStatus::TimeLimitWithSolution);
  EXPECT_LE(r.stats.expansions, 5u);
}

}  // namespace
}  // namespace hyposcope
