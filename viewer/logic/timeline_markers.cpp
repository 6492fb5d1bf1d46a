#include "timeline_markers.hpp"

#include <algorithm>
#include <cmath>

namespace hyposcope::viewer {

std::string_view markerKindName(MarkerKind k) {
  switch (k) {
    case MarkerKind::Iteration: return "ARA* iterations";
    case MarkerKind::Solution: return "solutions";
    case MarkerKind::GoalEvaluation: return "goal evaluations";
    case MarkerKind::Reroute: return "reroutes";
    case MarkerKind::GraphRevision: return "graph revisions";
  }
  return "?";
}

EventKind markerEventKind(MarkerKind k) {
  switch (k) {
    case MarkerKind::Iteration: return EventKind::IterationStarted;
    case MarkerKind::Solution: return EventKind::SolutionImproved;
    case MarkerKind::GoalEvaluation: return EventKind::GoalEdgeCostUpdated;
    case MarkerKind::Reroute: return EventKind::RerouteStarted;
    case MarkerKind::GraphRevision: return EventKind::GraphRevised;
  }
  return EventKind::SearchStarted;
}

void TimelineMarkers::update(const Trace& trace) {
  const auto& ev = trace.events();
  if (ev.size() < scanned_) reset();  // another trace
  for (std::uint64_t i = scanned_; i < ev.size(); ++i) {
    const auto kind = static_cast<EventKind>(ev[i].payload.index());
    for (std::size_t m = 0; m < kMarkerKindCount; ++m) {
      const auto mk = static_cast<MarkerKind>(m);
      if (kind != markerEventKind(mk)) continue;
      // Iterations and solutions of a reroute are not the search's: only the main context's count.
      const bool mainOnly = mk == MarkerKind::Iteration || mk == MarkerKind::Solution;
      if (!mainOnly || ev[i].context == 0) events_[m].push_back(i);
    }
  }
  scanned_ = ev.size();
}

std::vector<int> TimelineMarkers::columns(MarkerKind k, std::uint64_t total, int width) const {
  std::vector<int> out;
  if (total == 0 || width <= 0) return out;
  const auto& ev = events(k);
  // Walk column by column, jumping to the first marker at or past each: cost O(min(markers, width) log).
  auto it = ev.begin();
  while (it != ev.end()) {
    if (*it >= total) break;
    const int col = static_cast<int>(static_cast<long double>(*it) * width / total);
    out.push_back(col);
    // First event of column col + 1.
    const auto nextStart = static_cast<std::uint64_t>(std::ceil(static_cast<long double>(col + 1) * total / width));
    it = std::lower_bound(it + 1, ev.end(), nextStart);
  }
  return out;
}

std::uint64_t eventAtColumn(double x, int width, std::uint64_t total) {
  if (total == 0 || width <= 0) return 0;
  const double f = std::clamp(x / width, 0.0, 1.0);
  return std::min<std::uint64_t>(total - 1, static_cast<std::uint64_t>(f * static_cast<double>(total)));
}

}  // namespace hyposcope::viewer
