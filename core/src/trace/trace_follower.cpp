#include "hyposcope/trace/trace_follower.hpp"

#include <optional>

#include "hyposcope/trace/trace_codec.hpp"
#include "trace/frame_reader.hpp"
#include "trace/trace_source.hpp"
#include "trace/trace_upgrade.hpp"

namespace hyposcope {

using trace_detail::FrameReader;

struct TraceFollower::State {
  std::filesystem::path path;
  std::string name;
  trace_detail::TraceFileHead head;
  bool ready = false;
  bool finished = false;
  std::uint64_t pos = 0;  // the next frame's offset
  std::uint64_t eventsRead = 0;
  std::vector<TraceBookmark> bookmarks;
  trace_detail::TraceUpgrader upgrade;
  std::optional<Error> failed;

  Result<void> readHead(const trace_detail::Source& src);
  Result<void> readFrames(const trace_detail::Source& src, std::vector<Event>& out);
};

Result<void> TraceFollower::State::readHead(const trace_detail::Source& src) {
  bool incomplete = false;
  auto head = trace_detail::readTraceFileHead(FrameReader{src, name}, &incomplete);
  if (!head) return incomplete ? Result<void>{} : Result<void>{head.error()};
  this->head = std::move(*head);
  pos = this->head.eventsStart;
  ready = true;
  return {};
}

Result<void> TraceFollower::State::readFrames(const trace_detail::Source& src, std::vector<Event>& out) {
  const FrameReader reader{src, name};
  const std::uint64_t size = src.size();
  while (!finished && size - pos >= kTraceFrameHeaderSize) {
    auto h = reader.headerAt(pos, std::numeric_limits<std::uint64_t>::max());
    if (!h) return h.error();
    const std::uint64_t end = pos + kTraceFrameHeaderSize + h->storedSize;
    if (end > size) break;  // the writer has not finished this frame
    auto raw = reader.payloadAt(pos, *h);
    if (!raw) return raw.error();
    if (h->type == TraceFrameType::Events) {
      auto events = decodeTraceEvents(*raw, h->firstSeq, h->eventCount,
                                      "trace '" + name + "': chunk at offset " + std::to_string(pos), head.version);
      if (!events) return events.error();
      for (Event& e : *events) {
        if (head.version < 3) upgrade.apply(e);
        out.push_back(std::move(e));
      }
      eventsRead += h->eventCount;
    } else if (h->type == TraceFrameType::Footer) {
      finished = true;  // bookmarks may still be appended; no event will be
    } else if (h->type == TraceFrameType::Bookmarks) {
      auto marks = trace_detail::decodeBookmarks(*raw);
      if (!marks) return reader.corrupt(pos, marks.error().message);
      bookmarks = std::move(*marks);
    } else {
      return reader.corrupt(pos, "a second metadata frame");
    }
    pos = end;
  }
  return {};
}

TraceFollower::TraceFollower(std::unique_ptr<State> state) : s_(std::move(state)) {}
TraceFollower::TraceFollower(TraceFollower&&) noexcept = default;
TraceFollower& TraceFollower::operator=(TraceFollower&&) noexcept = default;
TraceFollower::~TraceFollower() = default;

Result<TraceFollower> TraceFollower::open(const std::filesystem::path& path) {
  auto s = std::make_unique<State>();
  s->path = path;
  s->name = path.string();
  auto src = trace_detail::openFileSource(path);
  if (!src) return src.error();
  if (auto r = s->readHead(**src); !r) return r.error();
  return TraceFollower(std::move(s));
}

Result<std::vector<Event>> TraceFollower::poll() {
  if (s_->failed) return *s_->failed;
  std::vector<Event> out;
  if (s_->finished) return out;
  auto src = trace_detail::openFileSource(s_->path);  // a fresh look at the file's size
  if (!src) {
    s_->failed = src.error();
    return src.error();
  }
  Result<void> r = s_->ready ? Result<void>{} : s_->readHead(**src);
  if (r && s_->ready) r = s_->readFrames(**src, out);
  if (!r) {
    s_->failed = r.error();
    return r.error();
  }
  return out;
}

bool TraceFollower::ready() const { return s_->ready; }
bool TraceFollower::finished() const { return s_->finished; }
const nlohmann::json& TraceFollower::metadata() const {
  static const nlohmann::json empty = nlohmann::json::object();
  return s_->ready ? s_->head.metadata : empty;
}
std::uint32_t TraceFollower::formatVersion() const { return s_->head.version; }
const std::string& TraceFollower::writer() const { return s_->head.writer; }
const std::vector<TraceBookmark>& TraceFollower::bookmarks() const { return s_->bookmarks; }
std::uint64_t TraceFollower::eventsRead() const { return s_->eventsRead; }
const std::string& TraceFollower::name() const { return s_->name; }

}  // namespace hyposcope
