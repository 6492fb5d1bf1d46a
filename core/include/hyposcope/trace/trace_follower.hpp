// Following a trace file while another process writes it (`hyposcope plan --trace` in another
// terminal, a server's planner): each poll() returns the events of the chunks completed since the
// last one. The writer writes a chunk with one write() call, so the bytes below the file's end are
// final: a frame that runs past the end is waited for, never read in part; a frame that is all
// there but fails its checks is damage and an error. Versions 1 and 2 are upgraded on the way.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hyposcope/base/result.hpp"
#include "hyposcope/trace/trace_file.hpp"

namespace hyposcope {

class TraceFollower {
 public:
  // Fails for a path that cannot be opened, a file that is not a trace, or a version this reader
  // does not know; a file still too short for its header and metadata is not an error (ready()
  // stays false until they have landed).
  [[nodiscard]] static Result<TraceFollower> open(const std::filesystem::path& path);
  TraceFollower(TraceFollower&&) noexcept;
  TraceFollower& operator=(TraceFollower&&) noexcept;
  ~TraceFollower();

  // The events of the chunks that landed since the last call, in order (empty when none did).
  // After an error the follower stays stopped at the damaged frame and returns that error again.
  [[nodiscard]] Result<std::vector<Event>> poll();

  [[nodiscard]] bool ready() const;     // header and metadata read
  [[nodiscard]] bool finished() const;  // the footer has been read: no more events will come
  [[nodiscard]] const nlohmann::json& metadata() const;  // empty object until ready()
  [[nodiscard]] std::uint32_t formatVersion() const;     // 0 until ready()
  [[nodiscard]] const std::string& writer() const;
  [[nodiscard]] const std::vector<TraceBookmark>& bookmarks() const;  // as of the last poll
  [[nodiscard]] std::uint64_t eventsRead() const;
  [[nodiscard]] const std::string& name() const;

  struct State;

 private:
  explicit TraceFollower(std::unique_ptr<State> state);
  std::unique_ptr<State> s_;
};

}  // namespace hyposcope
