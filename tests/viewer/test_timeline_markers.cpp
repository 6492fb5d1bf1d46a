// Timeline markers: collected incrementally as a trace grows, equal to a scan; binned to pixel
// columns exactly as a per-event binning would.
#include <gtest/gtest.h>

#include <set>

#include "timeline_markers.hpp"
#include "viewer_fixtures.hpp"

namespace hyposcope::viewer {
namespace {

class MarkersAllModes : public ::testing::TestWithParam<Mode> {};

TEST_P(MarkersAllModes, IncrementalEqualsOneScanAndColumnsEqualBinning) {
  const DebugSession s = testing::recordedSession(GetParam());
  const Trace& full = s.trace();
  TimelineMarkers once;
  once.update(full);
  // The same events arriving in uneven batches.
  Trace growing = Trace::fromEvents(full.metadata(), {});
  TimelineMarkers inc;
  std::size_t at = 0, batch = 1;
  while (at < full.size()) {
    const std::size_t n = std::min(batch, full.size() - at);
    growing.append(std::span<const Event>(full.events().data() + at, n));
    inc.update(growing);
    at += n;
    batch = batch * 3 + 1;
  }
  for (std::size_t m = 0; m < kMarkerKindCount; ++m) {
    const auto k = static_cast<MarkerKind>(m);
    EXPECT_EQ(inc.events(k), once.events(k)) << markerKindName(k);
    std::vector<std::uint64_t> scan;
    for (std::uint64_t i = 0; i < full.size(); ++i) {
      const bool kind = full.at(i).payload.index() == kindIndex(markerEventKind(k));
      const bool mainOnly = k == MarkerKind::Iteration || k == MarkerKind::Solution;
      if (kind && (!mainOnly || full.at(i).context == 0)) scan.push_back(i);
    }
    EXPECT_EQ(once.events(k), scan) << markerKindName(k);
    for (int width : {1, 7, 300, 1600, 100000}) {
      std::set<int> cols;
      for (std::uint64_t e : scan) cols.insert(static_cast<int>(static_cast<long double>(e) * width / full.size()));
      const auto got = once.columns(k, full.size(), width);
      EXPECT_EQ(std::vector<int>(cols.begin(), cols.end()), got) << markerKindName(k) << " width " << width;
    }
  }
  if (isMultiHypothesis(GetParam())) {
    EXPECT_FALSE(once.events(MarkerKind::GoalEvaluation).empty());
  }
  EXPECT_FALSE(once.events(MarkerKind::Iteration).empty());
}

INSTANTIATE_TEST_SUITE_P(Modes, MarkersAllModes, ::testing::ValuesIn(kAllModes),
                         [](const auto& info) { return std::string(modeName(info.param)); });

TEST(TimelineMarkers, ColumnToEventIsClamped) {
  EXPECT_EQ(eventAtColumn(-5.0, 100, 1000), 0u);
  EXPECT_EQ(eventAtColumn(50.0, 100, 1000), 500u);
  EXPECT_EQ(eventAtColumn(100.0, 100, 1000), 999u);
  EXPECT_EQ(eventAtColumn(3.0, 0, 1000), 0u);
  EXPECT_EQ(eventAtColumn(3.0, 100, 0), 0u);
  // The event under a pixel's centre falls back into that pixel's column.
  for (int x = 0; x < 100; ++x) {
    const std::uint64_t e = eventAtColumn(x + 0.5, 100, 12345);
    EXPECT_EQ(static_cast<int>(e * 100 / 12345), x);
  }
}

}  // namespace
}  // namespace hyposcope::viewer
