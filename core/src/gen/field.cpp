// The ground-truth off-road field: rocks, tree clusters, lines of obstacles with choke points,
// costly vegetation and smooth terrain cost, plus the drive route through it.
#include <algorithm>
#include <cmath>

#include "hyposcope/gen/generator.hpp"
#include "hyposcope/base/rng.hpp"
#include "paint.hpp"

namespace hyposcope {

namespace {

std::vector<std::array<double, 2>> makeRoute(const FieldParams& p, Rng& rng) {
  // A smooth wander from the left edge toward the right, kept inside the field.
  std::vector<std::array<double, 2>> route;
  double x = 6.0;
  double y = p.height * rng.uniform(0.35, 0.65);
  double heading = rng.normal(0.0, 0.2);
  const double step = 1.0;
  while (x < p.width - 6.0 && route.size() < 10000) {
    route.push_back({x, y});
    heading += rng.normal(0.0, 0.08);
    heading = std::clamp(heading, -0.7, 0.7);
    if (y < p.height * 0.2) heading = std::max(heading, 0.1);
    if (y > p.height * 0.8) heading = std::min(heading, -0.1);
    x += step * std::cos(heading);
    y += step * std::sin(heading);
  }
  return route;
}

// A line of obstacles roughly across the drive direction, x = x0 + slope * (y - height / 2),
// with one or two gaps.
struct Wall {
  double x0 = 0.0;
  double slope = 0.0;
  std::vector<double> gapCentres;  // y of each gap
  [[nodiscard]] double xAt(double y, double height) const { return x0 + slope * (y - height / 2); }
};

Wall drawWall(const FieldParams& p, Rng& rng) {
  Wall w;
  w.x0 = rng.uniform(p.width * 0.25, p.width * 0.8);
  w.slope = rng.normal(0.0, 0.3);
  const int gaps = 1 + static_cast<int>(rng.below(2));
  for (int g = 0; g < gaps; ++g)
    w.gapCentres.push_back(rng.uniform(p.height * 0.15, p.height * 0.85));
  return w;
}

void addWallObjects(const FieldParams& p, const Wall& wall, Rng& rng,
                    std::vector<FieldObject>& out) {
  for (double y = 0.0; y <= p.height; y += 0.9) {
    const bool inGap = std::any_of(wall.gapCentres.begin(), wall.gapCentres.end(), [&](double c) {
      return std::abs(y - c) < p.gapWidth / 2 + 0.8;
    });
    if (inGap) continue;
    FieldObject o;
    o.kind = rng.chance(0.6) ? ObjectKind::Tree : ObjectKind::Rock;
    o.x = wall.xAt(y, p.height) + rng.normal(0.0, 0.35);
    o.y = y + rng.normal(0.0, 0.2);
    o.radius = rng.uniform(0.45, 0.9);
    out.push_back(o);
  }
  // Vegetation right beside a gap: the place where perception disagrees most.
  for (double c : wall.gapCentres) {
    if (!rng.chance(0.7)) continue;
    FieldObject v;
    v.kind = ObjectKind::Vegetation;
    v.x = wall.xAt(c, p.height) + rng.normal(0.0, 1.0);
    v.y = c + rng.normal(0.0, 1.0);
    v.radius = rng.uniform(1.5, 3.0);
    v.cost = static_cast<std::uint8_t>(rng.uniform(90, 170));
    out.push_back(v);
  }
}

// The same wander, steered through a gap of each wall it meets: from 40 m before a wall the
// heading turns toward the gap nearest the route (a quarter of the difference per metre).
std::vector<std::array<double, 2>> makeRouteThroughGaps(const FieldParams& p,
                                                        const std::vector<Wall>& walls, Rng& rng) {
  std::vector<std::array<double, 2>> route;
  double x = 6.0;
  double y = p.height * rng.uniform(0.35, 0.65);
  double heading = rng.normal(0.0, 0.2);
  while (x < p.width - 6.0 && route.size() < 10000) {
    route.push_back({x, y});
    const Wall* next = nullptr;
    double nextX = 0.0;
    for (const Wall& w : walls) {
      const double wx = w.xAt(y, p.height);
      if (wx > x + 1.0 && wx < x + 40.0 && (!next || wx < nextX)) {
        next = &w;
        nextX = wx;
      }
    }
    if (next) {
      double gy = next->gapCentres.front();
      for (double c : next->gapCentres) gy = std::abs(c - y) < std::abs(gy - y) ? c : gy;
      const double desired = std::atan2(gy - y, next->xAt(gy, p.height) - x);
      heading += 0.25 * std::clamp(desired - heading, -1.0, 1.0);
    }
    heading += rng.normal(0.0, 0.08);
    heading = std::clamp(heading, -1.0, 1.0);
    if (y < p.height * 0.1) heading = std::max(heading, 0.1);
    if (y > p.height * 0.9) heading = std::min(heading, -0.1);
    x += std::cos(heading);
    y += std::sin(heading);
  }
  return route;
}

}  // namespace

Field generateField(const FieldParams& p, std::uint64_t seed) {
  Rng rng = Rng::derive(seed, 0xF1E1D);
  Field field;
  field.params = p;
  // With routeThroughGaps the walls' lines and gaps are drawn first (from their own stream) so the
  // route can aim at them; otherwise each wall is drawn where its objects are, in the original
  // order.
  std::vector<Wall> walls;
  if (p.routeThroughGaps) {
    Rng wallRng = Rng::derive(seed, 0x6A95);
    for (int w = 0; w < p.walls; ++w) walls.push_back(drawWall(p, wallRng));
    field.route = makeRouteThroughGaps(p, walls, rng);
  } else {
    field.route = makeRoute(p, rng);
  }
  auto& objs = field.objects;
  for (int i = 0; i < p.rockCount; ++i) {
    objs.push_back({ObjectKind::Rock, rng.uniform(0, p.width), rng.uniform(0, p.height),
                    rng.uniform(0.4, 1.4), kLethalCost});
  }
  for (int c = 0; c < p.treeClusters; ++c) {
    const double cx = rng.uniform(0, p.width);
    const double cy = rng.uniform(0, p.height);
    const int n = 4 + static_cast<int>(rng.below(9));
    for (int i = 0; i < n; ++i) {
      objs.push_back({ObjectKind::Tree, cx + rng.normal(0.0, 2.5), cy + rng.normal(0.0, 2.5),
                      rng.uniform(0.3, 0.8), kLethalCost});
    }
  }
  for (int w = 0; w < p.walls; ++w) {
    if (p.routeThroughGaps) {
      addWallObjects(p, walls[static_cast<std::size_t>(w)], rng, objs);
    } else {
      addWallObjects(p, drawWall(p, rng), rng, objs);
    }
  }
  for (int i = 0; i < p.vegetationPatches; ++i) {
    objs.push_back({ObjectKind::Vegetation, rng.uniform(0, p.width), rng.uniform(0, p.height),
                    rng.uniform(2.0, 6.0), static_cast<std::uint8_t>(rng.uniform(80, 200))});
  }
  // Keep the drive itself drivable: no lethal object within clearRadius of the route.
  std::erase_if(objs, [&](const FieldObject& o) {
    if (o.kind == ObjectKind::Vegetation) return false;
    for (const auto& w : field.route) {
      if (std::hypot(o.x - w[0], o.y - w[1]) < p.clearRadius + o.radius) return true;
    }
    return false;
  });

  const int cw = static_cast<int>(std::lround(p.width / p.resolution));
  const int ch = static_cast<int>(std::lround(p.height / p.resolution));
  field.truth = CostMap::create(cw, ch, p.resolution, {}).value();
  gen::paintTerrain(field.truth, p.terrainAmplitude, seed);
  for (const auto& o : objs) gen::paintDisc(field.truth, o.x, o.y, o.radius, o.cost);
  return field;
}

}  // namespace hyposcope
