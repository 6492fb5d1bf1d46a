// The binary encoding of one event, shared by the trace file writer and reader (docs/trace_format.md,
// "Event records"). Unsigned integers are LEB128 varints, signed ones zigzag varints, node ids are
// stored as varint(id + 1) so kNoNode costs one byte, doubles and floats are fixed little-endian
// IEEE-754 bit patterns (NaN and infinities round-trip bit for bit), enums and bools are one byte
// and checked against their range on decode. The event time, which the planner derives from a
// nanosecond clock, is stored as a nanosecond delta when that reproduces the double exactly, and as
// the raw double otherwise: lossless either way.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "hyposcope/trace/events.hpp"
#include "hyposcope/base/result.hpp"

namespace hyposcope {

// The encoder names every event kind; this pins the count so a new kind is a deliberate change
// (new kind -> new codec branch -> kTraceFormatVersion bump).
inline constexpr std::size_t kTraceCodecKindCount = 13;
static_assert(kEventKindCount == kTraceCodecKindCount,
              "a new event kind needs a codec branch and a kTraceFormatVersion bump");

// What a record is encoded relative to: the chunk's previous records (docs/trace_format.md, "Chunk
// state"). A chunk starts from traceChunkStart(its first seq), so every chunk decodes on its own;
// the decoder keeps the same state.
struct TraceRecordState {
  std::uint64_t prevSeq = 0;        // the previous record's seq
  ContextId prevContext = 0;        // ... its context
  std::uint64_t prevTimeBits = 0;   // ... its time, as f64 bits
  std::int64_t prevTimeNs = 0;      // the last time stored as nanoseconds (the delta's base)
  // Encoder only: the bits of that last nanosecond time, so a repeated time is written without
  // arithmetic. False in a state made by hand, which then never takes the shortcut.
  std::uint64_t nsTimeBits = 0;
  bool nsExact = false;
  NodeId node = 0;                  // the last node_expanded's node or edge_generated's from
  NodeId edgeTo = 0;                // the last edge_generated's to, toState.x/y, mask and cost bits
  std::int32_t edgeX = 0;
  std::int32_t edgeY = 0;
  std::uint32_t edgeMask = 0;
  std::uint64_t edgeCost = 0;
  std::uint16_t edgePrimitive = 0;  // version 3: the last edge_generated's primitive
};

// The state a chunk whose first record has seq `firstSeq` starts from.
[[nodiscard]] TraceRecordState traceChunkStart(std::uint64_t firstSeq);

// Appends the record of `event` to `out` and advances `state`.
void encodeTraceEvent(const Event& event, TraceRecordState& state, std::vector<std::uint8_t>& out);

// The same record written at buffer[used..]: `buffer` is working space whose size() is its
// capacity, grown (resized) when the record's worst case does not fit. Returns the new count of
// used bytes. This is the writer's hot path: no per-byte capacity check, no shrinking.
[[nodiscard]] std::size_t encodeTraceEventAt(const Event& event, TraceRecordState& state,
                                             std::vector<std::uint8_t>& buffer, std::size_t used);

// The most bytes the record of `event` can take (what encodeTraceEventAt makes room for); the
// same constant for every edge_generated.
[[nodiscard]] std::size_t traceRecordBound(const Event& event);
inline constexpr std::size_t kTraceEdgeRecordBound = 1 + 10 + 5 + 10 + 1 + 5 + 5 + 10 + 10 + 2 + 5 + 5 + 8;

// The writer's hot path: writes the record at `out`, which must have traceRecordBound(event)
// bytes of room, and returns the end of the record.
[[nodiscard]] std::uint8_t* encodeTraceEventTo(const Event& event, TraceRecordState& state, std::uint8_t* out);

// Decodes exactly `count` records of format `version` (1, 2 or 3) that must fill `bytes` exactly
// (versions 2 and 3: up to zero padding at the end). Records of versions 1 and 2 lack fields that
// version 3 has; they decode with defaults, which TraceUpgrader (trace_upgrade.hpp) fills in.
// On failure returns ErrorKind::Corrupt whose message names `where` (e.g. "chunk at offset 1234")
// and the offset of the bad record inside the payload. Never reads outside `bytes`; allocations are bounded by
// bytes.size().
[[nodiscard]] Result<std::vector<Event>> decodeTraceEvents(std::span<const std::uint8_t> bytes,
                                                           std::uint64_t firstSeq, std::uint32_t count,
                                                           const std::string& where,
                                                           std::uint32_t version = kTraceFormatVersion);

// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, init and final xor 0xFFFFFFFF), our own
// implementation (carry-less multiplication where the CPU has it, else tables);
// crc32("123456789") == 0xCBF43926.
[[nodiscard]] std::uint32_t traceCrc32(std::span<const std::uint8_t> bytes);
[[nodiscard]] std::uint32_t traceCrc32Update(std::uint32_t crc, std::span<const std::uint8_t> bytes);

}  // namespace hyposcope
