// Replay: the state after any event equals the engine's own state at that point, for every mode;
// keyframes change nothing; navigation and diff agree with brute force over the events.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "search/emitter.hpp"
#include "search/engine.hpp"
#include "hyposcope/trace/replay.hpp"
#include "hyposcope/trace/trace_metadata.hpp"
#include "planner_fixtures.hpp"

namespace hyposcope {
namespace {

using testing::randomProblem;

// What the engine itself holds after run(): the ground truth the replay must reproduce.
struct EngineRun {
  std::vector<search::Node> nodes;
  std::vector<NodeId> open;
  SolveResult result;
  std::vector<Event> events;
};

EngineRun runEngine(Problem p, Mode mode, std::int64_t maxExpansions = 0) {
  p.planner.mode = mode;
  p.planner.initialEpsilon = 2.0;
  p.planner.epsilonStep = 0.5;
  p.planner.rerouteMaxExpansions = 2000;
  auto space = SearchSpace::build(p).value();
  StopCondition stop;
  stop.maxExpansions = maxExpansions;
  RecordingSink sink;
  const auto t0 = std::chrono::steady_clock::now();
  search::Emitter emitter(&sink, t0);
  search::Engine engine(space, mode, p.planner, stop, emitter, t0);
  EngineRun run;
  run.result = engine.run();
  run.nodes = engine.nodes();
  run.open = engine.openOrdered();
  run.events = sink.take();
  return run;
}

ReplayStatus expectedStatus(search::NodeStatus s) {
  switch (s) {
    case search::NodeStatus::New: return ReplayStatus::New;
    case search::NodeStatus::Open: return ReplayStatus::Open;
    case search::NodeStatus::Closed: return ReplayStatus::Closed;
    case search::NodeStatus::Incons: return ReplayStatus::Incons;
    case search::NodeStatus::Removed: return ReplayStatus::Removed;
    case search::NodeStatus::Invalid: return ReplayStatus::Invalid;
  }
  return ReplayStatus::New;
}

bool sameDouble(double a, double b) { return a == b || (std::isinf(a) && std::isinf(b) && (a > 0) == (b > 0)); }

// Every node's status, g and parent, and the open list in order, as the engine has them.
void expectStateMatchesEngine(const TraceState& s, const EngineRun& truth, const std::string& what) {
  ASSERT_EQ(s.nodeCount(0), truth.nodes.size()) << what;
  int mismatches = 0;
  for (NodeId id = 0; id < truth.nodes.size() && mismatches < 5; ++id) {
    const ReplayNode n = s.node(id);
    const search::Node& t = truth.nodes[id];
    const bool ok = n.status == expectedStatus(t.status) && n.state == t.state &&
                    (n.status == ReplayStatus::Removed || sameDouble(n.g, t.g)) &&
                    (t.status == search::NodeStatus::New && !std::isfinite(t.g) ? true : n.parent == t.parent);
    if (!ok) {
      ++mismatches;
      ADD_FAILURE() << what << ": node " << id << " replay " << replayStatusName(n.status) << " g " << n.g
                    << " parent " << n.parent << " vs engine " << replayStatusName(expectedStatus(t.status)) << " g "
                    << t.g << " parent " << t.parent;
    }
  }
  EXPECT_EQ(s.openList(0), truth.open) << what << ": open list";
}

Trace traceOf(const Problem& p, std::vector<Event> events) { return Trace::fromEvents(traceMetadata(p), std::move(events)); }

struct ModeCase {
  Mode mode;
  std::size_t hyps;
};

const ModeCase kCases[] = {{Mode::SH, 2}, {Mode::VEH, 2}, {Mode::VEH, 3}, {Mode::GEH, 2},
                           {Mode::GEH, 3}, {Mode::GEGRH, 2}, {Mode::GEGRH, 3}, {Mode::PEH, 2}};

TEST(Replay, FinalStateEqualsTheEnginesForEveryMode) {
  int revisions = 0;
  int incons = 0;
  for (const ModeCase& mc : kCases) {
    for (std::uint64_t seed : {11u, 12u, 13u}) {
      const Problem p = randomProblem(seed, mc.hyps);
      const std::int64_t budget = mc.mode == Mode::PEH ? 25 : 0;  // PEH reroutes every colliding edge: ~10^5 events per expansion
      EngineRun run = runEngine(p, mc.mode, budget);
      const std::string what = std::string(modeName(mc.mode)) + "/" + std::to_string(mc.hyps) + " seed " +
                               std::to_string(seed);
      ASSERT_FALSE(run.events.empty()) << what;
      Trace trace = traceOf(p, run.events);
      ReplayOptions opts;
      opts.keyframeInterval = 500;  // many keyframes, so the last state comes through one
      Replay replay(trace, opts);
      EXPECT_TRUE(replay.warnings().empty()) << what << ": " << replay.warnings().front();
      auto s = replay.stateAt(trace.size() - 1);
      ASSERT_TRUE(s.ok()) << s.error().message;
      expectStateMatchesEngine(*s, run, what);
      if (hasSolution(run.result.status)) {
        ASSERT_NE(s->bestSolution(), nullptr) << what;
        EXPECT_DOUBLE_EQ(s->bestSolution()->cost, run.result.searchCost) << what;
        EXPECT_DOUBLE_EQ(s->bestSolution()->primaryDuration, run.result.pathDuration) << what;
      }
      EXPECT_EQ(s->contextStack(), std::vector<ContextId>{0});
      revisions += static_cast<int>(trace.count(EventKind::GraphRevised));
      for (const auto& n : run.nodes) incons += n.status == search::NodeStatus::Incons;
    }
  }
  // The cases above must exercise the rules that are hard to get right.
  EXPECT_GT(revisions, 0) << "no graph revision happened: the test lost its reach";
}

// The trace of a run stopped after N expansions is a prefix of the full run's trace, so the
// budget run's engine state is the truth for the full trace's replay at that step.
TEST(Replay, MidSearchStatesEqualTheEnginesAtThatStep) {
  for (const ModeCase& mc : kCases) {
    if (mc.mode == Mode::PEH) continue;  // covered above on its budget run
    const Problem p = randomProblem(21, mc.hyps);
    const EngineRun full = runEngine(p, mc.mode);
    const Trace trace = traceOf(p, full.events);
    ReplayOptions opts;
    opts.keyframeInterval = 256;
    Replay replay(trace, opts);
    const std::uint64_t total = full.result.stats.expansions;
    for (std::uint64_t budget : {std::uint64_t{1}, total / 7 + 1, total / 3 + 1, total / 2 + 3, total - 1}) {
      if (budget == 0 || budget >= total) continue;
      const EngineRun part = runEngine(p, mc.mode, static_cast<std::int64_t>(budget));
      ASSERT_GE(part.events.size(), 2u);
      const std::size_t prefix = part.events.size() - 1;  // all but its SearchFinished
      ASSERT_LE(prefix, full.events.size());
      for (std::size_t i = 0; i < prefix; ++i) {
        ASSERT_EQ(part.events[i].payload.index(), full.events[i].payload.index()) << "not a prefix at " << i;
      }
      auto s = replay.stateAt(prefix - 1);
      ASSERT_TRUE(s.ok());
      expectStateMatchesEngine(*s, part, std::string(modeName(mc.mode)) + "/" + std::to_string(mc.hyps) +
                                             " after " + std::to_string(budget) + " expansions");
    }
  }
}

TEST(Replay, KeyframesDoNotChangeAnyState) {
  const Problem p = randomProblem(31, 3);
  const EngineRun run = runEngine(p, Mode::GEGRH);
  const Trace trace = traceOf(p, run.events);
  ReplayOptions few;
  few.keyframeInterval = std::numeric_limits<std::uint64_t>::max();
  ReplayOptions many;
  many.keyframeInterval = 97;
  Replay a(trace, few);
  Replay b(trace, many);
  EXPECT_EQ(a.keyframeCount(), 0u);
  EXPECT_GT(b.keyframeCount(), 10u);
  Rng rng(5);
  for (int i = 0; i < 60; ++i) {
    const std::uint64_t k = rng.below(trace.size());
    auto sa = a.stateAt(k);
    auto sb = b.stateAt(k);
    ASSERT_TRUE(sa.ok() && sb.ok());
    EXPECT_EQ(sa->contextStack(), sb->contextStack());
    EXPECT_EQ(sa->epsilon(), sb->epsilon());
    for (ContextId c : sa->contextStack()) {
      ASSERT_EQ(sa->nodeCount(c), sb->nodeCount(c)) << "step " << k;
      for (NodeId id = 0; id < sa->nodeCount(c); ++id) {
        const ReplayNode x = sa->node(id, c);
        const ReplayNode y = sb->node(id, c);
        ASSERT_TRUE(x.status == y.status && sameDouble(x.g, y.g) && x.parent == y.parent) << "step " << k << " node " << id;
      }
      EXPECT_EQ(sa->openList(c), sb->openList(c));
    }
  }
}

TEST(Replay, InsideARerouteTheSubSearchIsOnTheStack) {
  Problem p = randomProblem(12, 3);
  // Stepping into a reroute needs its expansions as events: the forward sub-search records them,
  // a backward-search reroute (the default) records only its start and result.
  p.planner.goalReroutes = RerouteSearch::Forward;
  const EngineRun run = runEngine(p, Mode::GEH);
  const Trace trace = traceOf(p, run.events);
  Replay replay(trace);
  const auto started = replay.nextOfKind(0, EventKind::RerouteStarted);
  ASSERT_TRUE(started.has_value()) << "this problem must reroute";
  const auto& rs = std::get<RerouteStarted>(trace.at(*started).payload);
  auto s = replay.stateAt(*started);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->contextStack(), (std::vector<ContextId>{0, rs.rerouteContext}));
  EXPECT_EQ(s->nodeCount(rs.rerouteContext), 1u);
  EXPECT_EQ(s->openList(rs.rerouteContext), std::vector<NodeId>{0});
  // The sub-search starts where the reroute leaves the main search.
  EXPECT_EQ(s->node(0, rs.rerouteContext).state, s->node(rs.from, 0).state);

