// A spatial index of a context's node positions, for picking: lattice positions bucketed in
// squares of kBucket lattice units, extended as the replay creates nodes. Internal to the session.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <unordered_map>
#include <vector>

#include "hyposcope/trace/replay.hpp"

namespace hyposcope::session_detail {

class NodeLocator {
 public:
  static constexpr std::int32_t kBucket = 4;

  explicit NodeLocator(ContextId context) : context_(context) {}
  // Indexes the nodes the replay created since the last call.
  void extend(const Replay& replay);
  // The node nearest to lattice point (x, y) among ids < limit that `accept` takes, within
  // maxDistance lattice units; the smallest id among equally near ones.
  [[nodiscard]] std::optional<NodeId> nearest(double x, double y, double maxDistance, std::size_t limit,
                                              const std::function<bool(NodeId)>& accept) const;

 private:
  struct Entry {
    NodeId id;
    std::int32_t x, y;
  };
  [[nodiscard]] static std::uint64_t key(std::int64_t bx, std::int64_t by);
  ContextId context_;
  std::size_t indexed_ = 0;
  std::unordered_map<std::uint64_t, std::vector<Entry>> buckets_;  // ids ascending in each
};

}  // namespace hyposcope::session_detail
