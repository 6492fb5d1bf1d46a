// Breakpoints: the hit findBreakpoint gives, forward and back, is the nearest event a scan of the
// trace finds for the same condition written out here, on recorded searches of every mode.
#include <gtest/gtest.h>

#include <cmath>

#include "hyposcope/base/overloaded.hpp"
#include "hyposcope/session/breakpoints.hpp"
#include "hyposcope/trace/trace_metadata.hpp"
#include "planner_fixtures.hpp"

namespace hyposcope {
namespace {

DebugSession recorded(Mode mode, std::uint64_t seed) {
  Problem p = testing::randomProblem(seed, 3);
  p.planner.mode = mode;
  p.planner.rerouteMaxExpansions = 2000;
  RecordingSink sink;
  StopCondition stop;
  stop.maxExpansions = mode == Mode::PEH ? 40 : 0;
  (void)makePlanner(mode)->solve(p, stop, &sink);
  return DebugSession::fromTrace(Trace::fromEvents(traceMetadata(p), sink.take()), p);
}

// The main search's epsilon at every event.
std::vector<double> epsilons(const DebugSession& s) {
  std::vector<double> out;
  double eps = std::get<SearchStarted>(s.trace().at(0).payload).epsilon;
  for (const Event& x : s.trace().events()) {
    if (const auto* it = std::get_if<IterationStarted>(&x.payload); it && x.context == 0) eps = it->epsilon;
    out.push_back(eps);
  }
  return out;
}

// The condition of each breakpoint, from the events alone.
bool condition(const DebugSession& s, const std::vector<double>& epsilon, const Breakpoint& b, std::uint64_t k) {
  using T = Breakpoint::Type;
  const Event& e = s.trace().at(k);
  const double eps = epsilon[k];
  bool named = false;
  auto name = [&](ContextId c, NodeId n) {
    if (b.type == T::Node) named = named || (c == b.context && n == b.node);
    if (b.type == T::Cell) {
      const auto st = s.replay().createdNodeState(n, c);
      named = named || (st && st->x == b.cell.x && st->y == b.cell.y);
    }
  };
  std::visit(Overloaded{
                 [&](const SearchStarted& x) { name(e.context, x.startNode); },
                 [&](const IterationStarted&) {},
                 [&](const NodeExpanded& x) { name(e.context, x.node); },
                 [&](const EdgeGenerated& x) {
                   name(e.context, x.from);
                   if (x.to != kNoNode) name(e.context, x.to);
                   if (b.type == T::Cell && x.toState.x == b.cell.x && x.toState.y == b.cell.y) named = true;
                 },
                 [&](const NodeCostImproved& x) {
                   name(e.context, x.node);
                   if (x.parent != kNoNode) name(e.context, x.parent);
                 },
                 [&](const GoalReached& x) { name(e.context, x.node); },
                 [&](const DivergenceFound& x) {
                   name(e.context, x.goalNode);
                   if (x.divergenceNode != kNoNode) name(e.context, x.divergenceNode);
                 },
                 [&](const RerouteStarted& x) {
                   name(e.context, x.from);
                   if (x.target != kNoNode) name(e.context, x.target);
                   name(x.rerouteContext, 0);
                 },
                 [&](const RerouteFinished&) {},
                 [&](const GoalEdgeCostUpdated& x) {
                   name(e.context, x.goalNode);
                   if (x.candidate != kNoNode) name(e.context, x.candidate);
                 },
                 [&](const GraphRevised& x) {
                   name(e.context, x.goalNode);
                   name(e.context, x.divergenceNode);
                   if (x.newParent != kNoNode) name(e.context, x.newParent);
                   for (NodeId r : x.removed) name(e.context, r);
                 },
                 [&](const SolutionImproved&) {},
                 [&](const SearchFinished&) {},
             },
             e.payload);
  switch (b.type) {
    case T::Kind: return eventKind(e.payload) == b.kind;
    case T::Node:
    case T::Cell: return named;
    case T::FAbove: {
      const auto* x = std::get_if<NodeExpanded>(&e.payload);
      return x && e.context == 0 && x->g + eps * (std::isnan(x->h) ? 0.0 : x->h) > b.value;
    }
    case T::EpsilonBelow: {
      const auto* x = std::get_if<IterationStarted>(&e.payload);
      return x && e.context == 0 && x->epsilon < b.value;
    }
    case T::RerouteFailed: {
      const auto* x = std::get_if<RerouteFinished>(&e.payload);
      return x && !x->success;
    }
  }
  return false;
}

TEST(Breakpoints, EveryKindHitsWhereAScanOfTheEventsDoes) {
  for (Mode mode : kAllModes) {
    const DebugSession s = recorded(mode, 12);
    const std::uint64_t n = s.size();
    ASSERT_GT(n, 50u);
    const std::vector<double> eps = epsilons(s);
    const TraceState last = s.stateAt(n - 1).value();
    const NodeId node = static_cast<NodeId>(last.nodeCount(0) / 2);
    const LatticeState cell = last.node(node).state;
    const double midF = [&] {
      const auto e = s.next(EventKind::NodeExpanded, n / 2);
      if (!e) return 0.0;
      const auto& x = std::get<NodeExpanded>(s.trace().at(*e).payload);
      return x.g + x.h;
    }();
    const std::vector<Breakpoint> all{
        Breakpoint::onKind(EventKind::GoalReached), Breakpoint::onKind(EventKind::GraphRevised),
        Breakpoint::onNode(node),                   Breakpoint::onCell({cell.x, cell.y}),
        Breakpoint::fAbove(midF),                   Breakpoint::epsilonBelow(1.5),
        Breakpoint::rerouteFailed(),
    };
    std::size_t found = 0;
    for (const Breakpoint& b : all) {
      // From a few places, both ways: the nearest event whose condition holds.
      for (std::uint64_t from : {std::uint64_t{0}, n / 3, n / 2, n - 1}) {
        std::optional<std::uint64_t> want;
        for (std::uint64_t k = from + 1; k < n && !want; ++k) if (condition(s, eps, b, k)) want = k;
        const auto got = findBreakpoint(s, from, std::span(&b, 1), true);
        ASSERT_EQ(got.has_value(), want.has_value()) << modeName(mode) << " " << describe(b) << " from " << from;
        if (got) {
          EXPECT_EQ(got->event, *want) << modeName(mode) << " " << describe(b) << " from " << from;
        }
        std::optional<std::uint64_t> back;
        for (std::uint64_t k = from; k-- > 0 && !back;) if (condition(s, eps, b, k)) back = k;
        const auto gotBack = findBreakpoint(s, from, std::span(&b, 1), false);
        ASSERT_EQ(gotBack.has_value(), back.has_value()) << modeName(mode) << " " << describe(b) << " back from " << from;
        if (gotBack) {
          EXPECT_EQ(gotBack->event, *back) << modeName(mode) << " " << describe(b) << " back from " << from;
        }
        found += got.has_value();
      }
    }
    EXPECT_GT(found, 6u) << modeName(mode);
    // Several at once: the nearest hit wins; a disabled one never hits.
    auto many = all;
    const auto first = findBreakpoint(s, 0, many);
    ASSERT_TRUE(first.has_value());
    for (const Breakpoint& b : all) {
      if (auto one = findBreakpoint(s, 0, std::span(&b, 1))) {
        EXPECT_LE(first->event, one->event);
      }
    }
    many[first->breakpoint].enabled = false;
    const auto second = findBreakpoint(s, 0, many);
    if (second) {
      EXPECT_NE(second->breakpoint, first->breakpoint);
    }
  }
}

TEST(Breakpoints, TextFormRoundTripsAndBadTextIsNamed) {
  for (const char* text : {"kind:graph_revised", "node:412", "node:412@3", "cell:3,-7", "f>25.5", "eps<1.5", "reroute_failed"}) {
    auto b = parseBreakpoint(text);
    ASSERT_TRUE(b.ok()) << text << ": " << b.error().message;
    EXPECT_EQ(formatBreakpoint(*b), text);
    EXPECT_FALSE(describe(*b).empty());
  }
  for (const char* text : {"kind:frobbed", "node:x", "cell:1", "f>", "eps<nan", "nothing"}) {
    auto b = parseBreakpoint(text);
    ASSERT_FALSE(b.ok()) << text;
    EXPECT_NE(b.error().message.find(text), std::string::npos) << b.error().message;
  }
}

}  // namespace
}  // namespace hyposcope