  // A few events in, the sub-search has expanded its start and holds open nodes with keys.
  const TraceContext* ctx = trace.context(rs.rerouteContext);
  ASSERT_NE(ctx, nullptr);
  if (ctx->eventCount > 10) {
    auto mid = replay.stateAt(*started + 5);
    ASSERT_TRUE(mid.ok());
    ASSERT_EQ(mid->activeContext(), rs.rerouteContext);
    const auto open = mid->openList(rs.rerouteContext);
    for (std::size_t i = 1; i < open.size(); ++i) {
      EXPECT_LE(mid->node(open[i - 1], rs.rerouteContext).f, mid->node(open[i], rs.rerouteContext).f);
    }
  }

  // Step over from RerouteStarted lands after its RerouteFinished; step out from inside too.
  const auto over = replay.stepOver(*started);
  ASSERT_TRUE(over.has_value());
  EXPECT_TRUE(std::holds_alternative<RerouteFinished>(trace.at(*over - 1).payload));
  EXPECT_EQ(std::get<RerouteFinished>(trace.at(*over - 1).payload).rerouteContext, rs.rerouteContext);
  EXPECT_EQ(replay.stepOut(*started + 1), over);
  for (std::uint64_t k = *over; k < trace.size(); ++k) {
    if (replay.contextStackAt(k).size() == 1) {
      EXPECT_EQ(replay.stepOut(k), std::nullopt) << "nothing to step out of in the main search";
      break;
    }
  }
  // Step over from a main-search event never stops inside a reroute.
  for (std::uint64_t k = 0; k < trace.size(); k += 97) {
    if (trace.at(k).context != 0 || std::holds_alternative<RerouteStarted>(trace.at(k).payload)) continue;
    if (auto n = replay.stepOver(k)) {
      EXPECT_EQ(trace.at(*n).context, 0u) << "from " << k;
    }
  }
}

TEST(Replay, HypothesisStatesFollowTheGoalEvaluation) {
  const Problem p = randomProblem(12, 3);
  const EngineRun run = runEngine(p, Mode::GEH);
  const Trace trace = traceOf(p, run.events);
  Replay replay(trace);
  const auto updated = replay.nextOfKind(0, EventKind::GoalEdgeCostUpdated);
  ASSERT_TRUE(updated.has_value());
  const auto& gu = std::get<GoalEdgeCostUpdated>(trace.at(*updated).payload);
  auto s = replay.stateAt(*updated);
  ASSERT_TRUE(s.ok());
  ASSERT_EQ(s->hypotheses().size(), 3u);
  std::set<std::uint32_t> diverged;
  for (std::uint64_t i = *replay.previousOfKind(*updated, EventKind::GoalReached); i < *updated; ++i) {  // from its goal_reached
    if (const auto* d = std::get_if<DivergenceFound>(&trace.at(i).payload)) diverged.insert(d->hypothesis);
  }
  for (const HypothesisState& h : s->hypotheses()) {
    EXPECT_TRUE(h.evaluated);
    EXPECT_EQ(h.goalNode, gu.goalNode);
    ASSERT_TRUE(h.cost.has_value());
    EXPECT_DOUBLE_EQ(*h.cost, gu.perHypothesisCost[h.hypothesis]);
    EXPECT_EQ(h.divergenceNode != kNoNode, diverged.count(h.hypothesis) == 1) << "hypothesis " << h.hypothesis;
    if (h.rerouteFinished) {
      EXPECT_TRUE(std::holds_alternative<RerouteFinished>(trace.at(*h.rerouteFinished).payload));
    }
  }
  EXPECT_FALSE(diverged.empty()) << "the first goal of this problem diverges in some hypothesis";
  if (gu.candidate != kNoNode) {
    const ReplayNode c = s->node(gu.candidate);
    EXPECT_TRUE(c.candidate);
    EXPECT_EQ(c.state, s->node(gu.goalNode).state);
    EXPECT_DOUBLE_EQ(c.g, gu.cost);
    EXPECT_EQ(c.status, ReplayStatus::Open);
  }
}

TEST(Replay, NavigationAgreesWithAScanOfTheEvents) {
  const Problem p = randomProblem(13, 2);
  const EngineRun run = runEngine(p, Mode::GEGRH);
  const Trace trace = traceOf(p, run.events);
  Replay replay(trace);
  const auto& ev = trace.events();
  // next / previous of each kind
  for (std::size_t kind = 0; kind < kEventKindCount; ++kind) {
    for (std::uint64_t from : {std::uint64_t{0}, ev.size() / 3, ev.size() / 2, ev.size() - 1}) {
      std::optional<std::uint64_t> next, prev;
      for (std::uint64_t i = from + 1; i < ev.size() && !next; ++i) {
        if (ev[i].payload.index() == kind) next = i;
      }
      for (std::uint64_t i = from; i-- > 0 && !prev;) {
        if (ev[i].payload.index() == kind) prev = i;
      }
      EXPECT_EQ(replay.nextOfKind(from, static_cast<EventKind>(kind)), next) << kEventKindNames[kind] << " from " << from;
      EXPECT_EQ(replay.previousOfKind(from, static_cast<EventKind>(kind)), prev) << kEventKindNames[kind] << " from " << from;
    }
  }
  // touching a node: every hit names it, nothing between names it
  const NodeId node = 3;
  std::uint64_t at = 0;
  int hits = 0;
  while (auto n = replay.nextTouchingNode(at, node)) {
    const Event& e = ev[*n];
    bool names = false;
    if (const auto* x = std::get_if<NodeExpanded>(&e.payload)) names = x->node == node;
    if (const auto* x = std::get_if<EdgeGenerated>(&e.payload)) names = x->from == node || x->to == node;
    if (const auto* x = std::get_if<NodeCostImproved>(&e.payload)) names = x->node == node || x->parent == node;
    if (std::holds_alternative<GraphRevised>(e.payload) || std::holds_alternative<RerouteStarted>(e.payload) ||
        std::holds_alternative<GoalReached>(e.payload) || std::holds_alternative<DivergenceFound>(e.payload) ||
        std::holds_alternative<GoalEdgeCostUpdated>(e.payload) || std::holds_alternative<SearchStarted>(e.payload)) {
      names = true;  // checked by the forEachNodeNamed rules; these kinds name nodes in several fields
    }
    EXPECT_TRUE(names) << "event " << *n;
    EXPECT_EQ(e.context, 0u);
    EXPECT_EQ(replay.previousTouchingNode(*n + 1, node), n);
    at = *n;
    ++hits;
  }
  EXPECT_GT(hits, 2);
  // touching a cell: the cell of a node in the middle of the search
  auto mid = replay.stateAt(ev.size() / 2).value();
  const LatticeState st = mid.node(node).state;
  const auto cellHit = replay.nextTouchingCell(0, {st.x, st.y});
  ASSERT_TRUE(cellHit.has_value());
  EXPECT_LE(*cellHit, *replay.nextTouchingNode(0, node));
  // iterations tile the main search
  const auto& its = replay.iterations();
  ASSERT_FALSE(its.empty());
  for (std::size_t i = 0; i < its.size(); ++i) {
    EXPECT_TRUE(std::holds_alternative<IterationStarted>(ev[its[i].first].payload));
    EXPECT_GE(its[i].last, its[i].first);
    if (i + 1 < its.size()) {
      EXPECT_LT(its[i].last, its[i + 1].first);
    }
    auto s = replay.stateAt(its[i].first).value();
    EXPECT_EQ(s.iteration(), its[i].iteration);
    EXPECT_EQ(s.epsilon(), its[i].epsilon);
  }
  EXPECT_EQ(its.back().last, ev.size() - 1) << "the final SearchFinished belongs to the last iteration";
}

TEST(Replay, RefusesStepsBeyondTheTraceAndSurvivesInconsistentEvents) {
  Trace empty = Trace::fromEvents(nlohmann::json::object(), {});
  Replay r0(empty);
  EXPECT_FALSE(r0.stateAt(0).ok());

  const Problem p = randomProblem(11, 2);
  const EngineRun run = runEngine(p, Mode::SH);
  Trace trace = traceOf(p, run.events);
  Replay r1(trace);
  auto beyond = r1.stateAt(trace.size());
  ASSERT_FALSE(beyond.ok());
  EXPECT_NE(beyond.error().message.find(std::to_string(trace.size())), std::string::npos) << beyond.error().message;

  // Events a damaged or foreign file could hold: nodes named before they exist, huge ids,
  // contexts never started, reroutes never finished.
  std::vector<Event> bad;
  auto push = [&](ContextId c, EventPayload payload) {
    Event e;
    e.seq = bad.size();
    e.context = c;
    e.payload = std::move(payload);
    bad.push_back(std::move(e));
  };
  push(0, NodeExpanded{5, 1.0, 2.0});
  push(0, NodeCostImproved{0xFFFFFF00u, 3, 0, 1.0, 1.0, true, {}});
  push(9, NodeExpanded{0, 0.0, 0.0});
  push(0, RerouteFinished{77, true, 1.0, 3, {}});
  push(0, RerouteStarted{4, 1, 123, kNoNode, 0, 0.0});
  push(0, GraphRevised{1, 2, 3, {4, 5, 0xFFFFFFF0u}});
  push(0, GoalEdgeCostUpdated{9, {1.0}, 1.0, 40});
  Trace damaged = Trace::fromEvents(nlohmann::json::object(), bad);
  Replay r2(damaged);
  EXPECT_FALSE(r2.warnings().empty());
  for (std::uint64_t k = 0; k < damaged.size(); ++k) {
    auto s = r2.stateAt(k);
    ASSERT_TRUE(s.ok());
    for (ContextId c : s->contextStack()) {
      for (NodeId id = 0; id < s->nodeCount(c); ++id) (void)s->node(id, c);
      (void)s->openList(c);
    }
    (void)stateToJson(*s);
    (void)r2.stepOver(k);
    (void)r2.stepOut(k);
  }
}

TEST(Replay, DiffOfShAndGegrhOnOneProblem) {
  const Problem p = randomProblem(12, 3);
  const EngineRun sh = runEngine(p, Mode::SH);
  const EngineRun gegrh = runEngine(p, Mode::GEGRH);
  Trace a = traceOf(p, sh.events);
  Trace b = traceOf(p, gegrh.events);
  auto d = diffTraces(a, b);
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_EQ(d->a.expansions, sh.result.stats.expansions);
  EXPECT_EQ(d->b.expansions, gegrh.result.stats.expansions);
  // Brute force: the sets of expanded states.
  auto expandedStates = [](const EngineRun& r) {
    std::set<std::uint64_t> s;
    for (const Event& e : r.events) {
      if (e.context != 0) continue;
      if (const auto* x = std::get_if<NodeExpanded>(&e.payload)) s.insert(packState(r.nodes[x->node].state));
    }
    return s;
  };
  const auto sa = expandedStates(sh);
  const auto sb = expandedStates(gegrh);
  std::vector<std::uint64_t> onlyA, onlyB;
  std::set_difference(sa.begin(), sa.end(), sb.begin(), sb.end(), std::back_inserter(onlyA));
  std::set_difference(sb.begin(), sb.end(), sa.begin(), sa.end(), std::back_inserter(onlyB));
  EXPECT_EQ(d->a.onlyHere, onlyA.size());
  EXPECT_EQ(d->b.onlyHere, onlyB.size());
  EXPECT_EQ(d->a.distinctExpanded, sa.size());
  EXPECT_EQ(d->commonExpanded, sa.size() - onlyA.size());
  ASSERT_TRUE(d->a.solution.has_value() && d->b.solution.has_value());
  ASSERT_FALSE(d->a.solutionStates.empty());
  EXPECT_EQ(d->a.solutionStates.back(), sh.result.path.back());
  EXPECT_EQ(d->a.solutionStates, sh.result.path);
  // The same trace against itself: no difference at all.
  auto same = diffTraces(a, a);
  ASSERT_TRUE(same.ok());
  EXPECT_EQ(same->a.onlyHere, 0u);
  EXPECT_FALSE(same->firstDivergingExpansion.has_value());
  EXPECT_TRUE(same->sameSolutionPath);
  const auto j = diffToJson(*d);
  EXPECT_EQ(j["a"]["mode"], "sh");
  EXPECT_EQ(j["b"]["mode"], "gegrh");

  // A different problem is refused with a message saying so.
  Trace other = traceOf(randomProblem(13, 3), sh.events);
  auto refused = diffTraces(a, other);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("same problem"), std::string::npos);
}

