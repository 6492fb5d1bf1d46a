// Event records (docs/trace_format.md, "Event records"): kind byte, zigzag seq delta, context,
// time, then the kind's fields in declaration order.
#include <array>
#include <bit>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <utility>

#include "hyposcope/trace_codec.hpp"
#include "trace/byte_io.hpp"

namespace hyposcope {
namespace {

using trace_detail::ByteReader;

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

// Little-endian writes through a pointer into space reserved beforehand.
class RecordWriter {
 public:
  explicit RecordWriter(std::uint8_t* p) : p_(p) {}
  [[nodiscard]] std::uint8_t* end() const { return p_; }

  void u8(std::uint8_t v) { *p_++ = v; }
  void boolean(bool v) { *p_++ = v ? 1 : 0; }
  void varint(std::uint64_t v) {
    while (v >= 0x80) {
      *p_++ = static_cast<std::uint8_t>(v | 0x80);
      v >>= 7;
    }
    *p_++ = static_cast<std::uint8_t>(v);
  }
  // 32-bit fields (ids, masks, coordinates). A branch-free form (spread the 7-bit groups, one
  // 8-byte store) measured slower here than this loop: 22 against 13 ns per event.
  void varint32(std::uint32_t v) {
    while (v >= 0x80) {
      *p_++ = static_cast<std::uint8_t>(v | 0x80);
      v >>= 7;
    }
    *p_++ = static_cast<std::uint8_t>(v);
  }
  void zigzag(std::int64_t v) { varint((static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63)); }
  void zigzag32(std::int32_t v) {
    varint32((static_cast<std::uint32_t>(v) << 1) ^ static_cast<std::uint32_t>(v >> 31));
  }
  void node(std::uint32_t id) { varint32(id + 1u); }
  void f32(float v) { little(std::bit_cast<std::uint32_t>(v)); }
  void f64(double v) { little(std::bit_cast<std::uint64_t>(v)); }

 private:
  template <class U>
  void little(U v) {
    if constexpr (std::endian::native == std::endian::little) {
      std::memcpy(p_, &v, sizeof v);
      p_ += sizeof v;
    } else {
      for (std::size_t i = 0; i < sizeof v; ++i) *p_++ = static_cast<std::uint8_t>(v >> (8 * i));
    }
  }
  std::uint8_t* p_;
};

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
constexpr std::size_t bound(const EdgeGenerated&) { return 5 + 5 + kStateBound + 3 + 5 + 1 + 8; }
void encode(RecordWriter& w, const EdgeGenerated& p) {
  w.node(p.from);
  w.node(p.to);
  putState(w, p.toState);
  w.varint32(p.primitive);
  w.varint32(p.validityMask);
  w.u8(static_cast<std::uint8_t>(p.verdict));
  w.f64(p.cost);
}
std::size_t bound(const NodeCostImproved& p) { return 5 + 5 + 8 + 8 + 1 + 10 + 8 * p.perHypothesis.size(); }
void encode(RecordWriter& w, const NodeCostImproved& p) {
  w.node(p.node);
  w.node(p.parent);
  w.f64(p.g);
  w.f64(p.h);
  w.boolean(p.inOpen);
  w.varint(p.perHypothesis.size());
  for (double g : p.perHypothesis) w.f64(g);
}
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

// Time: varint(zigzag(ns - prevNs) << 1) when double(ns) / 1e9 reproduces the time bit for bit
// (|time| < 1e9 s keeps every term inside 64 bits), else the byte 1 and the raw f64.
constexpr double kMaxNsTime = 1e9;

bool exactNanoseconds(double t, std::int64_t& ns) {
  if (!(std::fabs(t) < kMaxNsTime)) return false;
  ns = std::llround(t * 1e9);
  return std::bit_cast<std::uint64_t>(static_cast<double>(ns) / 1e9) == std::bit_cast<std::uint64_t>(t);
}

// Time: varint(zigzag(ns - prevNs) << 1) when double(ns) / 1e9 reproduces the time bit for bit,
// else the byte 1 and the raw f64. Most records repeat the previous record's time (edges take
// their expansion's), which is the byte 0 without any arithmetic.
void putTime(RecordWriter& w, double t, TraceRecordState& state) {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(t);
  if (state.prevTimeExact && bits == state.prevTimeBits) {
    w.u8(0);
    return;
  }
  std::int64_t ns = 0;
  if (exactNanoseconds(t, ns)) {
    const std::int64_t d = ns - state.prevTimeNs;
    w.varint(((static_cast<std::uint64_t>(d) << 1) ^ static_cast<std::uint64_t>(d >> 63)) << 1);
    state.prevTimeNs = ns;
    state.prevTimeBits = bits;
    state.prevTimeExact = true;
  } else {
    w.u8(1);
    w.f64(t);
    state.prevTimeExact = false;
  }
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

}  // namespace

std::size_t encodeTraceEventAt(const Event& event, TraceRecordState& state, std::vector<std::uint8_t>& buffer,
                               std::size_t used) {
  return std::visit(
      [&](const auto& p) {
        const std::size_t need = used + kRecordHeaderBound + bound(p);
        if (buffer.size() < need) buffer.resize(std::max(need, 2 * buffer.size()));
        RecordWriter w(buffer.data() + used);
        w.u8(static_cast<std::uint8_t>(event.payload.index()));
        w.zigzag(static_cast<std::int64_t>(event.seq - state.prevSeq));
        w.varint32(event.context);
        putTime(w, event.time, state);
        encode(w, p);
        state.prevSeq = event.seq;
        return static_cast<std::size_t>(w.end() - buffer.data());
      },
      event.payload);
}

void encodeTraceEvent(const Event& event, TraceRecordState& state, std::vector<std::uint8_t>& out) {
  out.resize(encodeTraceEventAt(event, state, out, out.size()));
}

Result<std::vector<Event>> decodeTraceEvents(std::span<const std::uint8_t> bytes, std::uint64_t firstSeq,
                                             std::uint32_t count, const std::string& where) {
  ByteReader r(bytes);
  // Every record takes at least 4 bytes (kind, seq, context, time), which bounds the reservation.
  if (count > bytes.size() / 4) {
    return makeError(ErrorKind::Corrupt, where + ": " + std::to_string(count) + " events cannot fit in " +
                                             std::to_string(bytes.size()) + " payload bytes");
  }
  std::vector<Event> events;
  events.reserve(count);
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
    if (!r.ok()) {
      return makeError(ErrorKind::Corrupt, where + ": event " + std::to_string(i) + " (record at payload offset " +
                                               std::to_string(start) + "): " + r.error() + " at payload offset " +
                                               std::to_string(r.errorPos()));
    }
    prev = e.seq;
    events.push_back(std::move(e));
  }
  if (!r.atEnd()) {
    return makeError(ErrorKind::Corrupt, where + ": " + std::to_string(r.remaining()) +
                                             " bytes left over after " + std::to_string(count) + " events");
  }
  return events;
}

}  // namespace hyposcope
