// TraceFileSink: header and metadata at creation, one frame per complete chunk, then the footer
// index and the trailer at finish(). Everything runs on the calling (planning) thread: each event
// is encoded straight into the open chunk's bytes (about 13 bytes an event, no copy of the Event),
// and a full chunk is checksummed and written with one write() behind its frame header, so it is
// in the OS page cache before record() returns. No worker thread: on a machine with no idle CPU a
// worker's time is taken from the planner all the same (docs/trace_format.md, "What writing
// costs"). bench/bench_planner measures the cost against no sink.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "hyposcope/base/build_info.hpp"
#include "hyposcope/trace/trace_codec.hpp"
#include "hyposcope/trace/trace_file.hpp"
#include "trace/frame.hpp"
#include "trace/record_writer.hpp"

namespace hyposcope {

using trace_detail::FooterEntry;

namespace {

// The open chunk's bytes. In 4 KiB pages a 128 KiB chunk costs 33 first-touch page faults, ~12 us
// each on this project's VMs (0.4 ms a trace, measured); on Linux the buffer is one 2 MiB
// anonymous mapping advised for a transparent huge page, which faults in once (~0.1 ms). Linux
// places such mappings on a 2 MiB boundary (6.7 on); elsewhere, or without THP, the mapping still
// faults only the pages a chunk touches. Plain memory when mmap is unavailable or fails.
class ChunkBuffer {
 public:
  ChunkBuffer() = default;
  ChunkBuffer(const ChunkBuffer&) = delete;
  ChunkBuffer& operator=(const ChunkBuffer&) = delete;
  ~ChunkBuffer() { release(); }

  [[nodiscard]] std::uint8_t* data() const { return data_; }
  [[nodiscard]] std::size_t capacity() const { return capacity_; }

  // Room for at least `n` bytes; the first `keep` bytes are kept.
  void reserve(std::size_t n, std::size_t keep) {
    if (n <= capacity_) return;
    const std::size_t size = std::max(n, std::max(kMapBytes, 2 * capacity_));
    std::uint8_t* fresh = allocate(size);
    if (keep > 0) std::memcpy(fresh, data_, keep);
    release();
    data_ = fresh;
    capacity_ = size;
  }

 private:
  static constexpr std::size_t kMapBytes = std::size_t{2} << 20;

  std::uint8_t* allocate(std::size_t size) {
#if defined(__linux__)
    const std::size_t mapped = (size + kMapBytes - 1) / kMapBytes * kMapBytes;
    void* p = mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p != MAP_FAILED) {
#if defined(MADV_HUGEPAGE)
      (void)madvise(p, mapped, MADV_HUGEPAGE);  // advice only
#endif
      mapped_ = true;
      return static_cast<std::uint8_t*>(p);
    }
#endif
    mapped_ = false;
    return new std::uint8_t[size];
  }

  void release() {
    if (!data_) return;
#if defined(__linux__)
    if (mapped_) {
      (void)munmap(data_, (capacity_ + kMapBytes - 1) / kMapBytes * kMapBytes);
      data_ = nullptr;
      return;
    }
#endif
    delete[] data_;
    data_ = nullptr;
  }

  std::uint8_t* data_ = nullptr;
  std::size_t capacity_ = 0;
  bool mapped_ = false;
};

}  // namespace

struct TraceFileSink::Impl {
  std::filesystem::path path;
  std::FILE* file = nullptr;
  TraceWriteOptions options;
  void* zstd = nullptr;
  std::uint64_t offset = 0;  // bytes written so far
  std::vector<FooterEntry> index;
  // The open chunk: its frame header's place, then its records, bytes[kTraceFrameHeaderSize,
  // used), so the chunk is written with its header in one call.
  ChunkBuffer bytes;
  std::size_t used = kTraceFrameHeaderSize;
  FooterEntry entry;
  // The file offset the open chunk's frame must end at: raw chunks are padded up to it when the
  // next record does not fit, a multiple of options.chunkBytes; compressed chunks close before
  // their raw payload passes chunkBytes and are not padded.
  std::uint64_t limit = ~std::uint64_t{0};
  // What `used` may grow to before the next record takes the slow path (record()): the chunk's end
  // in the file or the buffer's capacity, whichever is nearer; 0 when no chunk is open (the next
  // record starts one) and once finished or failed. One comparison guards all of it.
  std::size_t room = 0;
  std::uint64_t eventsInIndex = 0;  // events of the chunks written
  std::vector<std::uint8_t> packed;  // a compressed chunk (compress = true), header first
  TraceRecordState state;
  bool finished = false;
  bool failed = false;
  std::optional<Error> error;

