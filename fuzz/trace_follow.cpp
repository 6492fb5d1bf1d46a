// The live-follow reader on a trace that grows: the input (a trace file as it is) is written in
// pieces, a poll() after each, as a writer in another process would leave the file between its
// write() calls. Piece sizes vary with the input's length, so frames are cut at many offsets.
#include <cstdio>

#include "fuzz_support.hpp"
#include "hyposcope/trace/trace_follower.hpp"

using namespace hyposcope;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes = fuzz::asText(data, size);
  const auto file = fuzz::writeScratch("growing.hpstrace", {});
  auto follower = TraceFollower::open(file);
  if (!follower) std::abort();  // an empty file is a trace still being started, not an error
  std::FILE* f = std::fopen(file.c_str(), "ab");
  if (f == nullptr) std::abort();
  std::size_t piece = 0;
  for (std::size_t at = 0, k = 0; at < bytes.size(); at += piece, ++k) {
    piece = 1 + (k * 7919 + size) % 509;
    const std::size_t n = std::min(piece, bytes.size() - at);
    if (std::fwrite(bytes.data() + at, 1, n, f) != n || std::fflush(f) != 0) std::abort();
    if (!follower->poll()) break;  // stopped at damage; it says so again on the next poll
  }
  std::fclose(f);
  (void)follower->poll();
  (void)follower->bookmarks();
  return 0;
}
