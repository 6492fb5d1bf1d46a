// The ground-truth off-road field: rocks, tree clusters, lines of obstacles with choke points,
// costly vegetation and smooth terrain cost, plus the drive route through it.
#include <algorithm>
#include <cmath>

#include "hyposcope/generator.hpp"
#include "hyposcope/rng.hpp"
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

void addWall(const FieldParams& p, Rng& rng, std::vector<FieldObject>& out) {
  // A line of obstacle clusters roughly across the drive direction, with one or two gaps.
  const double x0 = rng.uniform(p.width * 0.25, p.width * 0.8);
  const double slope = rng.normal(0.0, 0.3);
  const int gaps = 1 + static_cast<int>(rng.below(2));
  std::vector<double> gapCentres;
  for (int g = 0; g < gaps; ++g) gapCentres.push_back(rng.uniform(p.height * 0.15, p.height * 0.85));
  for (double y = 0.0; y <= p.height; y += 0.9) {
    const bool inGap = std::any_of(gapCentres.begin(), gapCentres.end(),
                                   [&](double c) { return std::abs(y - c) < p.gapWidth / 2 + 0.8; });
    if (inGap) continue;
    FieldObject o;
    o.kind = rng.chance(0.6) ? ObjectKind::Tree : ObjectKind::Rock;
    o.x = x0 + slope * (y - p.height / 2) + rng.normal(0.0, 0.35);
    o.y = y + rng.normal(0.0, 0.2);
    o.radius = rng.uniform(0.45, 0.9);
    out.push_back(o);
  }
  // Vegetation right beside a gap: the place where perception disagrees most.
  for (double c : gapCentres) {
    if (!rng.chance(0.7)) continue;
    FieldObject v;
    v.kind = ObjectKind::Vegetation;
    v.x = x0 + slope * (c - p.height / 2) + rng.normal(0.0, 1.0);
    v.y = c + rng.normal(0.0, 1.0);
    v.radius = rng.uniform(1.5, 3.0);
    v.cost = static_cast<std::uint8_t>(rng.uniform(90, 170));
    out.push_back(v);
  }
}

}  // namespace

Field generateField(const FieldParams& p, std::uint64_t seed) {
  Rng rng = Rng::derive(seed, 0xF1E1D);
  Field field;
  field.params = p;
  field.route = makeRoute(p, rng);
  auto& objs = field.objects;
  for (int i = 0; i < p.rockCount; ++i) {
    objs.push_back({ObjectKind::Rock, rng.uniform(0, p.width), rng.uniform(0, p.height), rng.uniform(0.4, 1.4),
                    kLethalCost});
  }
  for (int c = 0; c < p.treeClusters; ++c) {
    const double cx = rng.uniform(0, p.width);
    const double cy = rng.uniform(0, p.height);
    const int n = 4 + static_cast<int>(rng.below(9));
    for (int i = 0; i < n; ++i) {
      objs.push_back({ObjectKind::Tree, cx + rng.normal(0.0, 2.5), cy + rng.normal(0.0, 2.5), rng.uniform(0.3, 0.8),
                      kLethalCost});
    }
  }
  for (int w = 0; w < p.walls; ++w) addWall(p, rng, objs);
  for (int i = 0; i < p.vegetationPatches; ++i) {
    objs.push_back({ObjectKind::Vegetation, rng.uniform(0, p.width), rng.uniform(0, p.height), rng.uniform(2.0, 6.0),
                    static_cast<std::uint8_t>(rng.uniform(80, 200))});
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
