// The event list's model: rows equal a scan under every filter, grow with the trace, and map an
// event to its row both ways; rows are formatted with their key fields.
#include <gtest/gtest.h>

#include "event_list.hpp"
#include "viewer_fixtures.hpp"

namespace hyposcope::viewer {
namespace {

class EventListAllModes : public ::testing::TestWithParam<Mode> {};

TEST_P(EventListAllModes, FilteredRowsEqualAScanAndGrowWithTheTrace) {
  const DebugSession s = testing::recordedSession(GetParam());
  const Trace& full = s.trace();
  std::vector<EventFilter> filters(5);
  filters[1].kinds.fill(false);
  filters[1].kinds[kindIndex(EventKind::NodeExpanded)] = true;
  filters[2].contexts = EventFilter::Contexts::Main;
  filters[3].contexts = EventFilter::Contexts::Reroutes;
  filters[4].contexts = EventFilter::Contexts::One;
  filters[4].context = full.contexts().size() > 1 ? full.contexts()[1].id : 0;
  filters[4].kinds[kindIndex(EventKind::EdgeGenerated)] = false;
  for (const EventFilter& f : filters) {
    std::vector<std::uint64_t> want;
    for (std::uint64_t i = 0; i < full.size(); ++i) {
      if (f.passes(full.at(i))) want.push_back(i);
    }
    EventListModel model;
    model.setFilter(f);
    Trace growing = Trace::fromEvents(full.metadata(), {});
    for (std::size_t at = 0; at < full.size(); at += 97) {
      growing.append(std::span<const Event>(full.events().data() + at, std::min<std::size_t>(97, full.size() - at)));
      model.update(growing);
    }
    ASSERT_EQ(model.rowCount(), want.size());
    for (std::size_t r = 0; r < want.size(); ++r) {
      ASSERT_EQ(model.eventAt(r), want[r]);
      ASSERT_EQ(model.rowOf(want[r]), r);
    }
    // An event filtered out maps to the row before it.
    for (std::uint64_t k = 0; k < full.size(); k += 13) {
      const auto it = std::upper_bound(want.begin(), want.end(), k);
      const auto row = model.rowOf(k);
      if (it == want.begin()) {
        EXPECT_FALSE(row) << k;
      } else {
        EXPECT_EQ(row, static_cast<std::size_t>(it - want.begin() - 1)) << k;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Modes, EventListAllModes, ::testing::ValuesIn(kAllModes),
                         [](const auto& info) { return std::string(modeName(info.param)); });

TEST(EventList, ChangingTheFilterRebuildsAndClearingItNeedsNoTable) {
  const DebugSession s = testing::recordedSession(Mode::GEGRH);
  EventListModel model;
  model.update(s.trace());
  EXPECT_EQ(model.rowCount(), s.size());
  EXPECT_EQ(model.eventAt(17), 17u);
  EventFilter f;
  f.kinds.fill(false);
  f.kinds[kindIndex(EventKind::SolutionImproved)] = true;
  model.setFilter(f);
  EXPECT_EQ(model.rowCount(), s.trace().count(EventKind::SolutionImproved));
  model.setFilter(EventFilter{});
  EXPECT_EQ(model.rowCount(), s.size());
}

TEST(EventList, RowsNameTheirKeyFields) {
  const DebugSession s = testing::recordedSession(Mode::GEGRH);
  const Trace& t = s.trace();
  bool sawExpansion = false, sawReroute = false;
  for (std::uint64_t k = 0; k < t.size(); ++k) {
    const EventRow row = formatEventRow(t, k);
    EXPECT_EQ(row.index, std::to_string(k));
    EXPECT_EQ(row.kind, eventKindName(t.at(k).payload));
    if (const auto* e = std::get_if<NodeExpanded>(&t.at(k).payload); e && !sawExpansion) {
      EXPECT_EQ(row.fields.rfind("node " + std::to_string(e->node) + "  g ", 0), 0u) << row.fields;
      sawExpansion = true;
    }
    if (t.at(k).context != 0 && !sawReroute) {
      EXPECT_EQ(row.context.rfind("reroute " + std::to_string(t.at(k).context) + " (h", 0), 0u) << row.context;
      sawReroute = true;
    }
  }
  EXPECT_TRUE(sawExpansion);
  EXPECT_TRUE(sawReroute);
  EXPECT_EQ(contextLabel(t, 0), "main");
}

}  // namespace
}  // namespace hyposcope::viewer
