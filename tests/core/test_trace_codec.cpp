// The event codec: every kind round-trips bit for bit (NaN, infinities, -0.0, kNoNode, extreme
// integers, empty and long vectors), damaged records are refused with a typed error that names
// the offset, and CRC32 and the varint widths match the documented layout.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <set>
#include <string>

#include "hyposcope/trace/trace_codec.hpp"
#include "hyposcope/trace/trace_file.hpp"
#include "hyposcope/trace/trace_json.hpp"
#include "trace/frame.hpp"
#include "trace_fixtures.hpp"

namespace hyposcope {
namespace {

using testing::allKindsEvents;
using testing::firstDifference;

std::vector<std::uint8_t> encodeAll(const std::vector<Event>& events) {
  std::vector<std::uint8_t> out;
  TraceRecordState state = traceChunkStart(events.empty() ? 0 : events.front().seq);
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
    TraceRecordState state = traceChunkStart(e.seq);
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
  // The first record of a chunk at seq 5, context 0, time 0: it continues the chunk's start state
  // (seq 4, context 0, time 0), so its header is the tag alone: kind 2 | NEXT 0x10; then node id 3
  // (stored as 4), g (8), h (8).
  std::vector<std::uint8_t> bytes;
  TraceRecordState state = traceChunkStart(5);
  encodeTraceEvent(Event{5, 0, 0.0, NodeExpanded{3, 1.0, 2.0}}, state, bytes);
  EXPECT_EQ(bytes.size(), 1u + 1 + 8 + 8);
  EXPECT_EQ(bytes[0], 0x12);
  EXPECT_EQ(bytes[1], 4);  // id + 1
  // Not continuing (seq 7 after 5): tag, seq delta zigzag(2) = 4, context, time delta 0 (the byte
  // 0), then the fields; kNoNode is one zero byte.
  encodeTraceEvent(Event{7, 0, 0.0, DivergenceFound{0, 0, kNoNode}}, state, bytes);
  EXPECT_EQ(bytes.size(), 18u + 4 + 3);
  EXPECT_EQ(bytes[18], 6);
  EXPECT_EQ(bytes[19], 4);
  EXPECT_EQ(bytes.back(), 0);
  auto back = decodeTraceEvents(bytes, 5, 2, "small");
  ASSERT_TRUE(back.ok()) << back.error().describe();
  EXPECT_EQ(back->at(1).seq, 7u);
}

// Version 2's short forms, byte by byte: in a search, an edge follows its node_expanded (or an
// edge of the same expansion) at the next seq with the same time, and a kept edge's cost update
// follows the edge.
TEST(TraceCodec, EdgesOfAnExpansionTakeTheShortForms) {
  const double t = 100'000 / 1e9;
  const LatticeState a{10, 20, 3, 1}, b{11, 19, 4, 2};
  const std::vector<Event> events{
      {100, 0, t, NodeExpanded{7, 1.5, 2.5}},
      {101, 0, t, EdgeGenerated{7, kNoNode, a, 12, 0b111, EdgeVerdict::Kinodynamic, 0.75}},
      {102, 0, t, EdgeGenerated{7, 40, b, 13, 0b111, EdgeVerdict::Kept, 0.75}},
      {103, 0, t, NodeCostImproved{40, 7, 13, 2.25, 1.75, true, {}}},
      {104, 0, t, EdgeGenerated{7, 41, a, 300, 0b011, EdgeVerdict::NotImproving, 1.25}},
  };
  std::vector<std::size_t> sizes;
  std::vector<std::uint8_t> bytes;
  TraceRecordState state = traceChunkStart(100);
  for (const Event& e : events) {
    const std::size_t before = bytes.size();
    encodeTraceEvent(e, state, bytes);
    sizes.push_back(bytes.size() - before);
  }
  // node_expanded: tag, seq delta zigzag(1), context, time (1e5 ns: zigzag 2e5 << 1, 3 bytes), node,
  // g, h.
  EXPECT_EQ(sizes[0], 1u + 1 + 1 + 3 + 1 + 16);
  // First edge: tag (3 | NEXT | FROM), edge byte (verdict 3 | NOTO), x delta zigzag(10) = 20,
  // y zigzag(20) = 40, heading | speed << 4, primitive, mask (differs from the start state's 0),
  // cost (differs from the start state's 0.0).
  const std::size_t e1 = sizes[0];
  EXPECT_EQ(sizes[1], 1u + 1 + 1 + 1 + 1 + 1 + 1 + 8);
  EXPECT_EQ(bytes[e1], 0x03 | 0x10 | 0x20);
  EXPECT_EQ(bytes[e1 + 1], 0x03 | 0x08);
  EXPECT_EQ(bytes[e1 + 2], 20);
  EXPECT_EQ(bytes[e1 + 3], 40);
  EXPECT_EQ(bytes[e1 + 4], 3 | 1 << 4);
  EXPECT_EQ(bytes[e1 + 5], 12);
  EXPECT_EQ(bytes[e1 + 6], 7);
  // Second edge: the same cost and mask: tag (3 | NEXT | FROM | COST | MASK), edge byte (kept),
  // to (41), x zigzag(1) = 2, y zigzag(-1) = 1, heading | speed, primitive.
  const std::size_t e2 = e1 + sizes[1];
  EXPECT_EQ(sizes[2], 7u);
  EXPECT_EQ(bytes[e2], 0x03 | 0x10 | 0x20 | 0x40 | 0x80);
  EXPECT_EQ(bytes[e2 + 1], 0x00);
  EXPECT_EQ(bytes[e2 + 2], 41);
  EXPECT_EQ(bytes[e2 + 3], 2);
  EXPECT_EQ(bytes[e2 + 4], 1);
  // Its cost update: tag (4 | NEXT | EDGE | OPEN | PRIMITIVE: the edge's), g, h, no
  // per-hypothesis costs.
  const std::size_t n1 = e2 + sizes[2];
  EXPECT_EQ(sizes[3], 1u + 16 + 1);
  EXPECT_EQ(bytes[n1], 0x04 | 0x10 | 0x20 | 0x40 | 0x80);
  // Third edge: a new mask and cost, a two-byte primitive (300).
  EXPECT_EQ(sizes[4], 1u + 1 + 1 + 1 + 1 + 1 + 2 + 1 + 8);
  auto back = decodeTraceEvents(bytes, 100, static_cast<std::uint32_t>(events.size()), "short forms");
  ASSERT_TRUE(back.ok()) << back.error().describe();
  EXPECT_EQ(firstDifference(events, *back), -1);
}

// Every combination of what version 2 can leave out (seq, context, time; from, to, cost, mask;
// wide heading and speed; a cost update's node and parent and inOpen), with extreme coordinates,
// round-trips bit for bit, decoded as one chunk and from every start as its own chunk.
TEST(TraceCodec, EveryShortFormCombinationRoundTrips) {
  testing::SplitMix64 rng(5);
  std::vector<Event> events;
  std::uint64_t seq = 3;
  ContextId ctx = 0;
  double time = 0.0;
  NodeId node = 1;
  const std::int32_t coords[] = {0, 1, -1, 63, -64, 64, 100000, std::numeric_limits<std::int32_t>::min(),
                                 std::numeric_limits<std::int32_t>::max()};
  const double costs[] = {0.5, -0.0, std::numeric_limits<double>::quiet_NaN(), 0.5,
                          std::numeric_limits<double>::infinity(), 1e-300};
  for (int i = 0; i < 6000; ++i) {
    // The header: mostly continuing, sometimes a seq jump (also backwards), a new context or time.
    const auto r = rng.below(10);
    seq = r == 0 ? seq + 2 + rng.below(1000) : r == 1 ? seq - rng.below(3) : seq + 1;
    if (rng.below(12) == 0) ctx = static_cast<ContextId>(rng.below(4));
    if (rng.below(8) == 0) time = rng.below(5) == 0 ? rng.unit() : static_cast<double>(rng.below(1u << 30)) / 1e9;
    const auto kind = rng.below(10);
    if (kind == 0) {
      node = static_cast<NodeId>(rng.below(5) == 0 ? kNoNode : rng.below(1u << 20));
      events.push_back(Event{seq, ctx, time, NodeExpanded{node, rng.unit(), rng.unit()}});
    } else if (kind <= 7) {
      EdgeGenerated p;
      p.from = rng.below(6) == 0 ? static_cast<NodeId>(rng.below(1000)) : node;
      p.to = rng.below(2) == 0 ? kNoNode : static_cast<NodeId>(rng.below(4) == 0 ? kNoNode - 1 : rng.below(5000));
      p.toState = LatticeState{coords[rng.below(9)], coords[rng.below(9)],
                               static_cast<std::uint8_t>(rng.below(rng.below(5) == 0 ? 256 : 16)),
                               static_cast<std::uint8_t>(rng.below(rng.below(5) == 0 ? 256 : 16))};
      p.primitive = static_cast<std::uint16_t>(rng.below(5) == 0 ? 0xFFFF : rng.below(100));
      p.validityMask = rng.below(4) == 0 ? static_cast<std::uint32_t>(rng.next()) : 0b101;
      p.verdict = static_cast<EdgeVerdict>(rng.below(6));
      p.cost = costs[rng.below(6)];
      events.push_back(Event{seq, ctx, time, p});
    } else {
      NodeCostImproved p;
      const auto* edge = events.empty() ? nullptr : std::get_if<EdgeGenerated>(&events.back().payload);
      if (edge && rng.below(3) != 0) {
        p.node = edge->to;
        p.parent = edge->from;
      } else {
        p.node = static_cast<NodeId>(rng.below(1000));
        p.parent = rng.below(3) == 0 ? kNoNode : node;
      }
      p.g = rng.unit();
      p.h = rng.unit();
      p.inOpen = rng.below(2) == 0;
      for (std::uint64_t k = rng.below(4); k > 0; --k) p.perHypothesis.push_back(rng.unit());
      events.push_back(Event{seq, ctx, time, p});
    }
  }
  const auto bytes = encodeAll(events);
  auto back = decodeTraceEvents(bytes, events.front().seq, static_cast<std::uint32_t>(events.size()), "all");
  ASSERT_TRUE(back.ok()) << back.error().describe();
  EXPECT_EQ(firstDifference(events, *back), -1);
  for (std::size_t from = 0; from < events.size(); from += 97) {
    const std::vector<Event> tail(events.begin() + static_cast<std::ptrdiff_t>(from), events.end());
    auto t = decodeTraceEvents(encodeAll(tail), tail.front().seq, static_cast<std::uint32_t>(tail.size()), "tail");
    ASSERT_TRUE(t.ok()) << from << ": " << t.error().describe();
    ASSERT_EQ(firstDifference(tail, *t), -1) << from;
  }
}

TEST(TraceCodec, Crc32MatchesTheStandardCheckValue) {
  const std::string s = "123456789";
  EXPECT_EQ(traceCrc32({reinterpret_cast<const std::uint8_t*>(s.data()), s.size()}), 0xCBF43926u);
  EXPECT_EQ(traceCrc32({}), 0u);
  const auto* p = reinterpret_cast<const std::uint8_t*>(s.data());
  EXPECT_EQ(traceCrc32Update(traceCrc32({p, 4}), {p + 4, 5}), 0xCBF43926u);
}

// The bytes of the committed sample of the current version are what the encoder writes: every
// chunk, re-encoded from its events, gives back the chunk's payload byte for byte up to its zero
// padding, through both entry points (the writer's fills a working buffer that must grow).
TEST(TraceCodec, EncoderWritesTheCommittedSampleBytesExactly) {
  const auto path = std::filesystem::path(HYPOSCOPE_SOURCE_DIR) / "tests/data/traces" /
                    ("trace_v" + std::to_string(kTraceFormatVersion) + ".hpstrace");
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
    TraceRecordState state = traceChunkStart(c.firstSeq);
    for (const Event& e : *events) encodeTraceEvent(e, state, again);
    ASSERT_LE(again.size(), raw->size()) << "chunk " << i;
    EXPECT_TRUE(std::equal(again.begin(), again.end(), raw->begin())) << "chunk " << i;
    EXPECT_TRUE(std::all_of(raw->begin() + static_cast<std::ptrdiff_t>(again.size()), raw->end(),
                            [](std::uint8_t b) { return b == 0; }))
        << "chunk " << i;
    std::vector<std::uint8_t> buffer(7);  // too small on purpose: it must grow
    std::size_t used = 0;
    state = traceChunkStart(c.firstSeq);
    for (const Event& e : *events) used = encodeTraceEventAt(e, state, buffer, used);
    ASSERT_EQ(used, again.size());
    EXPECT_TRUE(std::equal(again.begin(), again.end(), buffer.begin())) << "chunk " << i;
  }
}

// The two layouts are not interchangeable: a version 1 chunk read as version 2 (or the reverse)
// fails or differs, so the reader must pick the decoder by the file's version; an unknown version
// has no decoder.
TEST(TraceCodec, RecordsDecodeOnlyWithTheirOwnVersion) {
  const auto path = std::filesystem::path(HYPOSCOPE_SOURCE_DIR) / "tests/data/traces/trace_v1.hpstrace";
  const std::vector<std::uint8_t> file = testing::readBytes(path);
  auto trace = TraceFile::open(path);
  ASSERT_TRUE(trace.ok()) << trace.error().describe();
  const TraceChunkInfo& c = trace->chunks().front();
  auto header = trace_detail::parseFrameHeader({file.data() + c.offset, kTraceFrameHeaderSize});
  ASSERT_TRUE(header.ok());
  auto raw = trace_detail::unpackPayload(*header, {file.data() + c.offset + kTraceFrameHeaderSize, c.storedSize});
  ASSERT_TRUE(raw.ok());
  auto v1 = decodeTraceEvents(*raw, c.firstSeq, c.eventCount, "v1", 1);
  ASSERT_TRUE(v1.ok()) << v1.error().describe();
  EXPECT_EQ(firstDifference(*v1, *trace->readChunk(0)), -1);
  auto asV2 = decodeTraceEvents(*raw, c.firstSeq, c.eventCount, "v1 as v2", 2);
  EXPECT_TRUE(!asV2.ok() || firstDifference(*v1, *asV2) != -1);
  EXPECT_EQ(decodeTraceEvents(*raw, c.firstSeq, c.eventCount, "v4", 4).error().kind, ErrorKind::Version);
  EXPECT_EQ(decodeTraceEvents(*raw, c.firstSeq, c.eventCount, "v0", 0).error().kind, ErrorKind::Version);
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
  // A state whose nanosecond base is set by hand never takes the shortcut: time 0.0 after 1000 ns
  // is the delta -1000 (two bytes), even though its bits equal the state's zeroed cache. (Seq 5
  // does not continue the start state, so the time is written.)
  std::vector<std::uint8_t> one;
  TraceRecordState state = traceChunkStart(0);
  state.prevTimeNs = 1'000;
  encodeTraceEvent(Event{5, 0, 0.0, GoalReached{1, 2.0}}, state, one);
  EXPECT_EQ(one.size(), 3u + 2 + 1 + 8 + 1);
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

// On CPUs with PCLMULQDQ, buffers of 64 bytes and more are folded by carry-less multiplication
// (four 16-byte lanes, then one lane, then a table tail): every length through several rounds of
// each loop, at every alignment, with and without a running CRC, must equal the table path and
// the one-byte-per-step definition.
TEST(TraceCodec, Crc32FoldingEqualsTheTables) {
  std::mt19937 rng(12);
  std::vector<std::uint8_t> data(70000);
  for (auto& b : data) b = static_cast<std::uint8_t>(rng());
  std::vector<std::uint32_t> table(256);
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? (0xEDB88320u ^ (c >> 1)) : (c >> 1);
    table[i] = c;
  }
  auto bytewise = [&](std::uint32_t crc, const std::uint8_t* p, std::size_t n) {
    std::uint32_t c = crc ^ 0xFFFFFFFFu;
    for (std::size_t i = 0; i < n; ++i) c = table[(c ^ p[i]) & 0xFFu] ^ (c >> 8);
    return c ^ 0xFFFFFFFFu;
  };
  for (std::size_t start = 0; start < 16; start += 5) {
    for (std::size_t n = 0; n <= 700; ++n) {
      const std::span<const std::uint8_t> s{data.data() + start, n};
      const std::uint32_t expected = bytewise(0, s.data(), n);
      ASSERT_EQ(traceCrc32(s), expected) << start << "+" << n;
      ASSERT_EQ(trace_detail::crc32ByTables(0, s), expected) << start << "+" << n;
      ASSERT_EQ(traceCrc32Update(0x12345678u, s), bytewise(0x12345678u, s.data(), n)) << start << "+" << n;
    }
  }
  for (std::size_t n : {4096u, 65536u, 69999u}) {
    const std::span<const std::uint8_t> s{data.data() + 1, n};
    EXPECT_EQ(traceCrc32(s), bytewise(0, s.data(), n)) << n;
    EXPECT_EQ(trace_detail::crc32ByTables(0, s), bytewise(0, s.data(), n)) << n;
  }
  std::printf("crc32 path on this CPU: %s\n", trace_detail::crc32UsesClmul() ? "carry-less multiply" : "tables");
}

TEST(TraceCodec, RefusesDamagedRecordsWithTheOffset) {
  const auto events = allKindsEvents();
  const auto bytes = encodeAll(events);
  const auto n = static_cast<std::uint32_t>(events.size());
  // Unknown kind in the first tag (kinds are its low four bits: 13..15 are unknown).
  auto bad = bytes;
  bad[0] = 14;
  auto r = decodeTraceEvents(bad, 0, n, "chunk at offset 77");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::Corrupt);
  EXPECT_NE(r.error().message.find("chunk at offset 77"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("unknown event kind 14"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("payload offset 0"), std::string::npos) << r.error().message;
  // Flags a kind does not define.
  bad[0] = static_cast<std::uint8_t>(bytes[0] | 0x40);  // search_started has no flags
  auto f = decodeTraceEvents(bad, 0, n, "flags");
  ASSERT_FALSE(f.ok());
  EXPECT_NE(f.error().message.find("tag flags"), std::string::npos) << f.error().message;
  // Too few bytes for the count; too many bytes; too many events claimed.
  for (std::size_t cut = 0; cut < bytes.size(); ++cut) {
    auto t = decodeTraceEvents({bytes.data(), cut}, 0, n, "prefix");
    ASSERT_FALSE(t.ok()) << cut;
    EXPECT_EQ(t.error().kind, ErrorKind::Corrupt);
  }
  // After the records, zero bytes are padding; anything else is refused.
  auto padded = bytes;
  padded.insert(padded.end(), 100, 0);
  auto p = decodeTraceEvents(padded, 0, n, "padded");
  ASSERT_TRUE(p.ok()) << p.error().describe();
  EXPECT_EQ(firstDifference(events, *p), -1);
  auto extra = padded;
  extra[bytes.size() + 50] = 1;
  auto x = decodeTraceEvents(extra, 0, n, "x");
  ASSERT_FALSE(x.ok());
  EXPECT_EQ(x.error().kind, ErrorKind::Corrupt);
  EXPECT_NE(x.error().message.find("payload offset " + std::to_string(bytes.size() + 50)), std::string::npos)
      << x.error().message;
  // Version 1 has no padding.
  EXPECT_FALSE(decodeTraceEvents(padded, 0, n, "v1", 1).ok());
  EXPECT_EQ(decodeTraceEvents(bytes, 0, n + 1, "x").error().kind, ErrorKind::Corrupt);
  EXPECT_EQ(decodeTraceEvents(bytes, 0, 0xFFFFFFFFu, "x").error().kind, ErrorKind::Corrupt);
}

TEST(TraceCodec, RefusesOutOfRangeEnumsBoolsAndCounts) {
  std::vector<std::uint8_t> b;
  TraceRecordState s1 = traceChunkStart(0), s2 = traceChunkStart(0);
  encodeTraceEvent(Event{0, 0, 0.0, SearchFinished{FinishReason::Optimal, 1, 0.5, 1.0, true}}, s1, b);
  auto reason = b;
  reason[1] = 9;  // the reason byte follows the tag (the record continues the chunk's start state)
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
  // An edge's second byte: verdict 0..5 in bits 0..2, bits 5..7 zero; coordinates that leave the
  // 32-bit range after the delta.
  std::vector<std::uint8_t> e;
  TraceRecordState s3 = traceChunkStart(0);
  encodeTraceEvent(Event{0, 0, 0.0, EdgeGenerated{0, kNoNode, LatticeState{1, 2, 3, 4}, 5, 0, EdgeVerdict::Kept, 0.0}},
                   s3, e);
  ASSERT_EQ(e[0], 0x03 | 0x10 | 0x20 | 0x40 | 0x80);  // continues; from, cost and mask as the start state's
  for (std::uint8_t v : {std::uint8_t{0x08 | 6}, std::uint8_t{0x08 | 0x20}}) {
    auto edge = e;
    edge[1] = v;
    EXPECT_NE(decodeTraceEvents(edge, 0, 1, "x").error().message.find("edge byte"), std::string::npos) << int(v);
  }
  auto far = e;
  far[2] = 0xFE;  // x delta varint FE FF FF FF 3F = zigzag(2^33 - 1): outside int32
  far.insert(far.begin() + 3, {0xFF, 0xFF, 0xFF, 0x3F});
  EXPECT_NE(decodeTraceEvents(far, 0, 1, "x").error().message.find("toState does not fit"), std::string::npos);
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
