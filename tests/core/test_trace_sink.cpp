// The in-memory recorder and the emitter that feeds every sink: the recorder keeps every event in
// order when it outgrows its first store (which is reserved ahead and moved when full), and the
// emitter, which reuses one Event per kind, stamps seq, context and time and hands over exactly
// the payload it was given, also when a kind with vectors is emitted again with fewer elements.
#include <gtest/gtest.h>

#include "hyposcope/trace/trace_sink.hpp"
#include "search/emitter.hpp"
#include "trace_fixtures.hpp"

namespace hyposcope {
namespace {

using testing::allKindsEvents;
using testing::firstDifference;

TEST(RecordingSink, KeepsEveryEventInOrderAcrossGrowth) {
  RecordingSink sink;
  const std::size_t first = sink.events().capacity();
  ASSERT_GT(first, 0u);
  const std::size_t n = first + first / 2 + 3;  // forces one move to a bigger store
  Event e;
  for (std::size_t i = 0; i < n; ++i) {
    e.seq = i;
    e.time = static_cast<double>(i) * 1e-9;
    if (i % 1000 == 7) {
      e.payload = GraphRevised{1, 2, 3, std::vector<NodeId>(i % 5, static_cast<NodeId>(i))};
    } else {
      e.payload = EdgeGenerated{static_cast<NodeId>(i), kNoNode, LatticeState{}, 1, 3, EdgeVerdict::Kept, 0.5};
    }
    sink.record(e);
  }
  const auto& events = sink.events();
  ASSERT_EQ(events.size(), n);
  EXPECT_GT(events.capacity(), first);
  for (std::size_t i = 0; i < n; i += 997) {
    ASSERT_EQ(events[i].seq, i);
    if (i % 1000 == 7) {
      ASSERT_TRUE(std::holds_alternative<GraphRevised>(events[i].payload));
      EXPECT_EQ(std::get<GraphRevised>(events[i].payload).removed.size(), i % 5);
    } else {
      ASSERT_TRUE(std::holds_alternative<EdgeGenerated>(events[i].payload));
      EXPECT_EQ(std::get<EdgeGenerated>(events[i].payload).from, static_cast<NodeId>(i));
    }
  }
  EXPECT_EQ(events.back().seq, n - 1);
  auto taken = sink.take();
  EXPECT_EQ(taken.size(), n);
  EXPECT_TRUE(sink.events().empty());
  sink.record(e);  // usable again after take()
  EXPECT_EQ(sink.events().size(), 1u);
}

TEST(Emitter, StampsAndForwardsEachPayloadAsGiven) {
  RecordingSink sink;
  const auto t0 = std::chrono::steady_clock::now();
  search::Emitter emitter(&sink, t0);
  ASSERT_TRUE(emitter.on());
  // Every kind twice, the second time in reverse order, so each reused Event changes content.
  auto payloads = allKindsEvents();
  std::vector<Event> expected;
  for (int round = 0; round < 2; ++round) {
    for (std::size_t k = 0; k < payloads.size(); ++k) {
      const Event& src = payloads[round == 0 ? k : payloads.size() - 1 - k];
      const ContextId context = static_cast<ContextId>(expected.size() % 3);
      std::visit([&](const auto& p) { emitter.emit(context, p); }, src.payload);
      expected.push_back(Event{expected.size(), context, 0.0, src.payload});
    }
  }
  // Vectors shrink in place: a GraphRevised with fewer removed nodes than the last one.
  emitter.emit(4, GraphRevised{1, 2, 3, {9, 8, 7, 6, 5}});
  emitter.emit(4, GraphRevised{1, 2, 3, {4}});
  expected.push_back(Event{expected.size(), 4, 0.0, GraphRevised{1, 2, 3, {9, 8, 7, 6, 5}}});
  expected.push_back(Event{expected.size(), 4, 0.0, GraphRevised{1, 2, 3, {4}}});
  const auto& got = sink.events();
  ASSERT_EQ(got.size(), expected.size());
  double last = 0.0;
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_GE(got[i].time, last) << i;  // times never run backwards
    last = got[i].time;
    expected[i].time = got[i].time;     // the clock's value is not ours to predict
  }
  EXPECT_EQ(firstDifference(expected, got), -1);
}

TEST(Emitter, WithoutASinkEmitsNothing) {
  search::Emitter emitter(nullptr, std::chrono::steady_clock::now());
  EXPECT_FALSE(emitter.on());
  emitter.emit(0, NodeExpanded{1, 2.0, 3.0});  // must be a no-op, not a crash
  EXPECT_EQ(emitter.newContext(), 1u);
}

}  // namespace
}  // namespace hyposcope
