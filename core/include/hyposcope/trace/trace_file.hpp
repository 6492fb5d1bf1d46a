// The trace file: a versioned, little-endian binary recording of a planning run, written while the
// search runs and read with random access (layout byte by byte in docs/trace_format.md).
//
//   header | metadata frame | event chunk frame ... | footer frame | [bookmarks frame] | trailer
//
// Every frame has a CRC-checked header and a CRC-checked payload (zstd-compressed on request, when
// that makes it smaller). The trailer at the end points at the footer index; a file without a
// valid trailer (the writer was killed) is recovered by scanning frames from the start.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hyposcope/trace/events.hpp"
#include "hyposcope/base/result.hpp"
#include "hyposcope/trace/trace_sink.hpp"

namespace hyposcope {

// Bytes 0..11 (magic and format version) keep this layout in every version, so any reader can
// tell a newer file from a damaged one.
inline constexpr std::array<std::uint8_t, 8> kTraceFileMagic{'H', 'P', 'S', 'T', 'R', 'A', 'C', 'E'};
inline constexpr std::size_t kTraceFrameHeaderSize = 36;
inline constexpr std::size_t kTraceTrailerSize = 24;
inline constexpr std::uint32_t kTraceMaxWriterBytes = 4096;
inline constexpr std::size_t kTraceMaxBookmarkName = 1024;  // bytes; longer names are refused
// No frame payload (raw or stored) may exceed this; checked before any allocation.
inline constexpr std::uint32_t kTraceMaxFramePayload = 64u << 20;
// At most this many events per chunk. Chunks are normally closed by size first (chunkBytes).
inline constexpr std::uint32_t kTraceDefaultChunkEvents = 16384;
// Raw chunks end on multiples of this many bytes in the file: the page cache takes whole aligned
// 128 KiB writes at less than half the cost per page of unaligned ones (docs/trace_format.md,
// "What writing costs"), and a killed writer loses at most one chunk (~10 000 events, a few ms).
inline constexpr std::uint32_t kTraceDefaultChunkBytes = 128u << 10;

enum class TraceFrameType : std::uint8_t { Metadata = 1, Events = 2, Footer = 3, Bookmarks = 4 };
enum class TraceCodec : std::uint8_t { Raw = 0, Zstd = 1 };

struct TraceWriteOptions {
  std::uint32_t chunkEvents = kTraceDefaultChunkEvents;  // a chunk closes at this many events
  // ... or before a record that would take its frame past the next multiple of chunkBytes in the
  // file (raw chunks are then padded with zeros to end there; compressed chunks close before their
  // raw payload passes chunkBytes, unpadded); 0: no size limit.
  std::size_t chunkBytes = kTraceDefaultChunkBytes;
  // Compress chunks with zstd (each stored raw unless zstd is smaller). Off by default: on the
  // planning thread zstd costs more than everything else the writer does, for files a few times
  // smaller (docs/trace_format.md, "Size" and "Measurements behind the code").
  bool compress = false;
  int zstdLevel = 1;
};

struct TraceChunkInfo {
  std::uint64_t offset = 0;      // file offset of the chunk's frame header
  std::uint64_t firstSeq = 0;    // seq of its first event
  std::uint64_t firstIndex = 0;  // index of its first event among all the file's events
  std::uint32_t eventCount = 0;
  TraceCodec codec = TraceCodec::Raw;
  std::uint32_t rawSize = 0;     // payload bytes before compression
  std::uint32_t storedSize = 0;  // payload bytes in the file
  std::array<std::uint32_t, kEventKindCount> kindCounts{};
};

struct TraceBookmark {
  std::string name;
  std::uint64_t eventIndex = 0;
  bool operator==(const TraceBookmark&) const = default;
};

// Writes events to a trace file as they arrive, on the calling thread: record() encodes the event
// into the open chunk; a complete chunk is checksummed and written (one write() call, unbuffered),
// so a killed process leaves every complete chunk readable (chunksWritten() counts them). No
// worker thread (measured: on a machine with no idle core it cost more than it saved).
// record() cannot fail loudly (TraceSink's contract); the first error is kept in status() and
// later events are dropped. The destructor finishes an unfinished file.
class TraceFileSink final : public TraceSink {
 public:
  // Creates (truncates) the file and writes the header and the metadata frame.
  [[nodiscard]] static Result<std::unique_ptr<TraceFileSink>> create(const std::filesystem::path& path,
                                                                     const nlohmann::json& metadata,
                                                                     TraceWriteOptions options = {});
  ~TraceFileSink() override;
  TraceFileSink(const TraceFileSink&) = delete;
  TraceFileSink& operator=(const TraceFileSink&) = delete;