TEST(Replay, StateJsonCarriesTheFieldsTheFrontEndsRead) {
  const Problem p = randomProblem(12, 2);
  const EngineRun run = runEngine(p, Mode::GEGRH);
  Trace trace = traceOf(p, run.events);
  Replay replay(trace);
  auto s = replay.stateAt(trace.size() / 2).value();
  StateJsonOptions o;
  o.openLimit = 5;
  const auto j = stateToJson(s, o);
  EXPECT_EQ(j["step"], trace.size() / 2);
  EXPECT_EQ(j["mode"], "gegrh");
  EXPECT_EQ(j["contextStack"][0], 0);
  const auto& main = j["contexts"][0];
  EXPECT_EQ(main["nodes"], s.nodeCount(0));
  EXPECT_LE(main["open"].size(), 5u);
  EXPECT_EQ(main["openSize"], s.statusCounts(0)[static_cast<std::size_t>(ReplayStatus::Open)]);
  const auto open = s.openList(0, 5);
  for (std::size_t i = 0; i < open.size(); ++i) EXPECT_EQ(main["open"][i]["id"], open[i]);
  EXPECT_EQ(j["hypothesisStates"].size(), 2u);
}

// Each hypothesis's path as data: back-pointers from the start to where the reroute left, then
// the reroute into the goal region; the JSON carries the same.
TEST(Replay, HypothesisPathsRunFromTheStartIntoTheGoalRegion) {
  std::size_t rerouted = 0;
  for (std::uint64_t seed : {11u, 12u, 13u}) {
    const Problem p = randomProblem(seed, 3);
    const EngineRun run = runEngine(p, Mode::GEGRH);
    Trace trace = traceOf(p, run.events);
    Replay replay(trace);
    auto s = replay.stateAt(trace.size() - 1).value();
    const auto space = SearchSpace::build(p).value();
    const auto j = stateToJson(s);
    for (std::uint32_t h = 0; h < s.hypothesisCount(); ++h) {
      const auto path = s.hypothesisPath(h);
      if (!s.hypotheses()[h].evaluated) {
        EXPECT_FALSE(path.has_value());
        continue;
      }
      ASSERT_TRUE(path.has_value());
      ASSERT_FALSE(path->prefix.empty());
      EXPECT_EQ(path->prefix.front(), 0u) << "starts at the start node";
      for (std::size_t i = 1; i < path->prefix.size(); ++i) EXPECT_EQ(s.node(path->prefix[i]).parent, path->prefix[i - 1]);
      const auto& hj = j["hypothesisStates"][h]["path"];
      EXPECT_EQ(hj["prefix"].size(), path->prefix.size());
      EXPECT_EQ(hj["reroute"].size(), path->reroute.size());
      EXPECT_EQ(hj["rerouted"], path->rerouted);
      if (!path->rerouted) continue;
      ++rerouted;
      // The reroute leaves from the last prefix node and ends in the goal region.
      const Pose2 from = space.pose(s.node(path->prefix.back()).state);
      EXPECT_LT(std::hypot(path->reroute.front().x - from.x, path->reroute.front().y - from.y), 0.05);
      EXPECT_LT(std::hypot(path->reroute.back().x - p.goal.x, path->reroute.back().y - p.goal.y),
                p.goal.positionTolerance + 0.05);
    }
  }
  EXPECT_GT(rerouted, 0u) << "the cases must include rerouted hypotheses";
}

}  // namespace
}  // namespace hyposcope
