// The lattice's predecessors (the inverse control set) and the backward search that answers goal
// reroutes: the same edges and times as forwards, the same reroute costs as the forward
// sub-search at epsilon 1, and a reroute asked again costs nothing.
#include <gtest/gtest.h>

#include <algorithm>

#include "planner_fixtures.hpp"
#include "search/backward_search.hpp"
#include "search/emitter.hpp"
#include "search/rerouter.hpp"

namespace hyposcope {
namespace {

using search::BackwardSearch;
using testing::randomProblem;

// Every lattice state whose footprint is free in h, on a coarse sample of the grid.
std::vector<LatticeState> sampleStates(const SearchSpace& space, std::size_t h, int step) {
  std::vector<LatticeState> out;
  for (int x = -2; x <= 22; x += step) {
    for (int y = -7; y <= 7; y += step) {
      for (std::uint8_t heading = 0; heading < kNumHeadings; heading += 3) {
        for (std::uint8_t v = 0; v < space.lattice().speedLevels.size(); v += 2) {
          const LatticeState s{x, y, heading, v};
          if ((space.stateValidityMask(s) >> h) & 1u) out.push_back(s);
        }
      }
    }
  }
  return out;
}

// Both ways: every usable forward edge s -> t is among t's predecessors with the same time, and
// every predecessor f -> t is a usable forward edge out of f with the same time.
TEST(Predecessors, AreExactlyTheForwardEdgesIntoAState) {
  std::size_t checked = 0;
  for (std::uint64_t seed : {3u, 17u, 42u}) {
    const Problem p = randomProblem(seed, 3);
    const SearchSpace space = SearchSpace::build(p).value();
    std::vector<EdgeEval> edges;
    std::vector<LatticeEdge> inH, preds;
    for (std::size_t h = 0; h < 3; ++h) {
      for (const LatticeState& s : sampleStates(space, h, 4)) {
        space.successors(s, edges);
        space.successorsIn(s, h, inH);
        std::size_t usable = 0;
        for (const EdgeEval& e : edges) {
          if (!e.usableIn(h)) continue;
          ++usable;
          space.predecessorsIn(e.to, h, preds);
          const auto it = std::find_if(preds.begin(), preds.end(), [&](const LatticeEdge& q) {
            return q.from == s && q.primitive == e.primitive;
          });
          ASSERT_NE(it, preds.end()) << "a usable forward edge missing among the predecessors";
          EXPECT_EQ(it->to, e.to);
          EXPECT_EQ(it->duration, e.duration[h]);
          for (const LatticeEdge& q : preds) {
            const EdgeEval f = space.evaluate(q.from, q.primitive, q.to.speed);
            ASSERT_TRUE(f.usableIn(h)) << "a predecessor that is not a usable forward edge";
            EXPECT_EQ(f.to, q.to);
            EXPECT_EQ(f.duration[h], q.duration);
          }
          ++checked;
        }
        ASSERT_EQ(inH.size(), usable) << "successorsIn keeps exactly the edges usable in h";
        for (const LatticeEdge& e : inH) {
          const EdgeEval f = space.evaluate(s, e.primitive, e.to.speed);
          EXPECT_EQ(f.duration[h], e.duration);
        }
      }
    }
  }
  EXPECT_GT(checked, 1000u);
}

// The forward sub-search (the paper's Rerouter) at epsilon 1 without a budget.
search::RerouteResult forwardReroute(const SearchSpace& space, std::size_t h, const LatticeState& from) {
  const StopCondition stop = StopCondition::none();
  search::Emitter emitter(nullptr, std::chrono::steady_clock::now());
  search::Rerouter rerouter(space, stop, emitter);
  search::RerouteRequest req;
  req.hypothesis = h;
  req.from = from;
  req.epsilon = 1.0;
  req.deadline = std::chrono::steady_clock::time_point::max();
  return rerouter.run(req);
}

// Divergence points as the planner meets them: states along the primary hypothesis's solution and
// a coarse sample of the free states, asked in that order of one backward search per hypothesis.
TEST(BackwardSearch, SameRerouteCostsAsTheForwardSubSearchAtEpsilonOneOver200Problems) {
  int compared = 0, reached = 0, problems = 0;
  for (std::uint64_t seed = 1000; seed < 1200; ++seed) {
    const std::size_t hyps = 2 + seed % 2;
    const Problem p = randomProblem(seed, hyps);
    SearchSpace space = SearchSpace::build(p).value();
    const SolveResult sh = makePlanner(Mode::SH)->solve(p, StopCondition::none(), nullptr);
    ++problems;
    for (std::size_t h = 0; h < hyps; ++h) {
      space.prepareHeuristicFor(h);
      BackwardSearch backward(space, h, space.startState());
      std::vector<LatticeState> asked;
      // The planner asks from a divergence point, the end of a prefix valid in h, so from a
      // state whose footprint is free in h.
      for (std::size_t i = 0; i < sh.path.size(); i += 2) {
        if ((space.stateValidityMask(sh.path[i]) >> h) & 1u) asked.push_back(sh.path[i]);
      }
      const auto sample = sampleStates(space, h, 7);
      for (std::size_t i = seed % 5; i < sample.size(); i += 9) asked.push_back(sample[i]);
      for (const LatticeState& s : asked) {
        const search::RerouteResult f = forwardReroute(space, h, s);
        const BackwardSearch::Answer b = backward.costToGo(s, 1.0, {});
        ASSERT_NE(b.outcome, BackwardSearch::Outcome::BudgetSpent);
        ++compared;
        ASSERT_EQ(f.success, b.outcome == BackwardSearch::Outcome::Reached)
            << "seed " << seed << " h " << h << " from (" << s.x << "," << s.y << "," << int(s.heading) << ","
            << int(s.speed) << ")";
        if (!f.success) continue;
        ++reached;
        EXPECT_NEAR(b.cost, f.cost, 1e-9) << "seed " << seed << " h " << h;
        // The trajectory read off the tree is a path in h of that cost into the goal region.
        std::vector<LatticeState> states;
        std::vector<std::uint16_t> primitives;
        backward.pathFrom(s, states, primitives);
        ASSERT_FALSE(states.empty());
        EXPECT_EQ(states.front(), s);
        EXPECT_TRUE(space.isGoal(states.back()));
        double total = 0.0;
        for (std::size_t i = 1; i < states.size(); ++i) {
          const EdgeEval e = space.evaluate(states[i - 1], primitives[i], states[i].speed);
          ASSERT_TRUE(e.usableIn(h));
          ASSERT_EQ(e.to, states[i]);
          total += e.duration[h];
        }
        EXPECT_NEAR(total, b.cost, 1e-9);
      }
    }
  }
  EXPECT_EQ(problems, 200);
  EXPECT_GT(reached, 2000);
  EXPECT_GT(compared, reached) << "some asked states cannot reach the goal: dead ends are compared too";
}

TEST(BackwardSearch, ARerouteAskedAgainCostsNoExpansions) {
  const Problem p = randomProblem(1234, 2);
  SearchSpace space = SearchSpace::build(p).value();
  const SolveResult sh = makePlanner(Mode::SH)->solve(p, StopCondition::none(), nullptr);
  ASSERT_TRUE(hasSolution(sh.status));
  ASSERT_GT(sh.path.size(), 4u);
  for (std::size_t h = 0; h < 2; ++h) {
    BackwardSearch backward(space, h, space.startState());
    const LatticeState s = sh.path[1];
    const auto first = backward.costToGo(s, 1.0, {});
    ASSERT_EQ(first.outcome, BackwardSearch::Outcome::Reached);
    EXPECT_GT(first.expansions, 0u);
    const auto again = backward.costToGo(s, 1.0, {});
    EXPECT_EQ(again.outcome, BackwardSearch::Outcome::Reached);
    EXPECT_EQ(again.cost, first.cost);
    EXPECT_EQ(again.expansions, 0u);
    // So does every state on the way the first answer found.
    std::vector<LatticeState> states;
    std::vector<std::uint16_t> primitives;
    backward.pathFrom(s, states, primitives);
    for (const LatticeState& x : states) EXPECT_EQ(backward.costToGo(x, 1.0, {}).expansions, 0u);
  }
}

// A call cut by its budget keeps its backward work: asked again and again with a budget far too
// small for one call, the answer still comes, with the unbudgeted cost. (The forward side starts
// afresh at every call and alone would never get further than the budget allows.)
TEST(BackwardSearch, BudgetSpentKeepsTheWorkForTheNextAsk) {
  const Problem p = randomProblem(77, 2);
  SearchSpace space = SearchSpace::build(p).value();
  space.prepareHeuristicFor(0);
  const LatticeState s = space.startState();
  BackwardSearch whole(space, 0, space.startState());
  const auto once = whole.costToGo(s, 1.0, {});
  ASSERT_EQ(once.outcome, BackwardSearch::Outcome::Reached);
  BackwardSearch pieces(space, 0, space.startState());
  BackwardSearch::Budget small;
  small.maxExpansions = 16;
  ASSERT_GT(once.expansions, 4 * small.maxExpansions);
  BackwardSearch::Answer a;
  int asks = 0;
  for (; asks < 10000; ++asks) {
    a = pieces.costToGo(s, 1.0, small);
    EXPECT_LE(a.expansions, small.maxExpansions);
    if (a.outcome != BackwardSearch::Outcome::BudgetSpent) break;
  }
  ASSERT_EQ(a.outcome, BackwardSearch::Outcome::Reached);
  EXPECT_GT(asks, 3);
  EXPECT_NEAR(a.cost, once.cost, 1e-9);
}

}  // namespace
}  // namespace hyposcope
