// TraceFile: header and metadata checks, the footer index when the trailer is valid, frame
// scanning when it is not, and checked on-demand chunk reads.

#include <algorithm>
#include <cstring>
#include <optional>

#include "hyposcope/trace/trace_codec.hpp"
#include "hyposcope/trace/trace_file.hpp"
#include "trace/byte_io.hpp"
#include "trace/frame.hpp"
#include "trace/frame_reader.hpp"
#include "trace/trace_source.hpp"

namespace hyposcope {

using trace_detail::FrameHeader;
using trace_detail::Source;

struct TraceFile::State {
  std::unique_ptr<Source> src;
  std::string name;
  std::uint32_t version = 0;
  std::string writer;
  nlohmann::json metadata;
  std::uint64_t eventsStart = 0;  // first byte after the metadata frame
  std::vector<TraceChunkInfo> chunks;
  std::vector<TraceBookmark> bookmarks;
  std::uint64_t eventCount = 0;
  bool recovered = false;
  std::string recoveryMessage;

  [[nodiscard]] trace_detail::FrameReader reader() const { return {*src, name}; }
  Error corrupt(std::uint64_t offset, const std::string& what) const { return reader().corrupt(offset, what); }
  Result<FrameHeader> frameHeaderAt(std::uint64_t offset, std::uint64_t limit) const {
    return reader().headerAt(offset, limit);
  }
  Result<std::vector<std::uint8_t>> payloadAt(std::uint64_t offset, const FrameHeader& h) const {
    return reader().payloadAt(offset, h);
  }

  Result<std::vector<Event>> decodeChunk(std::uint64_t offset, const FrameHeader& h) const {
    auto raw = payloadAt(offset, h);
    if (!raw) return raw.error();
    return decodeTraceEvents(*raw, h.firstSeq, h.eventCount,
                             "trace '" + name + "': chunk at offset " + std::to_string(offset), version);
  }

