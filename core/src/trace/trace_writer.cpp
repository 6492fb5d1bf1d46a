// TraceFileSink: header and metadata at creation, one flushed frame per complete chunk, then the
// footer index and the trailer at finish(). The planning thread encodes each event straight into
// the open chunk's bytes (about 23 bytes an event, no copy of the Event); a full chunk goes to a
// worker thread, which compresses, checksums, writes and flushes it and hands the buffer back for
// reuse, so after the first few chunks recording allocates nothing (bench/bench_planner measures
// the cost against no sink).
#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <mutex>
#include <thread>

#include "hyposcope/build_info.hpp"
#include "hyposcope/trace_codec.hpp"
#include "hyposcope/trace_file.hpp"
#include "trace/frame.hpp"

namespace hyposcope {

using trace_detail::FooterEntry;

namespace {

// One chunk's encoded records on their way to the worker. `bytes.size()` is working space; the
// records are bytes[0, used).
struct ChunkJob {
  std::vector<std::uint8_t> bytes;
  std::size_t used = 0;
  FooterEntry entry;
};

}  // namespace

struct TraceFileSink::Impl {
  std::filesystem::path path;
  std::FILE* file = nullptr;
  TraceWriteOptions options;
  void* zstd = nullptr;
  std::uint64_t offset = 0;  // bytes written so far (the worker's, once it runs)
  std::vector<FooterEntry> index;
  std::vector<std::uint8_t> frame;  // the worker's compression buffer, reused
  // The open chunk, filled by record() on the planning thread.
  ChunkJob open;
  TraceRecordState state;
  std::uint64_t recorded = 0;
  bool finished = false;
  std::optional<Error> error;  // guarded by errorMutex once the worker runs
  mutable std::mutex errorMutex;
  std::atomic<bool> failed{false};
  std::atomic<std::size_t> chunks{0};
  // Hand-off to the worker: complete chunks in order, and emptied buffers coming back.
  std::deque<ChunkJob> queue;
  std::vector<std::vector<std::uint8_t>> spare;
  std::mutex queueMutex;
  std::condition_variable queueReady;
  bool stopping = false;
  std::thread worker;

  ~Impl() {
    stopWorker();
    if (file) std::fclose(file);
    if (zstd) trace_detail::freeZstdContext(zstd);
  }

  void stopWorker() {
    if (!worker.joinable()) return;
    {
      std::lock_guard lock(queueMutex);
      stopping = true;
    }
    queueReady.notify_one();
    worker.join();
  }

  void fail(ErrorKind kind, const std::string& what) {
    std::lock_guard lock(errorMutex);
    if (!error) error = makeError(kind, "trace '" + path.string() + "': " + what);
    failed = true;
  }

  [[nodiscard]] std::size_t initialChunkBytes() const {
    return std::min<std::size_t>(options.chunkBytes, std::size_t{options.chunkEvents} * 32) + 1024;
  }

  // The planning thread's side: pass the open chunk to the worker and start the next one in a
  // buffer the worker has finished with. One wake-up per chunk (~4096 events).
  void handOff() {
    if (open.entry.eventCount == 0) return;
    std::vector<std::uint8_t> next;
    {
      std::lock_guard lock(queueMutex);
      queue.push_back(std::move(open));
      if (!spare.empty()) {
        next = std::move(spare.back());
        spare.pop_back();
      }
    }
    queueReady.notify_one();
    if (next.empty()) next.resize(initialChunkBytes());
    open = ChunkJob{std::move(next), 0, FooterEntry{}};
  }

  // The worker: takes every chunk queued so far, writes them in order, returns their buffers.
  void run() {
    std::deque<ChunkJob> batch;
    for (;;) {
      {
        std::unique_lock lock(queueMutex);
        for (auto& job : batch) spare.push_back(std::move(job.bytes));
        batch.clear();
        queueReady.wait(lock, [&] { return stopping || !queue.empty(); });
        if (queue.empty()) return;  // stopping, and everything handed over is written
        batch.swap(queue);
      }
      for (auto& job : batch) writeChunk(job);
    }
  }

