// Rasterisation helpers for the generator: smooth terrain and discs painted into a CostMap's grid.
// Positions are in the grid's own frame (cell (0,0)'s corner at 0,0): map drift is applied
// afterwards by moving the map's origin, so the content moves with it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "hyposcope/world/cost_map.hpp"
#include "hyposcope/gen/generator.hpp"

namespace hyposcope::gen {

// Smooth terrain cost in 0..amplitude from a few seeded low-frequency waves.
void paintTerrain(CostMap& map, double amplitude, std::uint64_t seed);
// Paints a disc centred at (x, y); costs take the max (so lethal wins), unknown cells stay unknown.
void paintDisc(CostMap& map, double x, double y, double radius, std::uint8_t cost);
// (cell index, cost) of every cell whose centre lies within radius of (x, y); none for radius <= 0.
[[nodiscard]] std::vector<std::pair<std::size_t, std::uint8_t>> cellsWithin(const CostMap& map,
                                                                            double x, double y,
                                                                            double radius);
// Sets every cell outside the sensor's range and field of view around `robot` to unknown (cells
// within 2 m of the robot count as seen whatever their bearing).
void maskToSensor(CostMap& map, const PerceptionParams& params, const Pose2& robot);

}  // namespace hyposcope::gen
