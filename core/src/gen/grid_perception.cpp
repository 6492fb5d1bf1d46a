// The perception model on a grid ground truth (an imported map): the same error sources as the
// field model (docs/datasets.md), applied to pieces of obstacle and costly area instead of objects.
#include <algorithm>
#include <cmath>
#include <limits>

#include "distance.hpp"
#include "drive.hpp"
#include "hyposcope/gen/generator.hpp"
#include "hyposcope/base/rng.hpp"
#include "paint.hpp"

namespace hyposcope {

namespace {

bool isCostly(std::uint8_t c) {
  return c >= 1 && c <= kMaxTraversableCost;
}

// Pieces of the cells for which `member` holds: connected (8-neighbour) within tiles of
// `tile` x `tile` cells, so a long wall becomes many pieces that flicker independently.
std::vector<GridTruth::Piece> splitPieces(const CostMap& map, int tile,
                                          bool (*member)(std::uint8_t)) {
  const int w = map.width();
  const int h = map.height();
  std::vector<std::uint8_t> seen(map.cellCount(), 0);
  std::vector<GridTruth::Piece> pieces;
  std::vector<std::uint32_t> stack;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::size_t i0 = static_cast<std::size_t>(y) * w + x;
      if (seen[i0] || !member(map.data()[i0])) continue;
      GridTruth::Piece piece;
      const int tx = x / tile;
      const int ty = y / tile;
      stack.assign(1, static_cast<std::uint32_t>(i0));
      seen[i0] = 1;
      while (!stack.empty()) {
        const std::uint32_t i = stack.back();
        stack.pop_back();
        piece.cells.push_back(i);
        const int cx = static_cast<int>(i % w);
        const int cy = static_cast<int>(i / w);
        bool edge = false;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            if (dx == 0 && dy == 0) continue;
            const int nx = cx + dx;
            const int ny = cy + dy;
            if (!map.inBounds(nx, ny)) continue;
            const std::size_t n = static_cast<std::size_t>(ny) * w + nx;
            const bool in = member(map.data()[n]);
            if (!in && (dx == 0 || dy == 0)) edge = true;
            if (in && !seen[n] && nx / tile == tx && ny / tile == ty) {
              seen[n] = 1;
              stack.push_back(static_cast<std::uint32_t>(n));
            }
          }
        }
        if (edge) piece.boundary.push_back(i);
      }
      std::sort(piece.cells.begin(), piece.cells.end());
      std::sort(piece.boundary.begin(), piece.boundary.end());
      pieces.push_back(std::move(piece));
    }
  }
  return pieces;
}

// Offsets (dx, dy) of the cells whose centres lie within `radius` cells of a cell centre.
std::vector<std::array<int, 2>> discOffsets(double radius) {
  std::vector<std::array<int, 2>> out;
  if (radius < 0.0) return out;
  const int n = static_cast<int>(std::floor(radius));
  for (int dy = -n; dy <= n; ++dy) {
    for (int dx = -n; dx <= n; ++dx) {
      if (dx * dx + dy * dy <= radius * radius) out.push_back({dx, dy});
    }
  }
  return out;
}

// The robot in the truth grid's own frame (cell (0,0)'s corner at 0,0, x along the rows).
Pose2 toGridFrame(const CostMap& map, const Pose2& world) {
  const Pose2& o = map.origin();
  const double c = std::cos(o.yaw);
  const double s = std::sin(o.yaw);
  const double dx = world.x - o.x;
  const double dy = world.y - o.y;
  return {c * dx + s * dy, -s * dx + c * dy, world.yaw - o.yaw};
}

}  // namespace

GridTruth GridTruth::build(CostMap truth, double pieceSize) {
  GridTruth g;
  const int tile = std::max(1, static_cast<int>(std::lround(pieceSize / truth.resolution())));
  g.obstacles_ = splitPieces(truth, tile, [](std::uint8_t c) { return c == kLethalCost; });
  g.patches_ = splitPieces(truth, tile, isCostly);
  // Depth of every lethal cell: distance to the nearest non-lethal cell centre less half a cell.
  const int w = truth.width();
  std::vector<double> dist(truth.cellCount());
  for (std::size_t i = 0; i < dist.size(); ++i) {
    dist[i] = truth.data()[i] == kLethalCost ? std::numeric_limits<double>::infinity() : 0.0;
  }
  gen::squaredDistanceTransform(dist, w, truth.height());
  const double r = truth.resolution();
  for (auto& piece : g.obstacles_) {
    piece.depth.reserve(piece.cells.size());
    for (std::uint32_t i : piece.cells) {
      // A lethal map without any other cell has no outline: every cell is core.
      const double d = std::isinf(dist[i]) ? 0.0 : std::sqrt(dist[i]) * r - 0.5 * r;
      piece.depth.push_back(static_cast<float>(d));
      piece.maxDepth = std::max(piece.maxDepth, piece.depth.back());
    }
  }
  g.truth_ = std::move(truth);
  return g;
}

