// Format versions 2 and 3's event records (docs/trace_format.md, "Event record, version 3" and
// "version 2"); version 3 is written, both are read. Version 3 adds goal_reached's outcome byte
// and node_cost_improved's primitive (left out when it equals the previous edge's). A tag byte (kind and flags); unless the record continues the previous one (next seq, same
// context and time), the seq delta, context and time; then the kind's fields, where edge_generated
// and node_cost_improved leave out what equals the chunk's previous edge (their encoders are inline
// in record_writer.hpp, for the writer's record()), and every other kind's fields are laid out as
// in version 1.
#include <algorithm>
#include <bit>
#include <climits>
#include <cstring>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>

#include "hyposcope/trace/trace_codec.hpp"
#include "trace/byte_io.hpp"
#include "trace/event_codec_internal.hpp"
#include "trace/record_writer.hpp"

namespace hyposcope {
namespace trace_detail {
namespace {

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
constexpr std::size_t bound(const GoalReached&) { return 5 + 8 + 1; }
void encode(RecordWriter& w, const GoalReached& p) {
  w.node(p.node);
  w.f64(p.g);
  w.u8(static_cast<std::uint8_t>(p.outcome));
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

}  // namespace

// A time equal to the last one stored as nanoseconds is the delta 0, the byte 0, without arithmetic.
void putTime(RecordWriter& w, double t, std::uint64_t bits, TraceRecordState& state) {
  if (state.nsExact && bits == state.nsTimeBits) {
    w.u8(0);
    return;
  }
  std::int64_t ns = 0;
  if (exactNanoseconds(t, ns)) {
    const std::int64_t d = ns - state.prevTimeNs;
    w.varint(zigzag64(d) << 1);
    state.prevTimeNs = ns;
    state.nsTimeBits = bits;
    state.nsExact = true;
  } else {
    w.u8(1);
    w.f64(t);
  }
}

Result<void> decodeRecordsV2(ByteReader& r, std::uint64_t firstSeq, std::uint32_t count, const std::string& where,
                             std::vector<Event>& events, std::uint32_t version) {
  const bool v3 = version >= 3;
  TraceRecordState s = traceChunkStart(firstSeq);
  double time = 0.0;
  for (std::uint32_t i = 0; i < count; ++i) {
    const std::size_t start = r.pos();
    const std::uint8_t tag = r.u8();
    const std::uint8_t kind = tag & kKindMask;
    Event e;
    if (r.ok() && kind >= kEventKindCount) r.fail("unknown event kind " + std::to_string(kind));
    const std::uint8_t flags = tag & 0xE0;
    const std::uint8_t costFlags = v3 ? (kCostEdge | kCostOpen | kCostPrimitive) : (kCostEdge | kCostOpen);
    const std::uint8_t allowed = kind == 3 ? (kEdgeFrom | kEdgeCost | kEdgeMask) : kind == 4 ? costFlags : 0;
    if (r.ok() && (flags & ~allowed) != 0) r.fail("tag flags " + std::to_string(flags >> 5) + " not defined for kind " + std::to_string(kind));
    if (tag & kNext) {
      e.seq = s.prevSeq + 1;
      e.context = s.prevContext;
      e.time = time;
    } else {
      e.seq = s.prevSeq + static_cast<std::uint64_t>(r.zigzag());
      e.context = r.varint32("context");
      e.time = decodeTime(r, s.prevTimeNs);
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
      s.edgePrimitive = p.primitive;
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
      if (v3) {
        const std::uint32_t prim = (flags & kCostPrimitive) ? s.edgePrimitive : r.varint32("primitive");
        if (prim > 0xFFFF) r.fail("primitive does not fit 16 bits");
        p.primitive = static_cast<std::uint16_t>(prim);
      }
      p.g = r.f64();
      p.h = r.f64();
      p.inOpen = (flags & kCostOpen) != 0;
      p.perHypothesis.resize(r.count(8, "perHypothesis"));
      for (double& g : p.perHypothesis) g = r.f64();
      e.payload = std::move(p);
    } else if (r.ok() && kind == 5 && v3) {
      GoalReached p;
      p.node = r.node("node");
      p.g = r.f64();
      const std::uint8_t o = r.u8();
      if (r.ok() && o > kLastGoalOutcome) r.fail("outcome value " + std::to_string(o) + " is out of range");
      p.outcome = static_cast<GoalOutcome>(o);
      e.payload = p;
    } else if (r.ok()) {
      e.payload = decodeFields(kind, r);
      if (const auto* x = std::get_if<NodeExpanded>(&e.payload)) s.node = x->node;
    }
    if (!r.ok()) return recordError(where, i, start, r);
    events.push_back(std::move(e));
  }
  return {};
}

}  // namespace trace_detail

using trace_detail::bound;
using trace_detail::kEdgeBound;
using trace_detail::kRecordHeaderBound;
using trace_detail::putCostImproved;
using trace_detail::putEdge;
using trace_detail::putPlain;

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

}  // namespace hyposcope
