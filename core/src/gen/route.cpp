#include "route.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

#include "distance.hpp"
#include "hyposcope/base/rng.hpp"

namespace hyposcope::gen {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

DrivableGrid DrivableGrid::build(const CostMap& truth, double needed) {
  DrivableGrid g;
  g.truth_ = &truth;
  g.needed_ = needed;
  // Padded by one obstacle cell on every side: the grid's edge is an obstacle.
  const int w = truth.width() + 2;
  const int h = truth.height() + 2;
  std::vector<double> grid(static_cast<std::size_t>(w) * h, 0.0);
  for (int y = 0; y < truth.height(); ++y) {
    for (int x = 0; x < truth.width(); ++x) {
      const std::uint8_t c = truth.cellCostUnchecked(x, y);
      grid[static_cast<std::size_t>(y + 1) * w + x + 1] =
          (c == kLethalCost || c == kUnknownCost) ? 0.0 : kInf;
    }
  }
  squaredDistanceTransform(grid, w, h);
  const double r = truth.resolution();
  g.clearance_.resize(truth.cellCount());
  for (int y = 0; y < truth.height(); ++y) {
    for (int x = 0; x < truth.width(); ++x) {
      const double d2 = grid[static_cast<std::size_t>(y + 1) * w + x + 1];
      g.clearance_[static_cast<std::size_t>(y) * truth.width() + x] =
          static_cast<float>(std::max(0.0, std::sqrt(d2) * r - 0.5 * r));
    }
  }
  // Connected components of the drivable cells (8-neighbour, no corner cutting).
  g.component_.assign(truth.cellCount(), -1);
  std::vector<std::size_t> sizes;
  std::vector<std::int32_t> stack;
  for (std::size_t i = 0; i < g.clearance_.size(); ++i) {
    if (g.component_[i] >= 0 || g.clearance_[i] < needed) continue;
    const auto id = static_cast<std::int32_t>(sizes.size());
    sizes.push_back(0);
    stack.assign(1, static_cast<std::int32_t>(i));
    g.component_[i] = id;
    while (!stack.empty()) {
      const std::int32_t c = stack.back();
      stack.pop_back();
      ++sizes.back();
      const int cx = c % truth.width();
      const int cy = c / truth.width();
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if ((dx == 0 && dy == 0) || !g.drivable(cx + dx, cy + dy)) continue;
          if (dx != 0 && dy != 0 && (!g.drivable(cx + dx, cy) || !g.drivable(cx, cy + dy)))
            continue;
          const std::size_t nidx = static_cast<std::size_t>(cy + dy) * truth.width() + cx + dx;
          if (g.component_[nidx] >= 0) continue;
          g.component_[nidx] = id;
          stack.push_back(static_cast<std::int32_t>(nidx));
        }
      }
    }
  }
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    if (g.largest_ < 0 || sizes[k] > sizes[static_cast<std::size_t>(g.largest_)])
      g.largest_ = static_cast<int>(k);
    g.drivableCount_ += sizes[k];
  }
  return g;
}

double DrivableGrid::clearance(int cx, int cy) const {
  if (!truth_->inBounds(cx, cy)) return 0.0;
  return clearance_[static_cast<std::size_t>(cy) * truth_->width() + cx];
}

bool DrivableGrid::drivable(int cx, int cy) const {
  return truth_->inBounds(cx, cy) && clearance(cx, cy) >= needed_;
}

int DrivableGrid::component(int cx, int cy) const {
  if (!truth_->inBounds(cx, cy)) return -1;
  return component_[static_cast<std::size_t>(cy) * truth_->width() + cx];
}

double DrivableGrid::stepFactor(std::size_t i) const {
  // 1 in open ground, up to 3 where the clearance is just enough: routes keep to the middle.
  const double preferred = 2.0 * needed_ + 1.0;
  return 1.0 + 2.0 * std::max(0.0, 1.0 - clearance_[i] / preferred);
}

