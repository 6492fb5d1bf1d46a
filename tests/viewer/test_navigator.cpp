// Navigation on recorded searches of every mode: each move lands where a scan of the trace for the
// same rule lands, and says why when there is nowhere to go.
#include <gtest/gtest.h>

#include "navigator.hpp"
#include "viewer_fixtures.hpp"

namespace hyposcope::viewer {
namespace {

class NavigatorAllModes : public ::testing::TestWithParam<Mode> {};

// The previous event of the same context, by scanning (what Shift+← means).
std::optional<std::uint64_t> scanPreviousSameContext(const Trace& t, std::uint64_t k) {
  for (std::uint64_t i = k; i-- > 0;) {
    if (t.at(i).context == t.at(k).context) return i;
  }
  return std::nullopt;
}

TEST_P(NavigatorAllModes, StepOverBackIsThePreviousEventOfTheSameContext) {
  const DebugSession s = testing::recordedSession(GetParam());
  const Trace& t = s.trace();
  ASSERT_GT(t.size(), 50u);
  std::size_t insideReroutes = 0;
  for (std::uint64_t k = 0; k < t.size(); ++k) {
    const auto want = scanPreviousSameContext(t, k);
    const auto got = stepOverBack(t, k);
    if (!want && t.at(k).context != 0) {
      // The first event of a reroute: the step back leaves it, to its reroute_started.
      ASSERT_TRUE(got.has_value()) << k;
      EXPECT_TRUE(std::holds_alternative<RerouteStarted>(t.at(*got).payload)) << k;
      continue;
    }
    ASSERT_EQ(got, want) << "event " << k;
    insideReroutes += t.at(k).context != 0;
  }
  if (isMultiHypothesis(GetParam()) && GetParam() != Mode::PEH) {
    EXPECT_GT(insideReroutes, 0u);
  }
}

TEST_P(NavigatorAllModes, KindMovesEqualAScan) {
  const DebugSession s = testing::recordedSession(GetParam());
  const Trace& t = s.trace();
  for (EventKind kind : {EventKind::GraphRevised, EventKind::SolutionImproved, EventKind::GoalEdgeCostUpdated,
                         EventKind::NodeExpanded, EventKind::RerouteStarted}) {
    std::vector<std::uint64_t> all;
    for (std::uint64_t i = 0; i < t.size(); ++i) {
      if (t.at(i).payload.index() == kindIndex(kind)) all.push_back(i);
    }
    // Walking forward by NextOfKind from 0 visits exactly these (0 itself is search_started).
    std::vector<std::uint64_t> seen;
    std::uint64_t at = 0;
    while (true) {
      const MoveResult r = navigate(s, at, Move::NextOfKind, kind);
      if (!r.event) {
        EXPECT_NE(r.message.find(std::string(eventKindName(kind))), std::string::npos) << r.message;
        break;
      }
      seen.push_back(*r.event);
      at = *r.event;
    }
    EXPECT_EQ(seen, all) << eventKindName(kind);
    // And back from the last event.
    std::vector<std::uint64_t> back;
    at = t.size() - 1;
    while (const auto e = navigate(s, at, Move::PreviousOfKind, kind).event) back.push_back(at = *e);
    std::vector<std::uint64_t> want(all.rbegin(), all.rend());
    if (!want.empty() && want.front() == t.size() - 1) want.erase(want.begin());
    EXPECT_EQ(back, want) << eventKindName(kind);
  }
}

TEST_P(NavigatorAllModes, StepsPagesAndEnds) {
  const DebugSession s = testing::recordedSession(GetParam());
  const std::uint64_t last = s.size() - 1;
  EXPECT_EQ(navigate(s, 5, Move::Next).event, 6u);
  EXPECT_EQ(navigate(s, 5, Move::Previous).event, 4u);
  EXPECT_FALSE(navigate(s, 0, Move::Previous).event);
  EXPECT_EQ(navigate(s, 0, Move::Previous).message, "at the first event");
  EXPECT_FALSE(navigate(s, last, Move::Next).event);
  EXPECT_EQ(navigate(s, 0, Move::PageForward).event, std::min<std::uint64_t>(last, kPageEvents));
  EXPECT_EQ(navigate(s, 10, Move::PageBack).event, 0u);
  EXPECT_EQ(navigate(s, 10, Move::First).event, 0u);
  EXPECT_EQ(navigate(s, 10, Move::Last).event, last);
  // A current event beyond the trace (it was replaced) is taken as the last.
  EXPECT_EQ(navigate(s, last + 100, Move::Previous).event, last - 1);
}

TEST_P(NavigatorAllModes, StepIntoAndOutOfEveryReroute) {
  const DebugSession s = testing::recordedSession(GetParam());
  const Trace& t = s.trace();
  for (const TraceContext& c : t.contexts()) {
    if (c.id == 0 || !c.finished) continue;
    const auto in = navigate(s, c.begin, Move::StepInto);
    ASSERT_TRUE(in.event);
    EXPECT_EQ(t.at(*in.event).context, c.id) << "into reroute " << c.id;
    const auto out = navigate(s, *in.event, Move::StepOut);
    ASSERT_TRUE(out.event);
    EXPECT_EQ(*out.event, c.end) << "out of reroute " << c.id;  // the event after its reroute_finished
    const auto over = navigate(s, c.begin, Move::StepOver);
    ASSERT_TRUE(over.event);
    EXPECT_EQ(*over.event, c.end);
  }
  const auto none = navigate(s, 1, Move::StepOut);
  EXPECT_FALSE(none.event);
  EXPECT_EQ(none.message, "event 1 is in no reroute");
}

TEST_P(NavigatorAllModes, BreakpointMovesFollowFindBreakpoint) {
  const DebugSession s = testing::recordedSession(GetParam());
  BreakpointList list;
  EXPECT_EQ(navigate(s, 0, Move::NextBreakpoint, {}, &list).message, "no breakpoint is set");
  list.add(Breakpoint::onKind(EventKind::SolutionImproved));
  list.add(Breakpoint::onKind(EventKind::SolutionImproved));  // the same: not added twice
  EXPECT_EQ(list.items().size(), 1u);
  std::uint64_t at = 0;
  std::size_t hits = 0;
  for (auto r = navigate(s, at, Move::NextBreakpoint, {}, &list); r.event; r = navigate(s, at, Move::NextBreakpoint, {}, &list)) {
    EXPECT_TRUE(std::holds_alternative<SolutionImproved>(s.trace().at(*r.event).payload));
    EXPECT_EQ(r.breakpoint, 0u);
    EXPECT_NE(r.message.find("kind solution_improved"), std::string::npos) << r.message;
    at = *r.event;
    ++hits;
  }
  EXPECT_EQ(hits, s.trace().count(EventKind::SolutionImproved));
  // A node breakpoint toggled on the start node, then off.
  EXPECT_TRUE(list.toggleNode(0, 0));
  EXPECT_TRUE(list.hasNode(0, 0));
  const auto hit = navigate(s, 0, Move::NextBreakpoint, {}, &list);
  ASSERT_TRUE(hit.event);
  EXPECT_FALSE(list.toggleNode(0, 0));
  EXPECT_FALSE(list.hasNode(0, 0));
}

INSTANTIATE_TEST_SUITE_P(Modes, NavigatorAllModes, ::testing::ValuesIn(kAllModes),
                         [](const auto& info) { return std::string(modeName(info.param)); });

TEST(Navigator, EmptySessionSaysSo) {
  const DebugSession s = DebugSession::fromTrace(Trace::fromEvents(nlohmann::json::object(), {}));
  const MoveResult r = navigate(s, 0, Move::Next);
  EXPECT_FALSE(r.event);
  EXPECT_EQ(r.message, "the trace has no events yet");
}

TEST(Navigator, EventNumbers) {
  EXPECT_EQ(parseEventNumber("12", 20).value(), 12u);
  EXPECT_EQ(parseEventNumber(" #19 ", 20).value(), 19u);
  EXPECT_NE(parseEventNumber("20", 20).error().message.find("0 .. 19"), std::string::npos);
  EXPECT_FALSE(parseEventNumber("x", 20).ok());
  EXPECT_FALSE(parseEventNumber("", 20).ok());
  EXPECT_FALSE(parseEventNumber("-3", 20).ok());
}

}  // namespace
}  // namespace hyposcope::viewer
