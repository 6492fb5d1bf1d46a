// The perception model: what the robot's cost map looks like at one planning cycle.
#include <algorithm>
#include <cmath>

#include "hyposcope/gen/generator.hpp"
#include "hyposcope/base/rng.hpp"
#include "paint.hpp"

namespace hyposcope {

CostMap perceive(const Field& field, const PerceptionParams& p, const Pose2& robot,
                 const Pose2& drift, std::uint64_t seed, int cycle) {
  const CostMap& truth = field.truth;
  // State-estimation error: the whole map is rotated about the robot and shifted.
  const double c = std::cos(drift.yaw);
  const double s = std::sin(drift.yaw);
  Pose2 origin;
  origin.x = robot.x + c * (-robot.x) - s * (-robot.y) + drift.x;
  origin.y = robot.y + s * (-robot.x) + c * (-robot.y) + drift.y;
  origin.yaw = drift.yaw;
  CostMap map = CostMap::create(truth.width(), truth.height(), truth.resolution(), origin).value();
  gen::paintTerrain(map, field.params.terrainAmplitude, seed);
  // The ground under the robot, kept to be restored after the obstacles are painted.
  const std::vector<std::pair<std::size_t, std::uint8_t>> footprint =
      gen::cellsWithin(map, robot.x, robot.y, p.footprintClear);

  for (std::size_t i = 0; i < field.objects.size(); ++i) {
    const FieldObject& o = field.objects[i];
    Rng rng = Rng::derive(seed, i + 1, static_cast<std::uint64_t>(cycle) + 1);
    // Boundary erosion and dilation: the obstacle's outline differs slightly every cycle.
    const double radius = std::max(0.1, o.radius + rng.normal(0.0, p.radiusSigma));
    switch (o.kind) {
      case ObjectKind::Rock:
        if (rng.chance(p.rockDetection)) gen::paintDisc(map, o.x, o.y, radius, kLethalCost);
        break;
      case ObjectKind::Tree:
        if (rng.chance(p.treeDetection)) gen::paintDisc(map, o.x, o.y, radius, kLethalCost);
        break;
      case ObjectKind::Vegetation: {
        gen::paintDisc(map, o.x, o.y, radius, o.cost);
        // Vegetation sometimes classified lethal (its dense core) ...
        if (rng.chance(p.vegetationLethal))
          gen::paintDisc(map, o.x, o.y, radius * 0.5, kLethalCost);
        // ... and phantom lethal blobs inside it.
        if (rng.chance(p.phantomRate)) {
          const double a = rng.uniform(0.0, 2 * M_PI);
          const double d = rng.uniform(0.0, radius * 0.7);
          gen::paintDisc(map, o.x + d * std::cos(a), o.y + d * std::sin(a), rng.uniform(0.5, 1.2),
                         kLethalCost);
        }
        break;
      }
    }
  }

  for (const auto& [index, cost] : footprint) map.mutableData()[index] = cost;
  gen::maskToSensor(map, p, robot);
  return map;
}

}  // namespace hyposcope