  Result<void> readHeader();
  Result<void> readFooter(std::uint64_t end, std::string& why);
  void scan();
  static Result<TraceFile> open(std::unique_ptr<Source> src, std::string name);
};

Result<void> TraceFile::State::readHeader() {
  auto head = trace_detail::readTraceFileHead(reader());
  if (!head) return head.error();
  version = head->version;
  writer = std::move(head->writer);
  metadata = std::move(head->metadata);
  eventsStart = head->eventsStart;
  return {};
}

// Uses the trailer and the footer index; on failure says why in `why` and returns false.
Result<void> TraceFile::State::readFooter(std::uint64_t end, std::string& why) {
  std::uint8_t tb[kTraceTrailerSize];
  trace_detail::Trailer t;
  if (end < eventsStart + kTraceTrailerSize || !src->read(end - kTraceTrailerSize, tb, sizeof tb) ||
      !trace_detail::parseTrailer(tb, t)) {
    why = "footer missing";
    return makeError(ErrorKind::Corrupt, why);
  }
  const std::uint64_t trailerAt = end - kTraceTrailerSize;
  auto fail = [&](const std::string& what) {
    why = "footer unusable (" + what + ")";
    return makeError(ErrorKind::Corrupt, why);
  };
  if (t.footerOffset < eventsStart || t.footerOffset >= trailerAt) return fail("footer offset out of range");
  auto fh = frameHeaderAt(t.footerOffset, trailerAt);
  if (!fh || fh->type != TraceFrameType::Footer) return fail(fh ? "no footer frame at its offset" : fh.error().message);
  auto raw = payloadAt(t.footerOffset, *fh);
  if (!raw) return fail(raw.error().message);
  auto entries = trace_detail::decodeFooter(*raw);
  if (!entries) return fail(entries.error().message);

  std::vector<TraceChunkInfo> list;
  list.reserve(entries->size());
  std::uint64_t next = eventsStart, index = 0;
  for (const auto& e : *entries) {
    if (e.offset < next || e.eventCount == 0) return fail("chunk offsets not increasing");
    auto h = frameHeaderAt(e.offset, t.footerOffset);
    if (!h) return fail(h.error().message);
    if (h->type != TraceFrameType::Events || h->firstSeq != e.firstSeq || h->eventCount != e.eventCount) {
      return fail("chunk at offset " + std::to_string(e.offset) + " does not match its index entry");
    }
    list.push_back({e.offset, e.firstSeq, index, e.eventCount, h->codec, h->rawSize, h->storedSize, e.kindCounts});
    index += e.eventCount;
    next = e.offset + kTraceFrameHeaderSize + h->storedSize;
  }
  std::vector<TraceBookmark> marks;
  if (t.bookmarksOffset != 0) {
    if (t.bookmarksOffset < t.footerOffset) return fail("bookmarks offset out of range");
    auto bh = frameHeaderAt(t.bookmarksOffset, trailerAt);
    if (!bh || bh->type != TraceFrameType::Bookmarks) return fail("no bookmarks frame at its offset");
    auto braw = payloadAt(t.bookmarksOffset, *bh);
    if (!braw) return fail(braw.error().message);
    auto decoded = trace_detail::decodeBookmarks(*braw);
    if (!decoded) return fail(decoded.error().message);
    marks = std::move(*decoded);
  }
  chunks = std::move(list);
  bookmarks = std::move(marks);
  eventCount = index;
  return {};
}

// Walks frames from the first chunk and keeps every complete, CRC-valid, decodable chunk.
void TraceFile::State::scan() {
  const std::uint64_t size = src->size();
  std::uint64_t pos = eventsStart, index = 0;
  std::optional<std::uint64_t> lastSeq;
  std::string stop;
  while (pos < size) {
    std::uint8_t tb[kTraceTrailerSize];
    trace_detail::Trailer t;
    if (size - pos >= kTraceTrailerSize && src->read(pos, tb, sizeof tb) && trace_detail::parseTrailer(tb, t)) {
      pos += kTraceTrailerSize;  // an old trailer left behind by appendTraceBookmark
      continue;
    }
    auto h = frameHeaderAt(pos, size);
    if (!h) {
      stop = h.error().message;
      break;
    }
    if (h->type == TraceFrameType::Events) {
      auto events = decodeChunk(pos, *h);
      if (!events) {
        stop = events.error().message;
        break;
      }
      TraceChunkInfo c{pos, h->firstSeq, index, h->eventCount, h->codec, h->rawSize, h->storedSize, {}};
      for (const Event& e : *events) ++c.kindCounts[e.payload.index()];
      chunks.push_back(c);
      index += h->eventCount;
      if (!events->empty()) lastSeq = events->back().seq;
    } else if (h->type == TraceFrameType::Bookmarks) {
      auto raw = payloadAt(pos, *h);
      auto marks = raw ? trace_detail::decodeBookmarks(*raw) : Result<std::vector<TraceBookmark>>(raw.error());
      if (!marks) {
        stop = marks.error().message;
        break;
      }
      bookmarks = std::move(*marks);
    } else if (h->type == TraceFrameType::Footer) {
      auto raw = payloadAt(pos, *h);
      if (!raw) {
        stop = raw.error().message;
        break;
      }
    } else {
      stop = corrupt(pos, "a second metadata frame").message;
      break;
    }
    pos += kTraceFrameHeaderSize + h->storedSize;
  }
  eventCount = index;
  recovered = true;
  const std::string last = lastSeq ? std::to_string(*lastSeq) : "none";
  recoveryMessage += "; recovered " + std::to_string(chunks.size()) + " chunks (" + std::to_string(index) +
                     " events) by scanning, last complete event seq " + last;
  if (!stop.empty()) recoveryMessage += "; scan stopped: " + stop;
}

TraceFile::TraceFile(std::unique_ptr<State> state) : s_(std::move(state)) {}
TraceFile::TraceFile(TraceFile&&) noexcept = default;
TraceFile& TraceFile::operator=(TraceFile&&) noexcept = default;
TraceFile::~TraceFile() = default;

Result<TraceFile> TraceFile::State::open(std::unique_ptr<Source> src, std::string name) {
  auto s = std::make_unique<TraceFile::State>();
  s->src = std::move(src);
  s->name = std::move(name);
  if (auto h = s->readHeader(); !h) return h.error();
  std::string why;
  if (!s->readFooter(s->src->size(), why)) {
    s->recoveryMessage = why;
    s->scan();
  }
  return TraceFile(std::move(s));
}

Result<TraceFile> TraceFile::open(const std::filesystem::path& path) {
  auto src = trace_detail::openFileSource(path);
  if (!src) return src.error();
  return State::open(std::move(*src), path.string());
}

Result<TraceFile> TraceFile::openBytes(std::vector<std::uint8_t> bytes, std::string name) {
  return State::open(trace_detail::memorySource(std::move(bytes)), std::move(name));
}

std::uint32_t TraceFile::formatVersion() const { return s_->version; }
const std::string& TraceFile::writer() const { return s_->writer; }
const nlohmann::json& TraceFile::metadata() const { return s_->metadata; }
const std::string& TraceFile::name() const { return s_->name; }
std::uint64_t TraceFile::fileSize() const { return s_->src->size(); }
bool TraceFile::recovered() const { return s_->recovered; }
const std::string& TraceFile::recoveryMessage() const { return s_->recoveryMessage; }
std::uint64_t TraceFile::eventCount() const { return s_->eventCount; }
const std::vector<TraceChunkInfo>& TraceFile::chunks() const { return s_->chunks; }
const std::vector<TraceBookmark>& TraceFile::bookmarks() const { return s_->bookmarks; }

std::array<std::uint64_t, kEventKindCount> TraceFile::kindCounts() const {
  std::array<std::uint64_t, kEventKindCount> total{};
  for (const auto& c : s_->chunks) {
    for (std::size_t k = 0; k < kEventKindCount; ++k) total[k] += c.kindCounts[k];
  }
  return total;
}

Result<std::vector<Event>> TraceFile::readChunk(std::size_t i) const {
  if (i >= s_->chunks.size()) {
    return makeError(ErrorKind::Invalid, "trace '" + s_->name + "': no chunk " + std::to_string(i) + " (it has " +
                                             std::to_string(s_->chunks.size()) + ")");
  }
  const TraceChunkInfo& c = s_->chunks[i];
  auto h = s_->frameHeaderAt(c.offset, s_->src->size());
  if (!h) return h.error();
  if (h->type != TraceFrameType::Events || h->firstSeq != c.firstSeq || h->eventCount != c.eventCount) {
    return s_->corrupt(c.offset, "chunk frame does not match the index");
  }
  auto events = s_->decodeChunk(c.offset, *h);
  if (!events) return events.error();
  std::array<std::uint32_t, kEventKindCount> counts{};
  for (const Event& e : *events) ++counts[e.payload.index()];
  if (counts != c.kindCounts) return s_->corrupt(c.offset, "chunk's event kinds do not match the index counts");
  return events;
}

Result<std::vector<Event>> TraceFile::readEvents(std::uint64_t from, std::uint64_t to) const {
  to = std::min(to, s_->eventCount);
  std::vector<Event> out;
  if (from >= to) return out;
  out.reserve(to - from);
  auto it = std::upper_bound(s_->chunks.begin(), s_->chunks.end(), from,
                             [](std::uint64_t v, const TraceChunkInfo& c) { return v < c.firstIndex; });
  for (std::size_t i = static_cast<std::size_t>(it - s_->chunks.begin()) - 1; i < s_->chunks.size(); ++i) {
    const TraceChunkInfo& c = s_->chunks[i];
    if (c.firstIndex >= to) break;
    auto events = readChunk(i);
    if (!events) return events.error();
    const std::uint64_t lo = std::max(from, c.firstIndex) - c.firstIndex;
    const std::uint64_t hi = std::min<std::uint64_t>(to - c.firstIndex, c.eventCount);
    out.insert(out.end(), std::make_move_iterator(events->begin() + static_cast<std::ptrdiff_t>(lo)),
               std::make_move_iterator(events->begin() + static_cast<std::ptrdiff_t>(hi)));
  }
  return out;
}

Result<std::vector<Event>> TraceFile::readAll() const { return readEvents(0, s_->eventCount); }

}  // namespace hyposcope