  bool write(std::span<const std::uint8_t> bytes, bool flush = true) {
    if (failed) return false;
    if (std::fwrite(bytes.data(), 1, bytes.size(), file) != bytes.size() || (flush && std::fflush(file) != 0)) {
      fail(ErrorKind::Io, "write failed at offset " + std::to_string(offset));
      return false;
    }
    offset += bytes.size();
    return true;
  }

  void writeChunk(ChunkJob& job) {
    if (failed || job.entry.eventCount == 0) return;
    if (job.used > kTraceMaxFramePayload) {
      fail(ErrorKind::TooLarge, "a chunk of " + std::to_string(job.used) + " bytes exceeds the frame limit");
      return;
    }
    job.entry.offset = offset;
    const std::span<const std::uint8_t> raw{job.bytes.data(), job.used};
    const trace_detail::PackedPayload packed = trace_detail::packPayload(raw, options.compress, options.zstdLevel,
                                                                          zstd, frame);
    const auto header = trace_detail::encodeFrameHeader(TraceFrameType::Events, packed, raw.size(),
                                                        job.entry.firstSeq, job.entry.eventCount);
    // Header and payload, then one flush: the chunk reaches the kernel whole or not at all
    // before the next one starts, so a killed process leaves every chunk written so far readable.
    if (!write(header, false) || !write(packed.stored)) return;
    index.push_back(job.entry);
    chunks = index.size();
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
  impl->file = std::fopen(path.string().c_str(), "wb");
  if (!impl->file) return makeError(ErrorKind::Io, "trace '" + path.string() + "': cannot create the file");
  if (options.compress) impl->zstd = trace_detail::newZstdContext();
  impl->open.bytes.resize(impl->initialChunkBytes());

  const std::string json = metadata.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  const std::vector<std::uint8_t> raw(json.begin(), json.end());
  if (raw.size() > kTraceMaxFramePayload) {
    return makeError(ErrorKind::TooLarge, "trace '" + path.string() + "': metadata exceeds the frame limit");
  }
  if (!impl->write(trace_detail::encodeFileHeader(kTraceFormatVersion, buildInfoString())) ||
      !impl->write(trace_detail::encodeFrame(TraceFrameType::Metadata, raw, 0, 0, options.compress,
                                             options.zstdLevel, impl->zstd))) {
    return *impl->error;
  }
  Impl* self = impl.get();
  impl->worker = std::thread([self] { self->run(); });
  return std::unique_ptr<TraceFileSink>(new TraceFileSink(std::move(impl)));
}

void TraceFileSink::record(const Event& event) {
  Impl& m = *impl_;
  if (m.finished || m.failed) return;
  FooterEntry& entry = m.open.entry;
  if (entry.eventCount == 0) {
    entry.firstSeq = event.seq;
    m.state = TraceRecordState{event.seq, 0};
  }
  m.open.used = encodeTraceEventAt(event, m.state, m.open.bytes, m.open.used);
  ++entry.eventCount;
  ++entry.kindCounts[event.payload.index()];
  ++m.recorded;
  // A complete chunk goes to the worker, which writes and flushes it.
  if (entry.eventCount >= m.options.chunkEvents || m.open.used >= m.options.chunkBytes) m.handOff();
}

void TraceFileSink::finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  m.finished = true;
  m.handOff();  // the last, partial chunk
  m.stopWorker();
  const std::uint64_t footerOffset = m.offset;
  auto footer = trace_detail::encodeFooter(m.index);
  if (footer.size() > kTraceMaxFramePayload) m.fail(ErrorKind::TooLarge, "footer exceeds the frame limit");
  if (m.write(trace_detail::encodeFrame(TraceFrameType::Footer, footer, 0, 0, m.options.compress,
                                        m.options.zstdLevel, m.zstd))) {
    (void)m.write(trace_detail::encodeTrailer({footerOffset, 0}));
  }
  if (m.file && std::fclose(m.file) != 0) m.fail(ErrorKind::Io, "close failed");
  m.file = nullptr;
}

Result<void> TraceFileSink::close() {
  finish();
  return status();
}

Result<void> TraceFileSink::status() const {
  std::lock_guard lock(impl_->errorMutex);
  if (impl_->error) return *impl_->error;
  return {};
}

std::uint64_t TraceFileSink::eventsRecorded() const { return impl_->recorded; }
std::size_t TraceFileSink::chunksWritten() const { return impl_->chunks; }

}  // namespace hyposcope
