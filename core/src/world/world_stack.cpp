#include "hyposcope/world/world_stack.hpp"

#include <algorithm>
#include <limits>

namespace hyposcope {

Result<WorldStack> WorldStack::create(std::vector<CostMap> newestFirst) {
  if (newestFirst.empty()) return makeError(ErrorKind::Invalid, "world stack: expected at least one map");
  if (newestFirst.size() > kMaxHypotheses) {
    return makeError(ErrorKind::TooLarge, "world stack: " + std::to_string(newestFirst.size()) +
                                              " maps, at most " + std::to_string(kMaxHypotheses) + " supported");
  }
  for (std::size_t i = 0; i < newestFirst.size(); ++i) {
    if (newestFirst[i].empty()) {
      return makeError(ErrorKind::Invalid, "world stack: hypothesis " + std::to_string(i) + " is an empty map");
    }
  }
  WorldStack w;
  w.maps_ = std::move(newestFirst);
  return w;
}

WorldStack WorldStack::newest(std::size_t n) const {
  WorldStack w;
  n = std::clamp<std::size_t>(n, 1, maps_.size());
  w.maps_.assign(maps_.begin(), maps_.begin() + static_cast<std::ptrdiff_t>(n));
  return w;
}

Bounds2 WorldStack::worldBounds() const {
  Bounds2 b{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
            -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const auto& m : maps_) {
    const Bounds2 mb = m.worldBounds();
    b.minX = std::min(b.minX, mb.minX);
    b.minY = std::min(b.minY, mb.minY);
    b.maxX = std::max(b.maxX, mb.maxX);
    b.maxY = std::max(b.maxY, mb.maxY);
  }
  return b;
}

bool WorldStack::insideAny(double x, double y) const {
  return std::any_of(maps_.begin(), maps_.end(), [&](const CostMap& m) { return m.worldToCell(x, y).has_value(); });
}

}  // namespace hyposcope
