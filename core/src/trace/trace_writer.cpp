// TraceFileSink: header and metadata at creation, one flushed frame per complete chunk, then the
// footer index and the trailer at finish().
#include <cstdio>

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
  std::optional<Error> error;

  ~Impl() {
    if (file) std::fclose(file);
    if (zstd) trace_detail::freeZstdContext(zstd);
  }

  void fail(ErrorKind kind, const std::string& what) {
    if (!error) error = makeError(kind, "trace '" + path.string() + "': " + what);
  }

  bool write(const std::vector<std::uint8_t>& bytes) {
    if (error) return false;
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
  return std::unique_ptr<TraceFileSink>(new TraceFileSink(std::move(impl)));
}

void TraceFileSink::record(const Event& event) {
  Impl& m = *impl_;
  if (m.finished || m.error) return;
  if (m.current.eventCount == 0) {
    m.current.firstSeq = event.seq;
    m.state = TraceRecordState{event.seq, 0};
  }
  encodeTraceEvent(event, m.state, m.chunk);
  ++m.current.eventCount;
  ++m.current.kindCounts[event.payload.index()];
  ++m.recorded;
  if (m.current.eventCount >= m.options.chunkEvents || m.chunk.size() >= m.options.chunkBytes) m.flushChunk();
}

void TraceFileSink::finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  m.finished = true;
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
  if (impl_->error) return *impl_->error;
  return {};
}

std::uint64_t TraceFileSink::eventsRecorded() const { return impl_->recorded; }
std::size_t TraceFileSink::chunksWritten() const { return impl_->index.size(); }

}  // namespace hyposcope
