// Playback on recorded searches of every mode, with a fake clock: speed, carried fractions,
// stopping at breakpoint hits in order, and pausing at the end.
#include <gtest/gtest.h>

#include "playback.hpp"
#include "viewer_fixtures.hpp"

namespace hyposcope::viewer {
namespace {

TEST(PlaybackClock, CarriesFractionsAndClampsSpeed) {
  PlaybackClock c;
  EXPECT_EQ(c.advance(1.0), 0u);  // paused
  c.setSpeed(100.0);
  c.play();
  std::uint64_t total = 0;
  for (int i = 0; i < 60; ++i) total += c.advance(1.0 / 60.0);
  EXPECT_NEAR(static_cast<double>(total), 100.0, 1.0);
  c.setSpeed(1e12);
  EXPECT_EQ(c.speed(), PlaybackClock::kMaxSpeed);
  c.setSpeed(0.0);
  EXPECT_EQ(c.speed(), PlaybackClock::kMinSpeed);
  c.setSpeed(8.0);
  c.faster();
  EXPECT_EQ(c.speed(), 16.0);
  c.slower();
  c.slower();
  EXPECT_EQ(c.speed(), 4.0);
  // A stalled frame plays at most a quarter second.
  c.setSpeed(1000.0);
  EXPECT_LE(c.advance(10.0), 251u);
  c.toggle();
  EXPECT_FALSE(c.playing());
}

class PlaybackAllModes : public ::testing::TestWithParam<Mode> {};

TEST_P(PlaybackAllModes, PlayingStopsAtEachHitInOrderThenAtTheEnd) {
  const DebugSession s = testing::recordedSession(GetParam());
  BreakpointList list;
  list.add(Breakpoint::onKind(EventKind::SolutionImproved));
  list.add(Breakpoint::onKind(EventKind::GraphRevised));
  std::vector<std::uint64_t> want;
  for (std::uint64_t i = 1; i < s.size(); ++i) {
    const auto& p = s.trace().at(i).payload;
    if (std::holds_alternative<SolutionImproved>(p) || std::holds_alternative<GraphRevised>(p)) want.push_back(i);
  }
  PlaybackClock clock;
  clock.setSpeed(997.0);
  std::uint64_t at = 0;
  std::vector<std::uint64_t> stops;
  for (int frame = 0; frame < 1000000; ++frame) {
    if (!clock.playing()) clock.play();
    const PlayStep step = playFrame(s, at, clock.advance(1.0 / 60.0), list, clock);
    ASSERT_GE(step.event, at);
    at = step.event;
    if (step.stoppedAtBreakpoint) {
      EXPECT_FALSE(clock.playing());
      stops.push_back(at);  // playing on from here looks only past the hit
    }
    if (step.reachedEnd) {
      EXPECT_FALSE(clock.playing());
      EXPECT_EQ(at, s.size() - 1);
      break;
    }
  }
  EXPECT_EQ(stops, want);
}

INSTANTIATE_TEST_SUITE_P(Modes, PlaybackAllModes, ::testing::ValuesIn(kAllModes),
                         [](const auto& info) { return std::string(modeName(info.param)); });

TEST(Playback, NothingDueNothingMoves) {
  const DebugSession s = testing::recordedSession(Mode::SH);
  PlaybackClock clock;
  clock.play();
  const PlayStep step = playFrame(s, 3, 0, {}, clock);
  EXPECT_EQ(step.event, 3u);
  EXPECT_TRUE(clock.playing());
}

}  // namespace
}  // namespace hyposcope::viewer
