// The event codec: every kind round-trips bit for bit (NaN, infinities, -0.0, kNoNode, extreme
// integers, empty and long vectors), damaged records are refused with a typed error that names
// the offset, and CRC32 and the varint widths match the documented layout.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <random>
#include <set>
#include <string>

#include "hyposcope/trace_codec.hpp"
#include "hyposcope/trace_file.hpp"
#include "hyposcope/trace_json.hpp"
#include "trace/frame.hpp"
#include "trace_fixtures.hpp"

namespace hyposcope {
namespace {

using testing::allKindsEvents;
using testing::firstDifference;

std::vector<std::uint8_t> encodeAll(const std::vector<Event>& events) {
  std::vector<std::uint8_t> out;
  TraceRecordState state{events.empty() ? 0 : events.front().seq, 0};
  for (const Event& e : events) encodeTraceEvent(e, state, out);
  return out;
}

TEST(TraceCodec, FixtureCoversEveryKind) {
  std::set<std::size_t> kinds;
  for (const Event& e : allKindsEvents()) kinds.insert(e.payload.index());
  EXPECT_EQ(kinds.size(), kEventKindCount);
}

TEST(TraceCodec, EveryKindRoundTripsBitForBit) {
  const auto events = allKindsEvents();
  const auto bytes = encodeAll(events);
  auto decoded = decodeTraceEvents(bytes, events.front().seq, static_cast<std::uint32_t>(events.size()), "test");
  ASSERT_TRUE(decoded.ok()) << decoded.error().describe();
  EXPECT_EQ(firstDifference(events, *decoded), -1);
}

TEST(TraceCodec, EachKindRoundTripsAlone) {
  for (const Event& e : allKindsEvents()) {
    std::vector<std::uint8_t> bytes;
    TraceRecordState state{e.seq, 0};
    encodeTraceEvent(e, state, bytes);
    auto decoded = decodeTraceEvents(bytes, e.seq, 1, "one");
    ASSERT_TRUE(decoded.ok()) << eventKindName(e.payload) << ": " << decoded.error().describe();
    EXPECT_EQ(firstDifference({e}, *decoded), -1) << eventKindName(e.payload);
  }
}

TEST(TraceCodec, LongSyntheticStreamRoundTrips) {
  testing::SyntheticSearch search(7);
  const auto events = search.run(20000);
  const auto bytes = encodeAll(events);
  auto decoded = decodeTraceEvents(bytes, 0, static_cast<std::uint32_t>(events.size()), "synthetic");
  ASSERT_TRUE(decoded.ok()) << decoded.error().describe();
  EXPECT_EQ(firstDifference(events, *decoded), -1);
}

TEST(TraceCodec, SmallValuesTakeOneByte) {
  // kind, seq delta 0, context 0, time delta 0 ns, node id 3 (stored as 4), g (8), h (8).
  std::vector<std::uint8_t> bytes;
  TraceRecordState state{5, 0};
  encodeTraceEvent(Event{5, 0, 0.0, NodeExpanded{3, 1.0, 2.0}}, state, bytes);
  EXPECT_EQ(bytes.size(), 1u + 1 + 1 + 1 + 1 + 8 + 8);
  EXPECT_EQ(bytes[0], 2);  // node_expanded is variant index 2
  EXPECT_EQ(bytes[4], 4);  // id + 1
  // kNoNode is one zero byte.
  bytes.clear();
  state = {0, 0};
  encodeTraceEvent(Event{0, 0, 0.0, DivergenceFound{0, 0, kNoNode}}, state, bytes);
  EXPECT_EQ(bytes.size(), 4u + 3);
  EXPECT_EQ(bytes.back(), 0);
}

TEST(TraceCodec, ClockTimesAreNanosecondDeltasAndOthersStayExact) {
  // A time from a nanosecond clock: 1 234 567 ns after the previous record's 1 233 567 ns.
  TraceRecordState state{0, 1'233'567};
  std::vector<std::uint8_t> bytes;
  encodeTraceEvent(Event{0, 0, 1'234'567 / 1e9, GoalReached{1, 2.0}}, state, bytes);
  EXPECT_EQ(state.prevTimeNs, 1'234'567);
  EXPECT_EQ(bytes.size(), 3u + 2 + 1 + 8);  // delta 1000 ns: zigzag 2000, tagged 4000 -> 2 bytes
  // Times that are not whole nanoseconds, -0.0, NaN and huge values are stored raw (tag + 8 bytes).
  for (double t : {0.1234567891234, -0.0, std::nan(""), 1e300, -HUGE_VAL}) {
    bytes.clear();
    TraceRecordState s{0, 0};
    encodeTraceEvent(Event{0, 0, t, GoalReached{1, 2.0}}, s, bytes);
    EXPECT_EQ(bytes.size(), 3u + 9 + 1 + 8) << t;
    auto back = decodeTraceEvents(bytes, 0, 1, "t");
    ASSERT_TRUE(back.ok());
    EXPECT_TRUE(testing::bitsEqual(back->front().time, t)) << t;
  }
}

TEST(TraceCodec, Crc32MatchesTheStandardCheckValue) {
  const std::string s = "123456789";
  EXPECT_EQ(traceCrc32({reinterpret_cast<const std::uint8_t*>(s.data()), s.size()}), 0xCBF43926u);
  EXPECT_EQ(traceCrc32({}), 0u);
  const auto* p = reinterpret_cast<const std::uint8_t*>(s.data());
  EXPECT_EQ(traceCrc32Update(traceCrc32({p, 4}), {p + 4, 5}), 0xCBF43926u);
}

// The encoder was rewritten for speed (raw-pointer writes, a repeated time as one byte); the bytes
// must still be those of the released v1 format: every chunk of the committed v1 sample, re-encoded
// from its events, gives back the chunk's payload byte for byte.
TEST(TraceCodec, EncoderWritesTheReleasedV1BytesExactly) {
  const auto path = std::filesystem::path(HYPOSCOPE_SOURCE_DIR) / "tests/data/traces/trace_v1.hpstrace";
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << path;
  const std::vector<std::uint8_t> file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto trace = TraceFile::open(path);
  ASSERT_TRUE(trace.ok()) << trace.error().describe();
  ASSERT_GT(trace->chunks().size(), 3u);
  for (std::size_t i = 0; i < trace->chunks().size(); ++i) {
    const TraceChunkInfo& c = trace->chunks()[i];
    ASSERT_LE(c.offset + kTraceFrameHeaderSize + c.storedSize, file.size());
    auto header = trace_detail::parseFrameHeader({file.data() + c.offset, kTraceFrameHeaderSize});
    ASSERT_TRUE(header.ok()) << header.error().describe();
    auto raw = trace_detail::unpackPayload(*header, {file.data() + c.offset + kTraceFrameHeaderSize, c.storedSize});
    ASSERT_TRUE(raw.ok()) << raw.error().describe();
    auto events = trace->readChunk(i);
    ASSERT_TRUE(events.ok()) << events.error().describe();
    std::vector<std::uint8_t> again;
    TraceRecordState state{c.firstSeq, 0};
    for (const Event& e : *events) encodeTraceEvent(e, state, again);
    EXPECT_EQ(again, *raw) << "chunk " << i;
    // The writer's entry point, filling a working buffer, writes the same bytes.
    std::vector<std::uint8_t> buffer(7);  // too small on purpose: it must grow
    std::size_t used = 0;
    state = TraceRecordState{c.firstSeq, 0};
    for (const Event& e : *events) used = encodeTraceEventAt(e, state, buffer, used);
    ASSERT_EQ(used, raw->size());
    EXPECT_TRUE(std::equal(raw->begin(), raw->end(), buffer.begin())) << "chunk " << i;
  }
}

// Repeated times take the one-byte path; it must agree with the arithmetic path in every case,
// including after a raw (non-nanosecond) time and for -0.0, which only looks equal to 0.0.
TEST(TraceCodec, RepeatedTimesRoundTripAfterEveryKindOfTime) {
  std::vector<Event> events;
  std::uint64_t seq = 0;
  for (double t : {0.0, 0.0, 1e-9, 1e-9, 0.1234567891234, 0.1234567891234, 2e-9, -0.0, -0.0, 0.0, 5e-9, 5e-9,
                   std::nan(""), std::nan(""), 3e-9}) {
    events.push_back(Event{seq++, 0, t, GoalReached{1, 2.0}});
  }
  const auto bytes = encodeAll(events);
  auto decoded = decodeTraceEvents(bytes, 0, static_cast<std::uint32_t>(events.size()), "times");
  ASSERT_TRUE(decoded.ok()) << decoded.error().describe();
  EXPECT_EQ(firstDifference(events, *decoded), -1);
  // A state set up by hand ({seq, ns}) never takes the shortcut: time 0.0 after 1000 ns is the
  // delta -1000 (two bytes), even though its bits equal the state's zeroed cache.
  std::vector<std::uint8_t> one;
  TraceRecordState state{0, 1'000};
  encodeTraceEvent(Event{0, 0, 0.0, GoalReached{1, 2.0}}, state, one);
  EXPECT_EQ(one.size(), 3u + 2 + 1 + 8);
  EXPECT_EQ(state.prevTimeNs, 0);
}

// The CRC runs eight bytes per step; it must equal the one-byte-per-step definition for every
// length and alignment (the tail loop and the 8-byte loop both).
TEST(TraceCodec, Crc32SlicedEqualsBytewise) {
  std::vector<std::uint32_t> table(256);
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? (0xEDB88320u ^ (c >> 1)) : (c >> 1);
    table[i] = c;
  }
  auto bytewise = [&](const std::uint8_t* p, std::size_t n) {
    std::uint32_t c = 0xFFFFFFFFu;
    for (std::size_t i = 0; i < n; ++i) c = table[(c ^ p[i]) & 0xFFu] ^ (c >> 8);
    return c ^ 0xFFFFFFFFu;
  };
  std::mt19937 rng(11);
  std::vector<std::uint8_t> data(300);
  for (auto& b : data) b = static_cast<std::uint8_t>(rng());
  for (std::size_t start = 0; start < 9; ++start) {
    for (std::size_t n = 0; start + n <= data.size(); n += 1 + n / 8) {
      EXPECT_EQ(traceCrc32({data.data() + start, n}), bytewise(data.data() + start, n)) << start << "+" << n;
    }
  }
  EXPECT_EQ(traceCrc32Update(traceCrc32({data.data(), 13}), {data.data() + 13, 200}), bytewise(data.data(), 213));
}

TEST(TraceCodec, RefusesDamagedRecordsWithTheOffset) {
  const auto events = allKindsEvents();
  const auto bytes = encodeAll(events);
  const auto n = static_cast<std::uint32_t>(events.size());
  // Unknown kind in the first byte.
  auto bad = bytes;
  bad[0] = 200;
  auto r = decodeTraceEvents(bad, 0, n, "chunk at offset 77");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::Corrupt);
  EXPECT_NE(r.error().message.find("chunk at offset 77"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("unknown event kind 200"), std::string::npos) << r.error().message;
  // Too few bytes for the count; too many bytes; too many events claimed.
  for (std::size_t cut = 0; cut < bytes.size(); ++cut) {
    auto t = decodeTraceEvents({bytes.data(), cut}, 0, n, "prefix");
    ASSERT_FALSE(t.ok()) << cut;
    EXPECT_EQ(t.error().kind, ErrorKind::Corrupt);
  }
  auto extra = bytes;
  extra.push_back(0);
  EXPECT_EQ(decodeTraceEvents(extra, 0, n, "x").error().kind, ErrorKind::Corrupt);
  EXPECT_EQ(decodeTraceEvents(bytes, 0, n + 1, "x").error().kind, ErrorKind::Corrupt);
  EXPECT_EQ(decodeTraceEvents(bytes, 0, 0xFFFFFFFFu, "x").error().kind, ErrorKind::Corrupt);
}

TEST(TraceCodec, RefusesOutOfRangeEnumsBoolsAndCounts) {
  std::vector<std::uint8_t> b;
  TraceRecordState s1, s2;
  encodeTraceEvent(Event{0, 0, 0.0, SearchFinished{FinishReason::Optimal, 1, 0.5, 1.0, true}}, s1, b);
  auto reason = b;
  reason[4] = 9;  // the reason byte follows kind, seq, context and time (one byte each here)
  EXPECT_NE(decodeTraceEvents(reason, 0, 1, "x").error().message.find("reason value 9"), std::string::npos);
  auto flag = b;
  flag.at(flag.size() - 1) = 2;
  EXPECT_NE(decodeTraceEvents(flag, 0, 1, "x").error().message.find("boolean"), std::string::npos);
  // A vector count far beyond the bytes left must not allocate.
  std::vector<std::uint8_t> g;
  encodeTraceEvent(Event{0, 0, 0.0, GraphRevised{1, 2, 3, {}}}, s2, g);
  g.back() = 0xFF;  // count varint continues...
  for (int i = 0; i < 8; ++i) g.push_back(0xFF);
  g.push_back(0x01);
  auto big = decodeTraceEvents(g, 0, 1, "x");
  ASSERT_FALSE(big.ok());
  EXPECT_EQ(big.error().kind, ErrorKind::Corrupt);
}

TEST(TraceJson, EveryKindRoundTripsThroughJsonText) {
  for (const Event& e : allKindsEvents()) {
    const auto text = eventToJson(e).dump();
    auto back = eventFromJson(nlohmann::json::parse(text));
    ASSERT_TRUE(back.ok()) << text << ": " << back.error().describe();
    EXPECT_EQ(testing::firstDifference({e}, {*back}), -1) << text;
  }
}

TEST(TraceJson, NamesKindsAndEnumsAndWritesNonFiniteAsStrings) {
  const auto events = allKindsEvents();
  const auto j = eventToJson(events[3]);
  EXPECT_EQ(j["kind"], "edge_generated");
  EXPECT_EQ(j["data"]["verdict"], "target_invalid");
  EXPECT_TRUE(j["data"]["to"].is_null());
  EXPECT_EQ(eventToJson(events[2])["data"]["h"], "NaN");
  EXPECT_EQ(eventToJson(events[4])["data"]["h"], "-Infinity");
  EXPECT_EQ(eventToJson(events[0])["data"]["mode"], "gegrh");
}

TEST(TraceJson, RejectsBadJsonWithTheField) {
  auto j = eventToJson(allKindsEvents()[2]);
  j["data"]["node"] = "seven";
  auto r = eventFromJson(j);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::Parse);
  EXPECT_NE(r.error().message.find("node"), std::string::npos) << r.error().message;
  j = eventToJson(allKindsEvents()[2]);
  j["kind"] = "node_exploded";
  EXPECT_FALSE(eventFromJson(j).ok());
  j = eventToJson(allKindsEvents()[3]);
  j["data"]["toState"]["heading"] = 256;
  EXPECT_FALSE(eventFromJson(j).ok());
  EXPECT_FALSE(eventFromJson(nlohmann::json::array()).ok());
}

TEST(TraceJson, ParsesKindLists) {
  auto k = parseEventKinds("node_expanded,solution_improved");
  ASSERT_TRUE(k.ok());
  EXPECT_EQ(k->count(), 2u);
  EXPECT_TRUE(k->test(2));
  auto bad = parseEventKinds("node_expanded,nope");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("'nope'"), std::string::npos);
  EXPECT_FALSE(parseEventKinds("").ok());
}

}  // namespace
}  // namespace hyposcope
