// The hypotheses of one planning cycle, newest first. Index 0 is the primary hypothesis: a final
// solution must be collision-free in it. The maps share the world frame but may differ in extent,
// origin, rotation and resolution (state-estimation error makes that the normal case).
#pragma once

#include <cstddef>
#include <vector>

#include "hyposcope/world/cost_map.hpp"
#include "hyposcope/base/result.hpp"

namespace hyposcope {

inline constexpr std::size_t kMaxHypotheses = 8;

class WorldStack {
 public:
  WorldStack() = default;
  // Refuses an empty stack, more than kMaxHypotheses maps, or an empty map.
  [[nodiscard]] static Result<WorldStack> create(std::vector<CostMap> newestFirst);

  [[nodiscard]] std::size_t size() const { return maps_.size(); }
  [[nodiscard]] const CostMap& primary() const { return maps_.front(); }
  [[nodiscard]] const CostMap& at(std::size_t h) const { return maps_.at(h); }
  [[nodiscard]] const std::vector<CostMap>& maps() const { return maps_; }
  // The first n hypotheses (newest first); n is clamped to [1, size()].
  [[nodiscard]] WorldStack newest(std::size_t n) const;

  // Union of the maps' world bounds.
  [[nodiscard]] Bounds2 worldBounds() const;
  // True when the point lies inside at least one map.
  [[nodiscard]] bool insideAny(double x, double y) const;

 private:
  std::vector<CostMap> maps_;
};

}  // namespace hyposcope
