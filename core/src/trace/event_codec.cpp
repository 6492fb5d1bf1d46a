// Event records (docs/trace_format.md, "Event records"). Version 2 (written): a tag byte (kind and
// flags); unless the record continues the previous one (next seq, same context and time), the seq
// delta, context and time; then the kind's fields, where edge_generated and node_cost_improved
// leave out what equals the chunk's previous edge. Version 1 (still read): kind byte, zigzag seq
// delta, context, time, then every field in declaration order.
#include <array>
#include <bit>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <utility>

#include "hyposcope/trace_codec.hpp"
#include "trace/byte_io.hpp"
#include "trace/record_writer.hpp"

namespace hyposcope {
namespace {

using trace_detail::ByteReader;
using trace_detail::kCostEdge;
using trace_detail::kCostOpen;
using trace_detail::kEdgeCost;
using trace_detail::kEdgeFrom;
using trace_detail::kEdgeMask;
using trace_detail::kEdgeNoTo;
using trace_detail::kEdgeWide;
using trace_detail::kKindMask;
using trace_detail::kNext;
using trace_detail::putCostImproved;
using trace_detail::putEdge;
using trace_detail::putHeader;
using trace_detail::RecordWriter;

// Enum values are stored as one byte and checked on decode against the last valid value.
constexpr std::uint8_t kLastMode = static_cast<std::uint8_t>(Mode::GEGRH);
constexpr std::uint8_t kLastVerdict = static_cast<std::uint8_t>(EdgeVerdict::TargetInvalid);
constexpr std::uint8_t kLastReason = static_cast<std::uint8_t>(FinishReason::Invalid);

LatticeState getState(ByteReader& r) {
  LatticeState s;
  s.x = r.zigzag32("state.x");
  s.y = r.zigzag32("state.y");
  s.heading = r.u8();
  s.speed = r.u8();
  return s;
}

template <class E>
E getEnum(ByteReader& r, std::uint8_t last, const char* field) {
  const std::uint8_t v = r.u8();
  if (v > last) r.fail(std::string(field) + " value " + std::to_string(v) + " is out of range");
  return static_cast<E>(v);
}

// ---- encoders: one overload per alternative, no catch-all -------------------------------------
//
// The planner's thread encodes every event when a trace is recorded, so this path is written for
// speed: the record's worst-case size is reserved once, then bytes go through a raw pointer (no
// per-byte capacity check). The bytes are exactly those of the layout in docs/trace_format.md.

// Worst-case bytes: varint64 10, varint32 / node / zigzag32 5, lattice state 12.
constexpr std::size_t kRecordHeaderBound = 1 + 10 + 5 + 10;  // kind, seq delta, context, time
constexpr std::size_t kStateBound = 12;

void putState(RecordWriter& w, const LatticeState& s) {
  w.zigzag32(s.x);
  w.zigzag32(s.y);
  w.u8(s.heading);
  w.u8(s.speed);
}

constexpr std::size_t bound(const SearchStarted&) { return 1 + 5 + 5 + kStateBound + 8 + 8; }
void encode(RecordWriter& w, const SearchStarted& p) {
  w.u8(static_cast<std::uint8_t>(p.mode));
  w.varint32(p.hypotheses);
  w.node(p.startNode);
  putState(w, p.start);
  w.f64(p.epsilon);
  w.f64(p.timeLimit);
}
constexpr std::size_t bound(const IterationStarted&) { return 5 + 8; }
void encode(RecordWriter& w, const IterationStarted& p) {
  w.varint32(p.iteration);
  w.f64(p.epsilon);
}
constexpr std::size_t bound(const NodeExpanded&) { return 5 + 8 + 8; }
void encode(RecordWriter& w, const NodeExpanded& p) {
  w.node(p.node);
  w.f64(p.g);
  w.f64(p.h);
}
std::size_t bound(const NodeCostImproved& p) { return trace_detail::costImprovedBound(p) - kRecordHeaderBound; }
constexpr std::size_t bound(const GoalReached&) { return 5 + 8; }
void encode(RecordWriter& w, const GoalReached& p) {
  w.node(p.node);
  w.f64(p.g);
}
constexpr std::size_t bound(const DivergenceFound&) { return 5 + 5 + 5; }
void encode(RecordWriter& w, const DivergenceFound& p) {
  w.node(p.goalNode);
  w.varint32(p.hypothesis);
  w.node(p.divergenceNode);
}
constexpr std::size_t bound(const RerouteStarted&) { return 5 + 5 + 5 + 5 + 10 + 8; }
void encode(RecordWriter& w, const RerouteStarted& p) {
  w.varint32(p.rerouteContext);
  w.varint32(p.hypothesis);
  w.node(p.from);
  w.node(p.target);
  w.zigzag(p.maxExpansions);
  w.f64(p.timeBudget);
}
std::size_t bound(const RerouteFinished& p) { return 5 + 1 + 8 + 10 + 10 + 16 * p.trajectory.size(); }
void encode(RecordWriter& w, const RerouteFinished& p) {
  w.varint32(p.rerouteContext);
  w.boolean(p.success);
  w.f64(p.cost);
  w.varint(p.expansions);
  w.varint(p.trajectory.size());
  for (const auto& t : p.trajectory) {
    w.f32(t.x);
    w.f32(t.y);
    w.f32(t.heading);
    w.f32(t.speed);
  }
}
std::size_t bound(const GoalEdgeCostUpdated& p) { return 5 + 10 + 8 * p.perHypothesisCost.size() + 8 + 5; }
void encode(RecordWriter& w, const GoalEdgeCostUpdated& p) {
  w.node(p.goalNode);
  w.varint(p.perHypothesisCost.size());
  for (double c : p.perHypothesisCost) w.f64(c);
  w.f64(p.cost);
  w.node(p.candidate);
}
std::size_t bound(const GraphRevised& p) { return 5 + 5 + 5 + 10 + 5 * p.removed.size(); }
void encode(RecordWriter& w, const GraphRevised& p) {
  w.node(p.goalNode);
  w.node(p.divergenceNode);
  w.node(p.newParent);
  w.varint(p.removed.size());
  for (NodeId n : p.removed) w.node(n);
}
std::size_t bound(const SolutionImproved& p) { return 8 + 8 + 8 + 10 + 5 * p.path.size(); }
void encode(RecordWriter& w, const SolutionImproved& p) {
  w.f64(p.cost);
  w.f64(p.primaryDuration);
  w.f64(p.epsilon);
  w.varint(p.path.size());
  for (NodeId n : p.path) w.node(n);
}
constexpr std::size_t bound(const SearchFinished&) { return 1 + 10 + 8 + 8 + 1; }
void encode(RecordWriter& w, const SearchFinished& p) {
  w.u8(static_cast<std::uint8_t>(p.reason));
  w.varint(p.expansions);
  w.f64(p.planningTime);
  w.f64(p.epsilon);
  w.boolean(p.solved);
}

// ---- decoders: one overload per alternative; a missing one fails to compile in decodeKind -------

void decode(ByteReader& r, SearchStarted& p) {
  p.mode = getEnum<Mode>(r, kLastMode, "mode");
  p.hypotheses = r.varint32("hypotheses");
  p.startNode = r.node("startNode");
  p.start = getState(r);
  p.epsilon = r.f64();
  p.timeLimit = r.f64();
}
void decode(ByteReader& r, IterationStarted& p) {
  p.iteration = r.varint32("iteration");
  p.epsilon = r.f64();
}
void decode(ByteReader& r, NodeExpanded& p) {
  p.node = r.node("node");
  p.g = r.f64();
  p.h = r.f64();
}
void decode(ByteReader& r, EdgeGenerated& p) {
  p.from = r.node("from");
  p.to = r.node("to");
  p.toState = getState(r);
  const std::uint64_t prim = r.varint();
  if (prim > 0xFFFF) r.fail("primitive does not fit 16 bits");
  p.primitive = static_cast<std::uint16_t>(prim);
  p.validityMask = r.varint32("validityMask");
  p.verdict = getEnum<EdgeVerdict>(r, kLastVerdict, "verdict");
  p.cost = r.f64();
}
void decode(ByteReader& r, NodeCostImproved& p) {
  p.node = r.node("node");
  p.parent = r.node("parent");
  p.g = r.f64();
  p.h = r.f64();
  p.inOpen = r.boolean();
  p.perHypothesis.resize(r.count(8, "perHypothesis"));
  for (double& g : p.perHypothesis) g = r.f64();
}
void decode(ByteReader& r, GoalReached& p) {
  p.node = r.node("node");
  p.g = r.f64();
}
void decode(ByteReader& r, DivergenceFound& p) {
  p.goalNode = r.node("goalNode");
  p.hypothesis = r.varint32("hypothesis");
  p.divergenceNode = r.node("divergenceNode");
}
void decode(ByteReader& r, RerouteStarted& p) {
  p.rerouteContext = r.varint32("rerouteContext");
  p.hypothesis = r.varint32("hypothesis");
  p.from = r.node("from");
  p.target = r.node("target");
  p.maxExpansions = r.zigzag();
  p.timeBudget = r.f64();
}
void decode(ByteReader& r, RerouteFinished& p) {
  p.rerouteContext = r.varint32("rerouteContext");
  p.success = r.boolean();
  p.cost = r.f64();
  p.expansions = r.varint();
  const std::size_t n = r.count(16, "trajectory");
  p.trajectory.resize(n);
  for (auto& t : p.trajectory) {
    t.x = r.f32();
    t.y = r.f32();
    t.heading = r.f32();
    t.speed = r.f32();
  }
}
void decode(ByteReader& r, GoalEdgeCostUpdated& p) {
  p.goalNode = r.node("goalNode");
  const std::size_t n = r.count(8, "perHypothesisCost");
  p.perHypothesisCost.resize(n);
  for (double& c : p.perHypothesisCost) c = r.f64();
  p.cost = r.f64();
  p.candidate = r.node("candidate");
}
void decode(ByteReader& r, GraphRevised& p) {
  p.goalNode = r.node("goalNode");
  p.divergenceNode = r.node("divergenceNode");
  p.newParent = r.node("newParent");
  const std::size_t n = r.count(1, "removed");
  p.removed.resize(n);
  for (NodeId& id : p.removed) id = r.node("removed[]");
}
void decode(ByteReader& r, SolutionImproved& p) {
  p.cost = r.f64();
  p.primaryDuration = r.f64();
  p.epsilon = r.f64();
  const std::size_t n = r.count(1, "path");
  p.path.resize(n);
  for (NodeId& id : p.path) id = r.node("path[]");
}
void decode(ByteReader& r, SearchFinished& p) {
  p.reason = getEnum<FinishReason>(r, kLastReason, "reason");
  p.expansions = r.varint();
  p.planningTime = r.f64();
  p.epsilon = r.f64();
  p.solved = r.boolean();
}


// ---- version 2: the record header and the short forms ------------------------------------------

// Time: varint(zigzag(ns - prevNs) << 1) when double(ns) / 1e9 reproduces the time bit for bit
// (|time| < 1e9 s keeps every term inside 64 bits), else the byte 1 and the raw f64.
constexpr double kMaxNsTime = 1e9;

bool exactNanoseconds(double t, std::int64_t& ns) {
  if (!(std::fabs(t) < kMaxNsTime)) return false;
  ns = std::llround(t * 1e9);
  return std::bit_cast<std::uint64_t>(static_cast<double>(ns) / 1e9) == std::bit_cast<std::uint64_t>(t);
}

double getTime(ByteReader& r, std::int64_t& prevNs) {
  const std::uint64_t v = r.varint();
  if (v == 1) return r.f64();
  if (v & 1) {
    r.fail("bad time tag");
    return 0.0;
  }
  const std::uint64_t z = v >> 1;
  const auto d = static_cast<std::int64_t>((z >> 1) ^ (~(z & 1) + 1));
  const std::int64_t ns = static_cast<std::int64_t>(static_cast<std::uint64_t>(prevNs) + static_cast<std::uint64_t>(d));
  if (ns <= -1'000'000'000'000'000'000 || ns >= 1'000'000'000'000'000'000) {
    r.fail("time out of range");
    return 0.0;
  }
  prevNs = ns;
  return static_cast<double>(ns) / 1e9;
}

// Every other kind: the header, then its fields as in version 1.
template <class P>
std::uint8_t* putPlain(std::uint8_t* out, const Event& event, const P& p, TraceRecordState& state) {
  RecordWriter w(out);
  putHeader(w, event, static_cast<std::uint8_t>(event.payload.index()), state);
  encode(w, p);
  if constexpr (std::is_same_v<P, NodeExpanded>) state.node = p.node;
  return w.end();
}

// Bytes an edge record can take at most: header, edge byte, from, to, x, y, heading and speed,
// primitive, mask, cost.
constexpr std::size_t kEdgeBound = kRecordHeaderBound + 1 + 5 + 5 + 10 + 10 + 2 + 5 + 5 + 8;
static_assert(kEdgeBound == kTraceEdgeRecordBound);

// ---- decoding ------------------------------------------------------------------------------------

template <std::size_t I>
EventPayload decodeAlternative(ByteReader& r) {
  std::variant_alternative_t<I, EventPayload> p;
  decode(r, p);
  return EventPayload{std::in_place_index<I>, std::move(p)};
}

using Decoder = EventPayload (*)(ByteReader&);
template <std::size_t... I>
constexpr std::array<Decoder, sizeof...(I)> makeDecoders(std::index_sequence<I...>) {
  return {&decodeAlternative<I>...};
}
constexpr auto kDecoders = makeDecoders(std::make_index_sequence<kEventKindCount>{});

Error recordError(const std::string& where, std::uint32_t i, std::size_t start, const ByteReader& r) {
  return makeError(ErrorKind::Corrupt, where + ": event " + std::to_string(i) + " (record at payload offset " +
                                           std::to_string(start) + "): " + r.error() + " at payload offset " +
                                           std::to_string(r.errorPos()));
}

// Version 1: every record is kind, seq delta, context, time, fields.
Result<std::vector<Event>> decodeV1(ByteReader& r, std::uint64_t firstSeq, std::uint32_t count, const std::string& where,
                                    std::vector<Event>& events) {
  std::uint64_t prev = firstSeq;
  std::int64_t prevNs = 0;
  for (std::uint32_t i = 0; i < count; ++i) {
    const std::size_t start = r.pos();
    const std::uint8_t kind = r.u8();
    Event e;
    if (r.ok() && kind >= kEventKindCount) r.fail("unknown event kind " + std::to_string(kind));
    e.seq = prev + static_cast<std::uint64_t>(r.zigzag());
    e.context = r.varint32("context");
    e.time = getTime(r, prevNs);
    if (r.ok()) e.payload = kDecoders[kind](r);
    if (!r.ok()) return recordError(where, i, start, r);
    prev = e.seq;
    events.push_back(std::move(e));
  }
  return std::move(events);
}

LatticeState getStateDelta(ByteReader& r, const TraceRecordState& s, bool wide) {
  LatticeState out;
  const std::int64_t x = static_cast<std::int64_t>(s.edgeX) + r.zigzag();
  const std::int64_t y = static_cast<std::int64_t>(s.edgeY) + r.zigzag();
  if (x < INT32_MIN || x > INT32_MAX || y < INT32_MIN || y > INT32_MAX) r.fail("toState does not fit 32 bits");
  out.x = static_cast<std::int32_t>(x);
  out.y = static_cast<std::int32_t>(y);
  if (wide) {
    out.heading = r.u8();
    out.speed = r.u8();
  } else {
    const std::uint8_t hs = r.u8();
    out.heading = hs & 0x0F;
    out.speed = hs >> 4;
  }
  return out;
}

Result<std::vector<Event>> decodeV2(ByteReader& r, std::uint64_t firstSeq, std::uint32_t count, const std::string& where,
                                    std::vector<Event>& events) {
  TraceRecordState s = traceChunkStart(firstSeq);
  double time = 0.0;
  for (std::uint32_t i = 0; i < count; ++i) {
    const std::size_t start = r.pos();
    const std::uint8_t tag = r.u8();
    const std::uint8_t kind = tag & kKindMask;
    Event e;
    if (r.ok() && kind >= kEventKindCount) r.fail("unknown event kind " + std::to_string(kind));
    const std::uint8_t flags = tag & 0xE0;
    const std::uint8_t allowed = kind == 3 ? (kEdgeFrom | kEdgeCost | kEdgeMask) : kind == 4 ? (kCostEdge | kCostOpen) : 0;
    if (r.ok() && (flags & ~allowed) != 0) r.fail("tag flags " + std::to_string(flags >> 5) + " not defined for kind " + std::to_string(kind));
    if (tag & kNext) {
      e.seq = s.prevSeq + 1;
      e.context = s.prevContext;
      e.time = time;
    } else {
      e.seq = s.prevSeq + static_cast<std::uint64_t>(r.zigzag());
      e.context = r.varint32("context");
      e.time = getTime(r, s.prevTimeNs);
      s.prevContext = e.context;
      time = e.time;
    }
    s.prevSeq = e.seq;
    if (r.ok() && kind == 3) {
      EdgeGenerated p;
      const std::uint8_t b = r.u8();
      if (r.ok() && ((b & 0x07) > kLastVerdict || (b & 0xE0) != 0)) r.fail("edge byte " + std::to_string(b) + " is out of range");
      p.verdict = static_cast<EdgeVerdict>(b & 0x07);
      p.from = (flags & kEdgeFrom) ? s.node : r.node("from");
      p.to = (b & kEdgeNoTo) ? kNoNode : r.node("to");
      p.toState = getStateDelta(r, s, (b & kEdgeWide) != 0);
      const std::uint64_t prim = r.varint();
      if (prim > 0xFFFF) r.fail("primitive does not fit 16 bits");
      p.primitive = static_cast<std::uint16_t>(prim);
      p.validityMask = (flags & kEdgeMask) ? s.edgeMask : r.varint32("validityMask");
      p.cost = (flags & kEdgeCost) ? std::bit_cast<double>(s.edgeCost) : r.f64();
      s.node = p.from;
      s.edgeTo = p.to;
      s.edgeX = p.toState.x;
      s.edgeY = p.toState.y;
      s.edgeMask = p.validityMask;
      s.edgeCost = std::bit_cast<std::uint64_t>(p.cost);
      e.payload = p;
    } else if (r.ok() && kind == 4) {
      NodeCostImproved p;
      if (flags & kCostEdge) {
        p.node = s.edgeTo;
        p.parent = s.node;
      } else {
        p.node = r.node("node");
        p.parent = r.node("parent");
      }
      p.g = r.f64();
      p.h = r.f64();
      p.inOpen = (flags & kCostOpen) != 0;
      p.perHypothesis.resize(r.count(8, "perHypothesis"));
      for (double& g : p.perHypothesis) g = r.f64();
      e.payload = std::move(p);
    } else if (r.ok()) {
      e.payload = kDecoders[kind](r);
      if (const auto* x = std::get_if<NodeExpanded>(&e.payload)) s.node = x->node;
    }
    if (!r.ok()) return recordError(where, i, start, r);
    events.push_back(std::move(e));
  }
  return std::move(events);
}

}  // namespace

// A time equal to the last one stored as nanoseconds is the delta 0, the byte 0, without arithmetic.
void trace_detail::putTime(RecordWriter& w, double t, std::uint64_t bits, TraceRecordState& state) {
  if (state.nsExact && bits == state.nsTimeBits) {
    w.u8(0);
    return;
  }
  std::int64_t ns = 0;
  if (exactNanoseconds(t, ns)) {
    const std::int64_t d = ns - state.prevTimeNs;
    w.varint(trace_detail::zigzag64(d) << 1);
    state.prevTimeNs = ns;
    state.nsTimeBits = bits;
    state.nsExact = true;
  } else {
    w.u8(1);
    w.f64(t);
  }
}


TraceRecordState traceChunkStart(std::uint64_t firstSeq) {
  TraceRecordState s;
  s.prevSeq = firstSeq - 1;
  return s;
}

std::size_t traceRecordBound(const Event& event) {
  if (event.payload.index() == 3) return kEdgeBound;
  return std::visit(
      [](const auto& p) {
        using P = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<P, EdgeGenerated>) {
          return kEdgeBound;
        } else {
          return kRecordHeaderBound + bound(p);
        }
      },
      event.payload);
}

