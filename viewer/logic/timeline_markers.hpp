// The timeline's markers: where ARA* iterations start, solutions improve, goals are evaluated,
// reroutes start and the graph is revised. Collected once per event as the trace grows (never a
// rescan), and binned to pixel columns for drawing, so a ten-million-event trace draws as many
// marks as the timeline has pixels.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "hyposcope/trace/trace.hpp"

namespace hyposcope::viewer {

enum class MarkerKind : std::uint8_t { Iteration, Solution, GoalEvaluation, Reroute, GraphRevision };
inline constexpr std::size_t kMarkerKindCount = 5;
[[nodiscard]] std::string_view markerKindName(MarkerKind k);
// The event kind each marker kind stands for.
[[nodiscard]] EventKind markerEventKind(MarkerKind k);

class TimelineMarkers {
 public:
  // Takes in the events the trace gained since the last call.
  void update(const Trace& trace);
  void reset() { *this = TimelineMarkers(); }
  [[nodiscard]] const std::vector<std::uint64_t>& events(MarkerKind k) const { return events_[std::size_t(k)]; }
  [[nodiscard]] std::uint64_t scanned() const { return scanned_; }
  // Pixel columns 0 .. width-1 holding at least one marker of kind k, when `total` events span
  // `width` columns (event e falls in column e * width / total), ascending and distinct.
  [[nodiscard]] std::vector<int> columns(MarkerKind k, std::uint64_t total, int width) const;

 private:
  std::array<std::vector<std::uint64_t>, kMarkerKindCount> events_;
  std::uint64_t scanned_ = 0;
};

// The event at pixel column x of a timeline `width` wide over `total` events (the scrubber's
// inverse of columns()); clamped to [0, total).
[[nodiscard]] std::uint64_t eventAtColumn(double x, int width, std::uint64_t total);

}  // namespace hyposcope::viewer
