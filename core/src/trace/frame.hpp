// Frames, the file header, the footer index, bookmarks and the trailer: the byte layouts of
// docs/trace_format.md, shared by the writer, the reader and appendTraceBookmark.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "hyposcope/base/result.hpp"
#include "hyposcope/trace/trace_file.hpp"

namespace hyposcope::trace_detail {

inline constexpr std::uint8_t kFrameMagic[4] = {'H', 'P', 'S', 'F'};
inline constexpr std::uint8_t kTrailerMagic[4] = {'H', 'P', 'S', 'E'};
// Magic (8), version (4), writer length (4); then the writer and a CRC32.
inline constexpr std::size_t kHeaderFixedSize = 16;

struct FrameHeader {
  TraceFrameType type = TraceFrameType::Events;
  TraceCodec codec = TraceCodec::Raw;
  std::uint32_t rawSize = 0;
  std::uint32_t storedSize = 0;
  std::uint64_t firstSeq = 0;
  std::uint32_t eventCount = 0;
  std::uint32_t payloadCrc = 0;
};

struct Trailer {
  std::uint64_t footerOffset = 0;
  std::uint64_t bookmarksOffset = 0;  // 0: none
};

struct FooterEntry {
  std::uint64_t offset = 0;
  std::uint64_t firstSeq = 0;
  std::uint32_t eventCount = 0;
  std::array<std::uint32_t, kEventKindCount> kindCounts{};
};

[[nodiscard]] std::vector<std::uint8_t> encodeFileHeader(std::uint32_t version, const std::string& writer);

// A complete frame (header + stored payload). With `compress`, the payload is stored zstd-compressed
// if that is smaller. `zstdContext` may be null (a temporary context is used).
[[nodiscard]] std::vector<std::uint8_t> encodeFrame(TraceFrameType type, std::span<const std::uint8_t> raw,
                                                    std::uint64_t firstSeq, std::uint32_t eventCount,
                                                    bool compress, int level, void* zstdContext);
// The same frame in two parts, for the writer's hot path: the payload as stored (zstd into
// `scratch` from byte `offset` on when that is smaller, else `raw` itself, uncopied) and the
// 36-byte header for it (the writer keeps `offset` bytes in front for that header).
struct PackedPayload {
  TraceCodec codec = TraceCodec::Raw;
  std::span<const std::uint8_t> stored;
};
[[nodiscard]] PackedPayload packPayload(std::span<const std::uint8_t> raw, bool compress, int level,
                                        void* zstdContext, std::vector<std::uint8_t>& scratch,
                                        std::size_t offset = 0);
[[nodiscard]] std::array<std::uint8_t, kTraceFrameHeaderSize> encodeFrameHeader(TraceFrameType type,
                                                                                const PackedPayload& payload,
                                                                                std::size_t rawSize,
                                                                                std::uint64_t firstSeq,
                                                                                std::uint32_t eventCount);
// Parses and checks a 36-byte frame header (magic, header CRC, known type and codec, size limits).
// The error message says what is wrong, without an offset (the caller adds it).
[[nodiscard]] Result<FrameHeader> parseFrameHeader(std::span<const std::uint8_t> bytes);
// Checks the stored payload's CRC and returns the raw payload (decompressed when zstd).
[[nodiscard]] Result<std::vector<std::uint8_t>> unpackPayload(const FrameHeader& h,
                                                              std::span<const std::uint8_t> stored);

[[nodiscard]] std::vector<std::uint8_t> encodeTrailer(const Trailer& t);
// False when the bytes are not a valid trailer (magic, CRC).
[[nodiscard]] bool parseTrailer(std::span<const std::uint8_t> bytes, Trailer& out);

[[nodiscard]] std::vector<std::uint8_t> encodeFooter(const std::vector<FooterEntry>& entries);
[[nodiscard]] Result<std::vector<FooterEntry>> decodeFooter(std::span<const std::uint8_t> raw);

[[nodiscard]] std::vector<std::uint8_t> encodeBookmarks(const std::vector<TraceBookmark>& marks);
[[nodiscard]] Result<std::vector<TraceBookmark>> decodeBookmarks(std::span<const std::uint8_t> raw);

// traceCrc32Update by the portable table-driven path only, and whether traceCrc32Update uses
// carry-less multiplication on this CPU (tests hold the two paths to each other).
[[nodiscard]] std::uint32_t crc32ByTables(std::uint32_t crc, std::span<const std::uint8_t> bytes);
[[nodiscard]] bool crc32UsesClmul();

// Opaque zstd compression context owned by the writer.
[[nodiscard]] void* newZstdContext();
void freeZstdContext(void* ctx);

}  // namespace hyposcope::trace_detail
