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

#include "hyposcope/events.hpp"
#include "hyposcope/result.hpp"

namespace hyposcope {

// The encoder names every event kind; this pins the count so a new kind is a deliberate change
// (new kind -> new codec branch -> kTraceFormatVersion bump).
inline constexpr std::size_t kTraceCodecKindCount = 13;
static_assert(kEventKindCount == kTraceCodecKindCount,
              "a new event kind needs a codec branch and a kTraceFormatVersion bump");

// What a record is encoded relative to: the previous record of the same chunk. A chunk starts from
// {its first seq, 0}, so every chunk decodes on its own.
struct TraceRecordState {
  std::uint64_t prevSeq = 0;
  std::int64_t prevTimeNs = 0;
  // The previous record's time when it was stored as nanoseconds, so a repeated time (every edge
  // of an expansion shares one) is written without arithmetic. Set only by the encoder.
  std::uint64_t prevTimeBits = 0;
  bool prevTimeExact = false;
};

// Appends the record of `event` to `out` and advances `state`.
void encodeTraceEvent(const Event& event, TraceRecordState& state, std::vector<std::uint8_t>& out);

// The same record written at buffer[used..]: `buffer` is working space whose size() is its
// capacity, grown (resized) when the record's worst case does not fit. Returns the new count of
// used bytes. This is the writer's hot path: no per-byte capacity check, no shrinking.
[[nodiscard]] std::size_t encodeTraceEventAt(const Event& event, TraceRecordState& state,
                                             std::vector<std::uint8_t>& buffer, std::size_t used);

// Decodes exactly `count` records that must fill `bytes` exactly. On failure returns
// ErrorKind::Corrupt whose message names `where` (e.g. "chunk at offset 1234") and the offset
// of the bad record inside the payload. Never reads outside `bytes`; allocations are bounded by
// bytes.size().
[[nodiscard]] Result<std::vector<Event>> decodeTraceEvents(std::span<const std::uint8_t> bytes,
                                                           std::uint64_t firstSeq, std::uint32_t count,
                                                           const std::string& where);

// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, init and final xor 0xFFFFFFFF), our own
// table-driven implementation; crc32("123456789") == 0xCBF43926.
[[nodiscard]] std::uint32_t traceCrc32(std::span<const std::uint8_t> bytes);
[[nodiscard]] std::uint32_t traceCrc32Update(std::uint32_t crc, std::span<const std::uint8_t> bytes);

}  // namespace hyposcope