  ~Impl() {
    if (file) std::fclose(file);
    if (zstd) trace_detail::freeZstdContext(zstd);
  }

  void fail(ErrorKind kind, const std::string& what) {
    if (!error) error = makeError(kind, "trace '" + path.string() + "': " + what);
    failed = true;
    room = 0;
  }

  // The stream is unbuffered, so each call is one write() of whole frames.
  bool write(std::span<const std::uint8_t> data) {
    if (failed) return false;
    if (std::fwrite(data.data(), 1, data.size(), file) != data.size()) {
      fail(ErrorKind::Io, "write failed at offset " + std::to_string(offset));
      return false;
    }
    offset += data.size();
    return true;
  }

  // The open chunk's first record: where its frame must end. A chunk ends at the next multiple
  // of chunkBytes in the file (or the one after, when that is less than a quarter of chunkBytes
  // away), so that, after the first one, every chunk is written as one whole, aligned block.
  void startChunk(std::uint64_t seq) {
    entry.firstSeq = seq;
    state = traceChunkStart(seq);
    limit = ~std::uint64_t{0};
    if (options.chunkBytes == 0) return;
    const std::uint64_t unit = options.chunkBytes;
    if (options.compress) {  // a bound on the raw payload only: compressed frames are not aligned
      limit = offset + unit;
      return;
    }
    limit = (offset / unit + 1) * unit;
    if (limit - offset < unit / 4) limit += unit;
  }

  void updateRoom() {
    room = bytes.capacity();
    if (limit - offset < room) room = static_cast<std::size_t>(limit - offset);
  }

  // record()'s slow path: no chunk open, the chunk's end near, or the buffer full. False when
  // the event must be dropped (finished or failed).
  bool makeRoom(const Event& event, std::size_t bound) {
    if (finished || failed) return false;
    if (entry.eventCount > 0 && offset + used + bound > limit) closeChunk(true);
    if (failed) return false;
    if (entry.eventCount == 0) startChunk(event.seq);
    bytes.reserve(used + bound, used);
    updateRoom();
    // A record larger than a whole chunk goes alone into one that runs past its end.
    if (used + bound > room) room = used + bound;
    return true;
  }

  // Writes the open chunk (if it holds any event) as one frame and starts the next one. With
  // `pad`, a raw payload is padded with zero bytes so that the frame ends exactly at `limit`.
  void closeChunk(bool pad) {
    if (entry.eventCount == 0 || failed) return;
    if (pad && !options.compress && offset + used < limit && limit - offset <= kTraceMaxFramePayload) {
      const auto end = static_cast<std::size_t>(limit - offset);
      bytes.reserve(end, used);
      std::memset(bytes.data() + used, 0, end - used);
      used = end;
    }
    const std::size_t rawSize = used - kTraceFrameHeaderSize;
    if (rawSize > kTraceMaxFramePayload) {
      fail(ErrorKind::TooLarge, "a chunk of " + std::to_string(rawSize) + " bytes exceeds the frame limit");
      return;
    }
    const std::span<const std::uint8_t> raw{bytes.data() + kTraceFrameHeaderSize, rawSize};
    trace_detail::PackedPayload payload{TraceCodec::Raw, raw};
    std::uint8_t* frame = bytes.data();
    if (options.compress) {
      payload = trace_detail::packPayload(raw, true, options.zstdLevel, zstd, packed, kTraceFrameHeaderSize);
      if (payload.codec == TraceCodec::Zstd) frame = packed.data();
    }
    const auto header = trace_detail::encodeFrameHeader(TraceFrameType::Events, payload, rawSize, entry.firstSeq,
                                                        entry.eventCount);
    std::memcpy(frame, header.data(), header.size());
    entry.offset = offset;
    // Header and payload in one write: the chunk reaches the kernel whole before the next one
    // starts, so a killed process leaves every chunk written so far readable.
    if (!write({frame, kTraceFrameHeaderSize + payload.stored.size()})) return;
    index.push_back(entry);
    eventsInIndex += entry.eventCount;
    entry = FooterEntry{};
    used = kTraceFrameHeaderSize;
    limit = ~std::uint64_t{0};
    room = 0;
  }
};