void DrivableGrid::search(CellIndex from, std::optional<CellIndex> to, std::vector<double>& cost,
                          std::vector<std::int32_t>& parent) const {
  const int w = truth_->width();
  cost.assign(truth_->cellCount(), kInf);
  parent.assign(truth_->cellCount(), -1);
  using Item = std::pair<double, std::int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const auto start = static_cast<std::int32_t>(from.y * w + from.x);
  const std::int32_t goal = to ? static_cast<std::int32_t>(to->y * w + to->x) : -1;
  cost[static_cast<std::size_t>(start)] = 0.0;
  open.push({0.0, start});
  const double r = truth_->resolution();
  while (!open.empty()) {
    const auto [c, i] = open.top();
    open.pop();
    if (c > cost[static_cast<std::size_t>(i)]) continue;
    if (i == goal) return;
    const int cx = i % w;
    const int cy = i / w;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx == 0 && dy == 0) || !drivable(cx + dx, cy + dy)) continue;
        if (dx != 0 && dy != 0 && (!drivable(cx + dx, cy) || !drivable(cx, cy + dy))) continue;
        const auto n = static_cast<std::int32_t>((cy + dy) * w + cx + dx);
        const double step = (dx != 0 && dy != 0 ? std::sqrt(2.0) : 1.0) * r;
        const double nc = c + step * 0.5 *
                                  (stepFactor(static_cast<std::size_t>(i)) +
                                   stepFactor(static_cast<std::size_t>(n)));
        if (nc < cost[static_cast<std::size_t>(n)]) {
          cost[static_cast<std::size_t>(n)] = nc;
          parent[static_cast<std::size_t>(n)] = i;
          open.push({nc, n});
        }
      }
    }
  }
}

namespace {

std::vector<CellIndex> walkBack(const std::vector<std::int32_t>& parent, std::int32_t end, int w) {
  std::vector<CellIndex> path;
  for (std::int32_t i = end; i >= 0; i = parent[static_cast<std::size_t>(i)])
    path.push_back({i % w, i / w});
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

std::optional<std::vector<CellIndex>> DrivableGrid::shortestPath(CellIndex from,
                                                                 CellIndex to) const {
  if (!drivable(from.x, from.y) || !drivable(to.x, to.y) ||
      component(from.x, from.y) != component(to.x, to.y)) {
    return std::nullopt;
  }
  std::vector<double> cost;
  std::vector<std::int32_t> parent;
  search(from, to, cost, parent);
  const auto end = static_cast<std::int32_t>(to.y * truth_->width() + to.x);
  if (cost[static_cast<std::size_t>(end)] == kInf) return std::nullopt;
  return walkBack(parent, end, truth_->width());
}

std::vector<CellIndex> DrivableGrid::pathToFarthest(CellIndex from) const {
  std::vector<double> cost;
  std::vector<std::int32_t> parent;
  search(from, std::nullopt, cost, parent);
  std::int32_t best = static_cast<std::int32_t>(from.y * truth_->width() + from.x);
  for (std::size_t i = 0; i < cost.size(); ++i) {
    if (cost[i] != kInf && cost[i] > cost[static_cast<std::size_t>(best)])
      best = static_cast<std::int32_t>(i);
  }
  return walkBack(parent, best, truth_->width());
}

std::optional<CellIndex> DrivableGrid::randomCell(std::uint64_t seed) const {
  if (largest_ < 0) return std::nullopt;
  std::size_t count = 0;
  for (const std::int32_t c : component_) count += c == largest_;
  Rng rng = Rng::derive(seed, 0x70C4710);
  std::size_t pick = rng.below(count);
  for (std::size_t i = 0; i < component_.size(); ++i) {
    if (component_[i] != largest_) continue;
    if (pick-- == 0)
      return CellIndex{static_cast<int>(i % truth_->width()),
                       static_cast<int>(i / truth_->width())};
  }
  return std::nullopt;
}

Route DrivableGrid::toRoute(const std::vector<CellIndex>& cells) const {
  Route raw;
  for (const CellIndex& c : cells) raw.push_back(truth_->cellCenter(c.x, c.y));
  if (raw.size() < 2) return raw;
  // Moving average over +-1 m of path (ends kept), then points every 0.5 m.
  const int half = std::max(1, static_cast<int>(std::lround(1.0 / truth_->resolution())));
  Route smooth(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const std::size_t a = i >= static_cast<std::size_t>(half) ? i - half : 0;
    const std::size_t b = std::min(raw.size() - 1, i + half);
    const std::size_t span = std::min(i - a, b - i);  // symmetric window, so the ends stay put
    double sx = 0.0, sy = 0.0;
    for (std::size_t j = i - span; j <= i + span; ++j) {
      sx += raw[j][0];
      sy += raw[j][1];
    }
    smooth[i] = {sx / double(2 * span + 1), sy / double(2 * span + 1)};
  }
  Route out{smooth.front()};
  const double length = routeLength(smooth);
  for (double s = 0.5; s < length; s += 0.5) {
    const Pose2 p = alongRoute(smooth, s);
    out.push_back({p.x, p.y});
  }
  out.push_back(smooth.back());
  return out;
}

}  // namespace hyposcope::gen