CostMap perceiveGrid(const GridTruth& gt, const PerceptionParams& p, const Pose2& robot,
                     const Pose2& drift, std::uint64_t seed, int cycle) {
  const CostMap& truth = gt.truth();
  const int w = truth.width();
  const double r = truth.resolution();
  // State-estimation error: the map's origin rotated about the robot and shifted.
  const Pose2 origin = gen::applyDrift(drift, robot, truth.origin());
  CostMap map = CostMap::create(w, truth.height(), r, origin).value();
  auto& out = map.mutableData();
  const auto& in = truth.data();
  for (std::size_t i = 0; i < in.size(); ++i) out[i] = in[i] == kLethalCost ? kFreeCost : in[i];
  const Pose2 local = toGridFrame(truth, robot);
  const auto cyc = static_cast<std::uint64_t>(cycle) + 1;

  auto paintLethal = [&](double x, double y, double radius) {  // on known cells only
    for (const auto& [i, cost] : gen::cellsWithin(map, x, y, radius)) {
      if (cost != kUnknownCost) out[i] = kLethalCost;
    }
  };

  // Costly areas: sometimes classified lethal as a whole, sometimes holding a phantom blob.
  for (std::size_t k = 0; k < gt.patches().size(); ++k) {
    const auto& piece = gt.patches()[k];
    Rng rng = Rng::derive(seed, 0xC0571000000ULL + k, cyc);
    if (rng.chance(p.vegetationLethal)) {
      for (std::uint32_t i : piece.cells) out[i] = kLethalCost;
    }
    if (rng.chance(p.phantomRate)) {
      const std::uint32_t i = piece.cells[rng.below(piece.cells.size())];
      paintLethal((static_cast<double>(i % w) + 0.5) * r, (static_cast<double>(i / w) + 0.5) * r,
                  rng.uniform(0.5, 1.2));
    }
  }

  // Obstacle pieces: detected or missed this cycle, their outline eroded or dilated.
  for (std::size_t k = 0; k < gt.obstacles().size(); ++k) {
    const auto& piece = gt.obstacles()[k];
    Rng rng = Rng::derive(seed, k + 1, cyc);
    const double delta = rng.normal(0.0, p.radiusSigma);  // m: > 0 dilates, < 0 erodes
    if (!rng.chance(p.obstacleDetection)) continue;
    if (delta < 0.0) {  // erosion: cells within -delta of the outline go, the core stays
      for (std::size_t j = 0; j < piece.cells.size(); ++j) {
        const bool eroded = piece.depth[j] <= -delta && piece.depth[j] < piece.maxDepth;
        if (!eroded) out[piece.cells[j]] = kLethalCost;
      }
      continue;
    }
    for (std::uint32_t i : piece.cells) out[i] = kLethalCost;
    // Dilation: the outline lies half a cell beyond the boundary cells' centres, so a neighbour
    // at distance d (cells) from a boundary cell turns lethal when d * r - r / 2 <= delta.
    if (delta < 0.5 * r) continue;
    const auto disc = discOffsets((delta + 0.5 * r) / r);
    for (std::uint32_t b : piece.boundary) {
      const int bx = static_cast<int>(b % w);
      const int by = static_cast<int>(b / w);
      for (const auto& [dx, dy] : disc) {
        const int nx = bx + dx;
        const int ny = by + dy;
        if (!truth.inBounds(nx, ny)) continue;
        const std::size_t n = static_cast<std::size_t>(ny) * w + nx;
        if (in[n] != kLethalCost && in[n] != kUnknownCost) out[n] = kLethalCost;
      }
    }
  }

  // Phantom blobs on free ground inside the sensed sector.
  if (p.freePhantomDensity > 0.0) {
    Rng rng = Rng::derive(seed, 0xF4A7703ULL, cyc);
    const double area = 0.5 * p.fieldOfView * p.sensorRange * p.sensorRange;
    const double expected = p.freePhantomDensity * area / 1000.0;
    int count = static_cast<int>(std::floor(expected));
    if (rng.chance(expected - count)) ++count;
    for (int n = 0; n < count; ++n) {
      const double d = p.sensorRange * std::sqrt(rng.uniform());
      const double a = local.yaw + rng.uniform(-0.5, 0.5) * p.fieldOfView;
      const double radius = rng.uniform(0.3, 0.8);
      const double x = local.x + d * std::cos(a);
      const double y = local.y + d * std::sin(a);
      for (const auto& [i, cost] : gen::cellsWithin(map, x, y, radius)) {
        if (in[i] != kUnknownCost && in[i] != kLethalCost) out[i] = kLethalCost;
      }
    }
  }

  // The robot stands on its footprint: its cells are ground (the truth's cost, 0 under obstacles).
  for (const auto& [i, cost] : gen::cellsWithin(map, local.x, local.y, p.footprintClear)) {
    out[i] = in[i] == kLethalCost ? kFreeCost : in[i];
  }
  gen::maskToSensor(map, p, local);
  return map;
}

}  // namespace hyposcope
