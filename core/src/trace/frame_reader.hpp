// Checked reads of frames from a Source, and the file's head (header and metadata frame): what
// TraceFile (a finished or recovered file) and TraceFollower (a file still being written) share.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hyposcope/base/result.hpp"
#include "trace/frame.hpp"
#include "trace/trace_source.hpp"

namespace hyposcope::trace_detail {

struct FrameReader {
  const Source& src;
  const std::string& name;

  // ErrorKind::Corrupt naming the trace and the offset.
  [[nodiscard]] Error corrupt(std::uint64_t offset, const std::string& what) const;
  // The checked frame header at `offset`, whose payload must end at or before `limit`.
  [[nodiscard]] Result<FrameHeader> headerAt(std::uint64_t offset, std::uint64_t limit) const;
  // The frame's payload, CRC-checked and decompressed.
  [[nodiscard]] Result<std::vector<std::uint8_t>> payloadAt(std::uint64_t offset, const FrameHeader& h) const;
};

struct TraceFileHead {
  std::uint32_t version = 0;
  std::string writer;
  nlohmann::json metadata;
  std::uint64_t eventsStart = 0;  // first byte after the metadata frame
};

// Reads and checks the header and the metadata frame. When the source ends before them (a file
// whose writer has not written them yet) the error is returned and `*incomplete` is set.
[[nodiscard]] Result<TraceFileHead> readTraceFileHead(const FrameReader& reader, bool* incomplete = nullptr);

}  // namespace hyposcope::trace_detail