  void record(const Event& event) override;
  // Writes the last chunk, the footer and the trailer, and closes the file. Idempotent.
  void finish() override;
  // finish() and the first error seen, if any.
  [[nodiscard]] Result<void> close();
  [[nodiscard]] Result<void> status() const;

  [[nodiscard]] std::uint64_t eventsRecorded() const;
  [[nodiscard]] std::size_t chunksWritten() const;  // complete chunks on disk

  struct Impl;

 private:
  explicit TraceFileSink(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// A trace file opened for reading. open() validates the header, the metadata and the footer index
// (or scans frames when the footer is missing or unusable); chunk payloads are read, checked and
// decoded on demand. Every error is a value; no input makes the reader read out of bounds.
class TraceFile {
 public:
  [[nodiscard]] static Result<TraceFile> open(const std::filesystem::path& path);
  // The same reader over bytes in memory (tests, fuzzing); `name` appears in error messages.
  [[nodiscard]] static Result<TraceFile> openBytes(std::vector<std::uint8_t> bytes, std::string name = "<memory>");

  TraceFile(TraceFile&&) noexcept;
  TraceFile& operator=(TraceFile&&) noexcept;
  ~TraceFile();

  [[nodiscard]] std::uint32_t formatVersion() const;
  [[nodiscard]] const std::string& writer() const;  // the writer's buildInfoString()
  [[nodiscard]] const nlohmann::json& metadata() const;
  [[nodiscard]] const std::string& name() const;
  [[nodiscard]] std::uint64_t fileSize() const;
  // True when the footer was missing or unusable and the chunks were found by scanning.
  [[nodiscard]] bool recovered() const;
  // "footer missing; recovered N chunks by scanning, last complete event seq S" (empty if not).
  [[nodiscard]] const std::string& recoveryMessage() const;

  [[nodiscard]] std::uint64_t eventCount() const;
  [[nodiscard]] const std::vector<TraceChunkInfo>& chunks() const;
  [[nodiscard]] std::array<std::uint64_t, kEventKindCount> kindCounts() const;
  [[nodiscard]] const std::vector<TraceBookmark>& bookmarks() const;

  // Reads, checks (CRC, sizes, seq) and decodes chunk i; ErrorKind::Corrupt names the offset.
  [[nodiscard]] Result<std::vector<Event>> readChunk(std::size_t i) const;
  // Events with indices in [from, to), clamped to eventCount().
  [[nodiscard]] Result<std::vector<Event>> readEvents(std::uint64_t from, std::uint64_t to) const;
  [[nodiscard]] Result<std::vector<Event>> readAll() const;

  struct State;

 private:
  explicit TraceFile(std::unique_ptr<State> state);
  std::unique_ptr<State> s_;
};

// Appends a bookmark (a named event index) without rewriting the event chunks: a new bookmarks
// frame holding every bookmark and a new trailer go after the old trailer. A bookmark with an
// existing name moves. A recovered file first gets a footer for the chunks that were recovered.
[[nodiscard]] Result<void> appendTraceBookmark(const std::filesystem::path& path, const std::string& name,
                                               std::uint64_t eventIndex);

}  // namespace hyposcope