TraceFileSink::TraceFileSink(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

TraceFileSink::~TraceFileSink() { finish(); }

Result<std::unique_ptr<TraceFileSink>> TraceFileSink::create(const std::filesystem::path& path,
                                                             const nlohmann::json& metadata,
                                                             TraceWriteOptions options) {
  if (options.chunkEvents == 0) options.chunkEvents = 1;
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  impl->options = options;
  // An existing regular file is replaced, not truncated in place: on ext4 (auto_da_alloc)
  // truncating a file written moments before makes the kernel start writing it back when it is
  // closed, and the next truncation wait for that I/O (~5 ms measured here, per run of a loop that
  // rewrites one trace). A symbolic link is followed, as fopen does.
  std::error_code ec;
  if (std::filesystem::is_regular_file(std::filesystem::symlink_status(path, ec))) std::filesystem::remove(path, ec);
  impl->file = std::fopen(path.string().c_str(), "wb");
  if (!impl->file) return makeError(ErrorKind::Io, "trace '" + path.string() + "': cannot create the file");
  // Unbuffered: every frame is handed to the kernel in one call as soon as it is complete, with
  // no stdio copy and no stdio buffer to allocate.
  std::setvbuf(impl->file, nullptr, _IONBF, 0);
  if (options.compress) impl->zstd = trace_detail::newZstdContext();
  impl->bytes.reserve(kTraceFrameHeaderSize + options.chunkBytes + kTraceEdgeRecordBound, 0);

  const std::string json = metadata.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  const std::vector<std::uint8_t> raw(json.begin(), json.end());
  if (raw.size() > kTraceMaxFramePayload) {
    return makeError(ErrorKind::TooLarge, "trace '" + path.string() + "': metadata exceeds the frame limit");
  }
  std::vector<std::uint8_t> start = trace_detail::encodeFileHeader(kTraceFormatVersion, buildInfoString());
  const auto frame = trace_detail::encodeFrame(TraceFrameType::Metadata, raw, 0, 0, options.compress,
                                               options.zstdLevel, impl->zstd);
  start.insert(start.end(), frame.begin(), frame.end());
  if (!impl->write(start)) return *impl->error;
  return std::unique_ptr<TraceFileSink>(new TraceFileSink(std::move(impl)));
}

void TraceFileSink::record(const Event& event) {
  Impl& m = *impl_;
  // The two kinds that make ~97% of a search's events are encoded here without a call; every
  // edge has the same bound.
  const auto* edge = std::get_if<EdgeGenerated>(&event.payload);
  const auto* cost = edge ? nullptr : std::get_if<NodeCostImproved>(&event.payload);
  const std::size_t bound = edge   ? kTraceEdgeRecordBound
                            : cost ? trace_detail::costImprovedBound(*cost)
                                   : traceRecordBound(event);
  if (m.used + bound > m.room && !m.makeRoom(event, bound)) return;
  std::uint8_t* const out = m.bytes.data() + m.used;
  std::uint8_t* const end = edge   ? trace_detail::putEdge(out, event, *edge, m.state)
                            : cost ? trace_detail::putCostImproved(out, event, *cost, m.state)
                                   : encodeTraceEventTo(event, m.state, out);
  const std::size_t kind = event.payload.index();
  m.used = static_cast<std::size_t>(end - m.bytes.data());
  ++m.entry.kindCounts[kind];
  if (++m.entry.eventCount >= m.options.chunkEvents) m.closeChunk(false);
}

void TraceFileSink::finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  m.finished = true;
  m.room = 0;
  m.closeChunk(false);  // the last, partial chunk
  const std::uint64_t footerOffset = m.offset;
  const auto footer = trace_detail::encodeFooter(m.index);
  if (footer.size() > kTraceMaxFramePayload) m.fail(ErrorKind::TooLarge, "footer exceeds the frame limit");
  std::vector<std::uint8_t> end = trace_detail::encodeFrame(TraceFrameType::Footer, footer, 0, 0, m.options.compress,
                                                            m.options.zstdLevel, m.zstd);
  const auto trailer = trace_detail::encodeTrailer({footerOffset, 0});
  end.insert(end.end(), trailer.begin(), trailer.end());
  (void)m.write(end);
  if (m.file && std::fclose(m.file) != 0) m.fail(ErrorKind::Io, "close failed");
  m.file = nullptr;
}

Result<void> TraceFileSink::close() {
  finish();
  return status();
}

Result<void> TraceFileSink::status() const {
  if (impl_->error) return *impl_->error;
  return {};
}

std::uint64_t TraceFileSink::eventsRecorded() const { return impl_->eventsInIndex + impl_->entry.eventCount; }
std::size_t TraceFileSink::chunksWritten() const { return impl_->index.size(); }

}  // namespace hyposcope
