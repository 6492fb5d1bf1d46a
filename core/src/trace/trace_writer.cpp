// TraceFileSink: header and metadata at creation, one flushed frame per complete chunk, then the
// footer index and the trailer at finish(). Encoding, compression and writing run on a worker
// thread: record() only copies the event into a batch, so the planner pays about what the
// in-memory recorder costs (bench/bench_planner measures both against no sink).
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

struct TraceFileSink::Impl {
  std::filesystem::path path;
  std::FILE* file = nullptr;
  TraceWriteOptions options;
  void* zstd = nullptr;
  std::uint64_t offset = 0;  // bytes written so far
  std::vector<FooterEntry> index;
  // The open chunk.
  std::vector<std::uint8_t> chunk;
  FooterEntry current;
  TraceRecordState state;
  std::uint64_t recorded = 0;
  bool finished = false;
  std::optional<Error> error;  // guarded by errorMutex once the worker runs
  mutable std::mutex errorMutex;
  std::atomic<bool> failed{false};
  std::atomic<std::size_t> chunks{0};
  // Hand-off to the worker: full batches of events, in order.
  std::vector<Event> pending;
  std::deque<std::vector<Event>> queue;
  std::mutex queueMutex;
  std::condition_variable queueReady;
  bool stopping = false;
  std::thread worker;

  ~Impl() {
    if (worker.joinable()) {
      {
        std::lock_guard lock(queueMutex);
        stopping = true;
      }
      queueReady.notify_one();
      worker.join();
    }
    if (file) std::fclose(file);
    if (zstd) trace_detail::freeZstdContext(zstd);
  }

  void fail(ErrorKind kind, const std::string& what) {
    std::lock_guard lock(errorMutex);
    if (!error) error = makeError(kind, "trace '" + path.string() + "': " + what);
    failed = true;
  }

  // The worker's side: encode one event into the open chunk, writing the chunk when it is full.
  void consume(const Event& event) {
    if (current.eventCount == 0) {
      current.firstSeq = event.seq;
      state = TraceRecordState{event.seq, 0};
    }
    encodeTraceEvent(event, state, chunk);
    ++current.eventCount;
    ++current.kindCounts[event.payload.index()];
    if (current.eventCount >= options.chunkEvents || chunk.size() >= options.chunkBytes) flushChunk();
  }

  void run() {
    for (;;) {
      std::vector<Event> batch;
      {
        std::unique_lock lock(queueMutex);
        queueReady.wait(lock, [&] { return stopping || !queue.empty(); });
        if (queue.empty()) return;  // stopping, and everything handed over is written
        batch = std::move(queue.front());
        queue.pop_front();
      }
      for (const Event& e : batch) {
        if (failed) break;
        consume(e);
      }
    }
  }

  void handOff() {
    if (pending.empty()) return;
    {
      std::lock_guard lock(queueMutex);
      queue.push_back(std::move(pending));
    }
    queueReady.notify_one();
    pending = {};
    pending.reserve(options.chunkEvents);
  }

  bool write(const std::vector<std::uint8_t>& bytes) {
    if (failed) return false;
    if (std::fwrite(bytes.data(), 1, bytes.size(), file) != bytes.size() || std::fflush(file) != 0) {
      fail(ErrorKind::Io, "write failed at offset " + std::to_string(offset));
      return false;
    }
    offset += bytes.size();
    return true;
  }

  void flushChunk() {
    if (current.eventCount == 0) return;
    if (chunk.size() > kTraceMaxFramePayload) {
      fail(ErrorKind::TooLarge, "a chunk of " + std::to_string(chunk.size()) + " bytes exceeds the frame limit");
      return;
    }
    current.offset = offset;
    auto frame = trace_detail::encodeFrame(TraceFrameType::Events, chunk, current.firstSeq, current.eventCount,
                                           options.compress, options.zstdLevel, zstd);
    if (!write(frame)) return;
    index.push_back(current);
    chunks = index.size();
    current = FooterEntry{};
    chunk.clear();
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
  impl->chunk.reserve(std::min<std::size_t>(options.chunkBytes, std::size_t{options.chunkEvents} * 40) + 1024);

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
  impl->pending.reserve(options.chunkEvents);
  Impl* self = impl.get();
  impl->worker = std::thread([self] { self->run(); });
  return std::unique_ptr<TraceFileSink>(new TraceFileSink(std::move(impl)));
}

void TraceFileSink::record(const Event& event) {
  Impl& m = *impl_;
  if (m.finished || m.failed) return;
  m.pending.push_back(event);
  ++m.recorded;
  // A full chunk's worth goes to the worker, which writes and flushes it.
  if (m.pending.size() >= m.options.chunkEvents) m.handOff();
}

void TraceFileSink::finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  m.finished = true;
  m.handOff();
  if (m.worker.joinable()) {
    {
      std::lock_guard lock(m.queueMutex);
      m.stopping = true;
    }
    m.queueReady.notify_one();
    m.worker.join();
  }
  m.flushChunk();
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
