// Event records (docs/trace_format.md, "Event records"): kind byte, zigzag seq delta, context,
// time, then the kind's fields in declaration order.
#include "hyposcope/overloaded.hpp"
#include <array>
#include <bit>
#include <cmath>
#include <string>
#include <utility>

#include "hyposcope/trace_codec.hpp"
#include "trace/byte_io.hpp"

namespace hyposcope {
namespace {

using trace_detail::ByteReader;
using trace_detail::ByteWriter;

// Enum values are stored as one byte and checked on decode against the last valid value.
constexpr std::uint8_t kLastMode = static_cast<std::uint8_t>(Mode::GEGRH);
constexpr std::uint8_t kLastVerdict = static_cast<std::uint8_t>(EdgeVerdict::TargetInvalid);
constexpr std::uint8_t kLastReason = static_cast<std::uint8_t>(FinishReason::Invalid);

void putState(ByteWriter& w, const LatticeState& s) {
  w.zigzag(s.x);
  w.zigzag(s.y);
  w.u8(s.heading);
  w.u8(s.speed);
}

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

// ---- encoders: one lambda per alternative, no catch-all -----------------------------------------

void encodePayload(ByteWriter& w, const EventPayload& payload) {
  std::visit(
      Overloaded{
          [&](const SearchStarted& p) {
            w.u8(static_cast<std::uint8_t>(p.mode));
            w.varint(p.hypotheses);
            w.node(p.startNode);
            putState(w, p.start);
            w.f64(p.epsilon);
            w.f64(p.timeLimit);
          },
          [&](const IterationStarted& p) {
            w.varint(p.iteration);
            w.f64(p.epsilon);
          },
          [&](const NodeExpanded& p) {
            w.node(p.node);
            w.f64(p.g);
            w.f64(p.h);
          },
          [&](const EdgeGenerated& p) {
            w.node(p.from);
            w.node(p.to);
            putState(w, p.toState);
            w.varint(p.primitive);
            w.varint(p.validityMask);
            w.u8(static_cast<std::uint8_t>(p.verdict));
            w.f64(p.cost);
          },
          [&](const NodeCostImproved& p) {
            w.node(p.node);
            w.node(p.parent);
            w.f64(p.g);
            w.f64(p.h);
            w.boolean(p.inOpen);
            w.varint(p.perHypothesis.size());
            for (double g : p.perHypothesis) w.f64(g);
          },
          [&](const GoalReached& p) {
            w.node(p.node);
            w.f64(p.g);
          },
          [&](const DivergenceFound& p) {
            w.node(p.goalNode);
            w.varint(p.hypothesis);
            w.node(p.divergenceNode);
          },
          [&](const RerouteStarted& p) {
            w.varint(p.rerouteContext);
            w.varint(p.hypothesis);
            w.node(p.from);
            w.node(p.target);
            w.zigzag(p.maxExpansions);
            w.f64(p.timeBudget);
          },
          [&](const RerouteFinished& p) {
            w.varint(p.rerouteContext);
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
          },
          [&](const GoalEdgeCostUpdated& p) {
            w.node(p.goalNode);
            w.varint(p.perHypothesisCost.size());
            for (double c : p.perHypothesisCost) w.f64(c);
            w.f64(p.cost);
            w.node(p.candidate);
          },
          [&](const GraphRevised& p) {
            w.node(p.goalNode);
            w.node(p.divergenceNode);
            w.node(p.newParent);
            w.varint(p.removed.size());
            for (NodeId n : p.removed) w.node(n);
          },
          [&](const SolutionImproved& p) {
            w.f64(p.cost);
            w.f64(p.primaryDuration);
            w.f64(p.epsilon);
            w.varint(p.path.size());
            for (NodeId n : p.path) w.node(n);
          },
          [&](const SearchFinished& p) {
            w.u8(static_cast<std::uint8_t>(p.reason));
            w.varint(p.expansions);
            w.f64(p.planningTime);
            w.f64(p.epsilon);
            w.boolean(p.solved);
          },
      },
      payload);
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

void putTime(ByteWriter& w, double t, std::int64_t& prevNs) {
  std::int64_t ns = 0;
  if (exactNanoseconds(t, ns)) {
    const std::int64_t d = ns - prevNs;
    w.varint(((static_cast<std::uint64_t>(d) << 1) ^ static_cast<std::uint64_t>(d >> 63)) << 1);
    prevNs = ns;
  } else {
    w.u8(1);
    w.f64(t);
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

void encodeTraceEvent(const Event& event, TraceRecordState& state, std::vector<std::uint8_t>& out) {
  ByteWriter w(out);
  w.u8(static_cast<std::uint8_t>(event.payload.index()));
  w.zigzag(static_cast<std::int64_t>(event.seq - state.prevSeq));
  w.varint(event.context);
  putTime(w, event.time, state.prevTimeNs);
  encodePayload(w, event.payload);
  state.prevSeq = event.seq;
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
