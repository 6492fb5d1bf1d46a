// What the trace record codecs of every format version share (docs/trace_format.md, "Field types",
// "Time", "Event record, version 1/2"): the field layout of each event kind as version 1 stores it,
// which version 2 keeps for every kind but edge_generated and node_cost_improved, the time codec,
// the error a bad record gives, and the decoder of each version. Defined in event_codec.cpp (the
// shared parts and the entry point that picks a version), event_codec_v1.cpp and
// event_codec_v2.cpp; internal to the core.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "hyposcope/trace/events.hpp"
#include "hyposcope/base/result.hpp"
#include "hyposcope/trace/trace_codec.hpp"
#include "trace/byte_io.hpp"

namespace hyposcope::trace_detail {

// Enum values are stored as one byte and checked on decode against the last valid value.
constexpr std::uint8_t kLastMode = static_cast<std::uint8_t>(Mode::GEGRH);
constexpr std::uint8_t kLastVerdict = static_cast<std::uint8_t>(EdgeVerdict::TargetInvalid);
constexpr std::uint8_t kLastReason = static_cast<std::uint8_t>(FinishReason::Invalid);
constexpr std::uint8_t kLastGoalOutcome = static_cast<std::uint8_t>(GoalOutcome::Evaluate);

// The fields of a record of kind `kind` (< kEventKindCount) in the version 1 layout: every field
// in declaration order, encoded by type.
[[nodiscard]] EventPayload decodeFields(std::size_t kind, ByteReader& r);

// A zigzag x, zigzag y, u8 heading, u8 speed lattice state.
[[nodiscard]] LatticeState decodeState(ByteReader& r);

// Time: varint(zigzag(ns - prevNs) << 1) when double(ns) / 1e9 reproduces the time bit for bit
// (|time| < 1e9 s keeps every term inside 64 bits), else the byte 1 and the raw f64.
constexpr double kMaxNsTime = 1e9;
[[nodiscard]] bool exactNanoseconds(double t, std::int64_t& ns);
[[nodiscard]] double decodeTime(ByteReader& r, std::int64_t& prevNs);

// The Corrupt error of record `i`, which starts at payload offset `start`.
[[nodiscard]] Error recordError(const std::string& where, std::uint32_t i, std::size_t start, const ByteReader& r);

// Exactly `count` records of one version appended to `events`, or the first bad record's error.
// The caller checks what follows the last record.
[[nodiscard]] Result<void> decodeRecordsV1(ByteReader& r, std::uint64_t firstSeq, std::uint32_t count,
                                           const std::string& where, std::vector<Event>& events);
// Versions 2 and 3 (3 adds two fields).
[[nodiscard]] Result<void> decodeRecordsV2(ByteReader& r, std::uint64_t firstSeq, std::uint32_t count,
                                           const std::string& where, std::vector<Event>& events,
                                           std::uint32_t version);

}  // namespace hyposcope::trace_detail
