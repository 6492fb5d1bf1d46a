// Event records (docs/trace_format.md, "Event record, version 2" and "version 1"): what the
// versions share, and the entry point that picks a version's decoder. The field decoders here are
// the version 1 layout of every kind, which version 2 keeps for every kind but edge_generated and
// node_cost_improved. The version 1 records are in event_codec_v1.cpp (read only), version 2's
// encoder and decoder in event_codec_v2.cpp.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <string>
#include <utility>

#include "hyposcope/trace/trace_codec.hpp"
#include "trace/byte_io.hpp"
#include "trace/event_codec_internal.hpp"

namespace hyposcope::trace_detail {
namespace {

template <class E>
E getEnum(ByteReader& r, std::uint8_t last, const char* field) {
  const std::uint8_t v = r.u8();
  if (v > last) r.fail(std::string(field) + " value " + std::to_string(v) + " is out of range");
  return static_cast<E>(v);
}

// ---- field decoders: one overload per alternative; a missing one fails to compile in decodeFields

void decode(ByteReader& r, SearchStarted& p) {
  p.mode = getEnum<Mode>(r, kLastMode, "mode");
  p.hypotheses = r.varint32("hypotheses");
  p.startNode = r.node("startNode");
  p.start = decodeState(r);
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
  p.toState = decodeState(r);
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

}  // namespace

LatticeState decodeState(ByteReader& r) {
  LatticeState s;
  s.x = r.zigzag32("state.x");
  s.y = r.zigzag32("state.y");
  s.heading = r.u8();
  s.speed = r.u8();
  return s;
}

EventPayload decodeFields(std::size_t kind, ByteReader& r) { return kDecoders[kind](r); }

bool exactNanoseconds(double t, std::int64_t& ns) {
  if (!(std::fabs(t) < kMaxNsTime)) return false;
  ns = std::llround(t * 1e9);
  return std::bit_cast<std::uint64_t>(static_cast<double>(ns) / 1e9) == std::bit_cast<std::uint64_t>(t);
}

double decodeTime(ByteReader& r, std::int64_t& prevNs) {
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

Error recordError(const std::string& where, std::uint32_t i, std::size_t start, const ByteReader& r) {
  return makeError(ErrorKind::Corrupt, where + ": event " + std::to_string(i) + " (record at payload offset " +
                                           std::to_string(start) + "): " + r.error() + " at payload offset " +
                                           std::to_string(r.errorPos()));
}

}  // namespace hyposcope::trace_detail

namespace hyposcope {

using trace_detail::ByteReader;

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
  const Result<void> decoded = version == 1 ? trace_detail::decodeRecordsV1(r, firstSeq, count, where, events)
                                            : trace_detail::decodeRecordsV2(r, firstSeq, count, where, events, version);
  if (!decoded) return decoded.error();
  // Version 2 chunks may end in padding: zero bytes that make the frame end on an alignment
  // boundary of the file.
  if (version >= 2) {
    const auto rest = bytes.subspan(r.pos());
    const auto bad = std::find_if(rest.begin(), rest.end(), [](std::uint8_t b) { return b != 0; });
    if (bad == rest.end()) return events;
    return makeError(ErrorKind::Corrupt, where + ": byte " + std::to_string(*bad) + " after the " +
                                             std::to_string(count) + " events is not padding (payload offset " +
                                             std::to_string(r.pos() + static_cast<std::size_t>(bad - rest.begin())) +
                                             ")");
  }
  if (!r.atEnd()) {
    return makeError(ErrorKind::Corrupt, where + ": " + std::to_string(r.remaining()) +
                                             " bytes left over after " + std::to_string(count) + " events");
  }
  return events;
}

}  // namespace hyposcope
