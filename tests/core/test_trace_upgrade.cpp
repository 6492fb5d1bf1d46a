// Traces of format versions 1 and 2 lack goal_reached's outcome and node_cost_improved's
// primitive; the upgrader fills them in on load exactly as the planner records them today.
#include <gtest/gtest.h>

#include "hyposcope/search/planner.hpp"
#include "hyposcope/trace/trace.hpp"
#include "planner_fixtures.hpp"
#include "trace/trace_upgrade.hpp"
#include "trace_fixtures.hpp"

namespace hyposcope {
namespace {

// The events as a version 2 writer stored them: the version 3 fields at their defaults.
std::vector<Event> withoutVersion3Fields(std::vector<Event> events) {
  for (Event& e : events) {
    if (auto* g = std::get_if<GoalReached>(&e.payload)) g->outcome = GoalOutcome::Accepted;
    if (auto* c = std::get_if<NodeCostImproved>(&e.payload)) c->primitive = 0;
  }
  return events;
}

std::vector<Event> upgraded(std::vector<Event> events) {
  trace_detail::TraceUpgrader upgrade;
  for (Event& e : events) upgrade.apply(e);
  return events;
}

// A world where every mode reaches the goal quickly: a rock only the older map holds.
Problem rockWorld() {
  CostMap primary = testing::blankMap(16.0, 8.0);
  CostMap secondary = testing::blankMap(16.0, 8.0);
  testing::fillDisc(secondary, 8.0, 4.0, 1.2);
  return testing::makeProblem({primary, secondary}, {2.0, 4.0, 0.0, 1.0}, 14.0, 4.0, 1.5);
}

TEST(TraceUpgrade, PlannerTracesOfEveryModeGetBackWhatVersionThreeRecords) {
  for (Mode mode : kAllModes) {
    // PEH reroutes every colliding edge (~10^5 events an expansion in cluttered worlds): the
    // small world only.
    std::vector<Problem> problems{rockWorld()};
    if (mode != Mode::PEH) problems.push_back(testing::randomProblem(11, 3));
    for (std::size_t i = 0; i < problems.size(); ++i) {
      Problem& p = problems[i];
      p.planner.mode = mode;
      p.planner.rerouteMaxExpansions = 2000;
      RecordingSink sink;
      (void)makePlanner(mode)->solve(p, StopCondition{}, &sink);
      const std::vector<Event> recorded = sink.take();
      const std::string what = std::string(modeName(mode)) + " problem " + std::to_string(i);
      ASSERT_GT(recorded.size(), 100u) << what;
      std::size_t evaluated = 0;
      for (const Event& e : recorded) {
        if (const auto* g = std::get_if<GoalReached>(&e.payload)) evaluated += g->outcome == GoalOutcome::Evaluate;
      }
      // Multi-hypothesis modes send goals to evaluation; SH and VEH never do.
      EXPECT_EQ(evaluated > 0, isMultiHypothesis(mode)) << what;
      EXPECT_EQ(testing::firstDifference(recorded, upgraded(withoutVersion3Fields(recorded))), -1) << what;
    }
  }
}

TEST(TraceUpgrade, OldSampleFilesLoadWithTheFieldsFilledIn) {
  const auto dir = std::filesystem::path(HYPOSCOPE_SOURCE_DIR) / "tests/data/traces";
  for (const char* name : {"trace_v1.hpstrace", "trace_v2.hpstrace"}) {
    auto file = TraceFile::open(dir / name);
    ASSERT_TRUE(file.ok()) << file.error().describe();
    auto raw = file->readAll();
    ASSERT_TRUE(raw.ok());
    auto trace = Trace::load(dir / name);
    ASSERT_TRUE(trace.ok()) << trace.error().describe();
    EXPECT_EQ(testing::firstDifference(upgraded(*raw), trace->events()), -1) << name;
    // The samples are GEGRH searches whose goals are never candidates: each goes to evaluation.
    std::size_t goals = 0, primitives = 0;
    for (const Event& e : trace->events()) {
      if (const auto* g = std::get_if<GoalReached>(&e.payload)) {
        ++goals;
        EXPECT_EQ(g->outcome, GoalOutcome::Evaluate) << name << " event " << e.seq;
      }
      if (const auto* c = std::get_if<NodeCostImproved>(&e.payload)) primitives += c->primitive != 0;
    }
    EXPECT_GT(goals, 0u) << name;
    EXPECT_GT(primitives, 100u) << name;
  }
}

TEST(Trace, AppendedInPiecesSummarisesAsBuiltAtOnce) {
  testing::SyntheticSearch search(5, testing::SyntheticOptions{3, 300, 50});
  const auto events = search.run(30000);
  const Trace whole = Trace::fromEvents(nlohmann::json::object(), events);
  Trace grown = Trace::fromEvents(nlohmann::json::object(), {});
  std::size_t at = 0;
  for (std::size_t piece : {1u, 7u, 500u, 4096u, 1u, 20000u}) {
    const std::size_t n = std::min(piece, events.size() - at);
    grown.append({events.data() + at, n});
    at += n;
  }
  grown.append({events.data() + at, events.size() - at});
  ASSERT_EQ(grown.size(), whole.size());
  EXPECT_EQ(grown.kindCounts(), whole.kindCounts());
  ASSERT_EQ(grown.contexts().size(), whole.contexts().size());
  for (std::size_t i = 0; i < whole.contexts().size(); ++i) {
    const TraceContext& a = grown.contexts()[i];
    const TraceContext& b = whole.contexts()[i];
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.begin, b.begin);
    EXPECT_EQ(a.end, b.end);
    EXPECT_EQ(a.eventCount, b.eventCount);
    EXPECT_EQ(a.finished, b.finished);
    EXPECT_EQ(a.parent, b.parent);
  }
  EXPECT_EQ(grown.finalSolutionIndex(), whole.finalSolutionIndex());
}

}  // namespace
}  // namespace hyposcope
