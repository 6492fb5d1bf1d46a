#include "session/node_locator.hpp"

#include <cmath>
#include <limits>

namespace hyposcope::session_detail {
namespace {

std::int64_t bucketOf(double v) { return static_cast<std::int64_t>(std::floor(v / NodeLocator::kBucket)); }

}  // namespace

std::uint64_t NodeLocator::key(std::int64_t bx, std::int64_t by) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(bx)) << 32) | static_cast<std::uint32_t>(by);
}

void NodeLocator::extend(const Replay& replay) {
  const std::size_t n = replay.createdNodes(context_);
  for (; indexed_ < n; ++indexed_) {
    const auto s = replay.createdNodeState(static_cast<NodeId>(indexed_), context_);
    if (!s) continue;
    buckets_[key(bucketOf(s->x), bucketOf(s->y))].push_back({static_cast<NodeId>(indexed_), s->x, s->y});
  }
}

std::optional<NodeId> NodeLocator::nearest(double x, double y, double maxDistance, std::size_t limit,
                                           const std::function<bool(NodeId)>& accept) const {
  if (!(maxDistance >= 0) || !std::isfinite(x) || !std::isfinite(y)) return std::nullopt;
  const std::int64_t cx = bucketOf(x), cy = bucketOf(y);
  std::optional<NodeId> best;
  double bestD2 = maxDistance * maxDistance;
  // Ring r holds the buckets at Chebyshev distance r from the point's; every point in ring r + 1
  // is at least r buckets away, so the search ends once the best is closer than that.
  const std::int64_t maxRing = static_cast<std::int64_t>(std::ceil(maxDistance / kBucket)) + 1;
  for (std::int64_t r = 0; r <= maxRing; ++r) {
    for (std::int64_t bx = cx - r; bx <= cx + r; ++bx) {
      for (std::int64_t by = cy - r; by <= cy + r; ++by) {
        if (std::max(std::abs(bx - cx), std::abs(by - cy)) != r) continue;
        auto it = buckets_.find(key(bx, by));
        if (it == buckets_.end()) continue;
        for (const Entry& e : it->second) {
          if (e.id >= limit) break;  // ids ascending: the rest did not exist yet
          const double dx = e.x - x, dy = e.y - y;
          const double d2 = dx * dx + dy * dy;
          if (d2 > bestD2 || (d2 == bestD2 && best && e.id > *best)) continue;
          if (!accept(e.id)) continue;
          best = e.id;
          bestD2 = d2;
        }
      }
    }
    const double reach = static_cast<double>(r * kBucket);
    if (best && bestD2 < reach * reach) break;
  }
  return best;
}

}  // namespace hyposcope::session_detail
