// The record encoder's shared parts (docs/trace_format.md, "Event record, version 3"):
// the tag flags, the raw-pointer byte writer, the record header, and the edge_generated and
// node_cost_improved records, inline so that the trace writer's record() encodes the kinds that
// make ~97% of a search's events without a call. Used by event_codec_v2.cpp (every kind) and
// trace_writer.cpp (those two); one implementation.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>

#include "hyposcope/trace/trace_codec.hpp"

namespace hyposcope::trace_detail {

constexpr std::uint8_t kKindMask = 0x0F;
constexpr std::uint8_t kNext = 0x10;  // seq = previous + 1, context and time as the previous record's
// edge_generated
constexpr std::uint8_t kEdgeFrom = 0x20;  // from = state.node
constexpr std::uint8_t kEdgeCost = 0x40;  // cost = the previous edge's, bit for bit
constexpr std::uint8_t kEdgeMask = 0x80;  // validityMask = the previous edge's
// edge_generated's second byte: verdict in bits 0..2, then
constexpr std::uint8_t kEdgeNoTo = 0x08;  // to = kNoNode (not stored)
constexpr std::uint8_t kEdgeWide = 0x10;  // heading and speed a byte each (else 4 bits each in one)
// node_cost_improved
constexpr std::uint8_t kCostEdge = 0x20;  // node = the previous edge's to, parent = state.node
constexpr std::uint8_t kCostOpen = 0x40;  // inOpen
constexpr std::uint8_t kCostPrimitive = 0x80;  // version 3: primitive = the previous edge's (else stored)

constexpr std::uint64_t zigzag64(std::int64_t v) {
  return (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63);
}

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
  // 32-bit fields (ids, masks, coordinates). This loop beat a branch-free form (docs/trace_format.md,
  // "Measurements behind the code").
  void varint32(std::uint32_t v) {
    while (v >= 0x80) {
      *p_++ = static_cast<std::uint8_t>(v | 0x80);
      v >>= 7;
    }
    *p_++ = static_cast<std::uint8_t>(v);
  }
  void zigzag(std::int64_t v) { varint(zigzag64(v)); }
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


// Time (when a record does not continue the previous one): see putHeader. Out of line.
void putTime(RecordWriter& w, double t, std::uint64_t bits, TraceRecordState& state);

// Writes the tag and, unless the record continues the previous one, seq delta, context and time.
inline void putHeader(RecordWriter& w, const Event& event, std::uint8_t kindAndFlags, TraceRecordState& state) {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(event.time);
  if (event.seq == state.prevSeq + 1 && event.context == state.prevContext && bits == state.prevTimeBits) {
    w.u8(kindAndFlags | kNext);
  } else {
    w.u8(kindAndFlags);
    w.zigzag(static_cast<std::int64_t>(event.seq - state.prevSeq));
    w.varint32(event.context);
    putTime(w, event.time, bits, state);
    state.prevContext = event.context;
    state.prevTimeBits = bits;
  }
  state.prevSeq = event.seq;
}

// The dominant record (~88% of a search's events), written without a per-field call: in a search
// it is the record after a node_expanded or another edge of the same expansion, so the header is
// the tag alone and `from` is left out; the verdict-dependent parts (`to`, the cost) are written
// unconditionally and kept or not by the advance, which does not mispredict. Inline: the writer's
// record() calls it directly (two calls deep it cost measurably more: docs/trace_format.md).
inline std::uint8_t* putEdge(std::uint8_t* out, const Event& event, const EdgeGenerated& p,
                             TraceRecordState& state) {
  const std::uint64_t cost = std::bit_cast<std::uint64_t>(p.cost);
  const bool sameFrom = p.from == state.node;
  const bool sameCost = cost == state.edgeCost;
  const bool sameMask = p.validityMask == state.edgeMask;
  const bool noTo = p.to == kNoNode;
  const bool wide = p.toState.heading > 15 || p.toState.speed > 15;
  RecordWriter w(out);
  putHeader(w, event,
            static_cast<std::uint8_t>(3 | (sameFrom ? kEdgeFrom : 0) | (sameCost ? kEdgeCost : 0) |
                                      (sameMask ? kEdgeMask : 0)),
            state);
  w.u8(static_cast<std::uint8_t>(static_cast<std::uint8_t>(p.verdict) | (noTo ? kEdgeNoTo : 0) |
                                 (wide ? kEdgeWide : 0)));
  if (!sameFrom) w.node(p.from);
  std::uint8_t* toAt = w.end();
  w.node(p.to);
  w = RecordWriter(noTo ? toAt : w.end());
  w.zigzag(static_cast<std::int64_t>(p.toState.x) - state.edgeX);
  w.zigzag(static_cast<std::int64_t>(p.toState.y) - state.edgeY);
  if (wide) {
    w.u8(p.toState.heading);
    w.u8(p.toState.speed);
  } else {
    w.u8(static_cast<std::uint8_t>(p.toState.heading | p.toState.speed << 4));
  }
  w.varint32(p.primitive);
  if (!sameMask) w.varint32(p.validityMask);
  std::uint8_t* end = w.end();
  std::memcpy(end, &cost, 8);
  end += sameCost ? 0 : 8;
  state.node = p.from;
  state.edgeTo = p.to;
  state.edgeX = p.toState.x;
  state.edgeY = p.toState.y;
  state.edgeMask = p.validityMask;
  state.edgeCost = cost;
  state.edgePrimitive = p.primitive;
  return end;
}

// node_cost_improved (~9% of a search's events, the record after its kept edge), inline too.
inline std::uint8_t* putCostImproved(std::uint8_t* out, const Event& event, const NodeCostImproved& p,
                              TraceRecordState& state) {
  const bool fromEdge = p.node == state.edgeTo && p.parent == state.node;
  const bool samePrimitive = p.primitive == state.edgePrimitive;
  RecordWriter w(out);
  putHeader(w, event,
            static_cast<std::uint8_t>(4 | (fromEdge ? kCostEdge : 0) | (p.inOpen ? kCostOpen : 0) |
                                      (samePrimitive ? kCostPrimitive : 0)),
            state);
  if (!fromEdge) {
    w.node(p.node);
    w.node(p.parent);
  }
  if (!samePrimitive) w.varint32(p.primitive);
  w.f64(p.g);
  w.f64(p.h);
  w.varint(p.perHypothesis.size());
  for (double g : p.perHypothesis) w.f64(g);
  return w.end();
}

inline std::size_t costImprovedBound(const NodeCostImproved& p) {
  return 1 + 10 + 5 + 10 + 5 + 5 + 3 + 8 + 8 + 10 + 8 * p.perHypothesis.size();
}

}  // namespace hyposcope::trace_detail