std::uint8_t* encodeTraceEventTo(const Event& event, TraceRecordState& state, std::uint8_t* out) {
  if (const auto* edge = std::get_if<EdgeGenerated>(&event.payload)) return putEdge(out, event, *edge, state);
  return std::visit(
      [&](const auto& p) {
        using P = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<P, EdgeGenerated>) {
          return putEdge(out, event, p, state);
        } else if constexpr (std::is_same_v<P, NodeCostImproved>) {
          return putCostImproved(out, event, p, state);
        } else {
          return putPlain(out, event, p, state);
        }
      },
      event.payload);
}

std::size_t encodeTraceEventAt(const Event& event, TraceRecordState& state, std::vector<std::uint8_t>& buffer,
                               std::size_t used) {
  const std::size_t need = used + traceRecordBound(event);
  if (buffer.size() < need) buffer.resize(std::max(need, 2 * buffer.size()));
  return static_cast<std::size_t>(encodeTraceEventTo(event, state, buffer.data() + used) - buffer.data());
}

void encodeTraceEvent(const Event& event, TraceRecordState& state, std::vector<std::uint8_t>& out) {
  out.resize(encodeTraceEventAt(event, state, out, out.size()));
}

Result<std::vector<Event>> decodeTraceEvents(std::span<const std::uint8_t> bytes, std::uint64_t firstSeq,
                                             std::uint32_t count, const std::string& where, std::uint32_t version) {
  if (version < kTraceOldestReadVersion || version > kTraceFormatVersion) {
    return makeError(ErrorKind::Version, where + ": no decoder for format version " + std::to_string(version));
  }
  ByteReader r(bytes);
  // Every record takes at least 1 byte (a version 2 tag; version 1 needs 4), which bounds the
  // reservation.
  if (count > bytes.size()) {
    return makeError(ErrorKind::Corrupt, where + ": " + std::to_string(count) + " events cannot fit in " +
                                             std::to_string(bytes.size()) + " payload bytes");
  }
  std::vector<Event> events;
  events.reserve(count);
  auto decoded = version == 1 ? decodeV1(r, firstSeq, count, where, events) : decodeV2(r, firstSeq, count, where, events);
  if (!decoded) return decoded;
  // Version 2 chunks may end in padding: zero bytes that make the frame end on an alignment
  // boundary of the file.
  if (version >= 2) {
    const auto rest = bytes.subspan(r.pos());
    const auto bad = std::find_if(rest.begin(), rest.end(), [](std::uint8_t b) { return b != 0; });
    if (bad == rest.end()) return decoded;
    return makeError(ErrorKind::Corrupt, where + ": byte " + std::to_string(*bad) + " after the " +
                                             std::to_string(count) + " events is not padding (payload offset " +
                                             std::to_string(r.pos() + static_cast<std::size_t>(bad - rest.begin())) +
                                             ")");
  }
  if (!r.atEnd()) {
    return makeError(ErrorKind::Corrupt, where + ": " + std::to_string(r.remaining()) +
                                             " bytes left over after " + std::to_string(count) + " events");
  }
  return decoded;
}

}  // namespace hyposcope
