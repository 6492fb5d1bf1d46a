// Trace: the one data model of a planning run, like a profiler's one capture file
// (docs/trace_format.md). It holds the metadata and every event in memory, with the summaries
// every front end asks for (counts per kind, search contexts, duration, final solution).
// One constructor per source: live from a RecordingSink's events, or a trace file. The viewer,
// the renderer, the server, the CLI and the tests all read this API; replay (the search state
// at step k) is built on top of it in its own file.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hyposcope/trace/events.hpp"
#include "hyposcope/base/result.hpp"
#include "hyposcope/trace/trace_file.hpp"

namespace hyposcope {

// A search context: the main search (id 0) or one reroute sub-search.
struct TraceContext {
  ContextId id = 0;
  std::optional<std::uint32_t> hypothesis;  // the reroute's hypothesis; none for the main search
  std::optional<ContextId> parent;          // context that emitted RerouteStarted
  // Event indices [begin, end): from RerouteStarted to RerouteFinished inclusive (for context 0,
  // every event). Events of other contexts may lie inside (nested reroutes).
  std::uint64_t begin = 0;
  std::uint64_t end = 0;
  std::uint64_t eventCount = 0;  // events whose context is this id
  double startTime = 0.0;
  double endTime = 0.0;
  bool finished = false;  // RerouteFinished seen (main: SearchFinished seen)
  bool success = false;   // RerouteFinished::success (main: SearchFinished::solved)
};

// Where a trace came from, for `trace info` and the viewer's title bar.
struct TraceOrigin {
  std::string source = "live";  // "live" or the file path
  std::uint32_t formatVersion = kTraceFormatVersion;
  std::string writer;           // the writer's build string (files only)
  bool recovered = false;
  std::string recoveryMessage;
  std::vector<TraceBookmark> bookmarks;
};

class Trace {
 public:
  Trace() = default;
  [[nodiscard]] static Trace fromEvents(nlohmann::json metadata, std::vector<Event> events);
  [[nodiscard]] static Result<Trace> fromFile(const TraceFile& file);
  [[nodiscard]] static Result<Trace> load(const std::filesystem::path& path);

  // A live trace grows: events are appended in sequence order and the summaries follow them.
  // Not thread-safe: whoever appends owns the Trace (DebugSession does it on its own thread).
  void append(std::span<const Event> events);
  [[nodiscard]] TraceOrigin& origin() { return origin_; }

  [[nodiscard]] const nlohmann::json& metadata() const { return metadata_; }
  [[nodiscard]] const std::vector<Event>& events() const { return events_; }
  [[nodiscard]] std::size_t size() const { return events_.size(); }
  [[nodiscard]] const Event& at(std::size_t index) const { return events_.at(index); }
  [[nodiscard]] const TraceOrigin& origin() const { return origin_; }

  [[nodiscard]] const std::array<std::uint64_t, kEventKindCount>& kindCounts() const { return kindCounts_; }
  [[nodiscard]] std::uint64_t count(EventKind kind) const { return kindCounts_.at(kindIndex(kind)); }
  // Main search first, then reroute contexts in order of their RerouteStarted.
  [[nodiscard]] const std::vector<TraceContext>& contexts() const { return contexts_; }
  [[nodiscard]] const TraceContext* context(ContextId id) const;
  // Time of the last event (seconds since the search started); 0 for an empty trace.
  [[nodiscard]] double duration() const;
  // Index of the last SolutionImproved in the main context, if any.
  [[nodiscard]] std::optional<std::size_t> finalSolutionIndex() const { return finalSolution_; }
  [[nodiscard]] const SolutionImproved* finalSolution() const;
  [[nodiscard]] const SearchFinished* searchFinished() const;
  [[nodiscard]] std::optional<FinishReason> finishReason() const;

 private:
  void index(std::size_t from);

  nlohmann::json metadata_ = nlohmann::json::object();
  std::vector<Event> events_;
  TraceOrigin origin_;
  std::array<std::uint64_t, kEventKindCount> kindCounts_{};
  std::vector<TraceContext> contexts_;
  std::optional<std::size_t> finalSolution_;
  std::optional<std::size_t> finished_;
  std::map<ContextId, std::size_t> slot_;  // context id -> index in contexts_
};

}  // namespace hyposcope
