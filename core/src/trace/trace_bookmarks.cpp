// appendTraceBookmark: bookmarks are appended, never rewritten in place. The new bookmarks frame
// (all bookmarks) and a new trailer go at the end; the event chunks and the footer stay untouched.
#include <cstdio>

#include "hyposcope/trace/trace_file.hpp"
#include "trace/frame.hpp"

namespace hyposcope {

Result<void> appendTraceBookmark(const std::filesystem::path& path, const std::string& name,
                                 std::uint64_t eventIndex) {
  const std::string where = "trace '" + path.string() + "'";
  if (name.empty() || name.size() > kTraceMaxBookmarkName) {
    return makeError(ErrorKind::Invalid, where + ": a bookmark name must have 1 to " +
                                             std::to_string(kTraceMaxBookmarkName) + " bytes");
  }
  auto file = TraceFile::open(path);
  if (!file) return file.error();
  if (eventIndex >= file->eventCount()) {
    return makeError(ErrorKind::Invalid, where + ": event " + std::to_string(eventIndex) +
                                             " is past the last event (the trace has " +
                                             std::to_string(file->eventCount()) + ")");
  }
  std::vector<TraceBookmark> marks = file->bookmarks();
  bool moved = false;
  for (auto& m : marks) {
    if (m.name == name) {
      m.eventIndex = eventIndex;
      moved = true;
    }
  }
  if (!moved) marks.push_back({name, eventIndex});

  std::uint64_t offset = file->fileSize();
  std::vector<std::uint8_t> out;
  trace_detail::Trailer trailer;
  if (file->recovered()) {
    // No usable footer: index the recovered chunks first, so the file gets a valid trailer.
    std::vector<trace_detail::FooterEntry> entries;
    for (const auto& c : file->chunks()) entries.push_back({c.offset, c.firstSeq, c.eventCount, c.kindCounts});
    out = trace_detail::encodeFrame(TraceFrameType::Footer, trace_detail::encodeFooter(entries), 0, 0, true, 3,
                                    nullptr);
    trailer.footerOffset = offset;
  } else {
    std::FILE* in = std::fopen(path.string().c_str(), "rb");
    std::uint8_t tb[kTraceTrailerSize];
    const bool read = in && std::fseek(in, -static_cast<long>(kTraceTrailerSize), SEEK_END) == 0 &&
                      std::fread(tb, 1, sizeof tb, in) == sizeof tb;
    if (in) std::fclose(in);
    if (!read || !trace_detail::parseTrailer(tb, trailer)) {
      return makeError(ErrorKind::Io, where + ": the trailer changed while appending a bookmark");
    }
  }
  trailer.bookmarksOffset = offset + out.size();
  const auto frame = trace_detail::encodeFrame(TraceFrameType::Bookmarks, trace_detail::encodeBookmarks(marks), 0, 0,
                                               false, 0, nullptr);
  out.insert(out.end(), frame.begin(), frame.end());
  const auto tail = trace_detail::encodeTrailer(trailer);
  out.insert(out.end(), tail.begin(), tail.end());

  std::FILE* f = std::fopen(path.string().c_str(), "ab");
  if (!f) return makeError(ErrorKind::Io, where + ": cannot open for appending");
  const bool ok = std::fwrite(out.data(), 1, out.size(), f) == out.size();
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) return makeError(ErrorKind::Io, where + ": appending the bookmark failed");
  return {};
}

}  // namespace hyposcope
