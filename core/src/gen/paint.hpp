// Rasterisation helpers for the generator: smooth terrain and discs painted into a CostMap's grid.
// Positions are in the grid's own frame (cell (0,0)'s corner at 0,0): map drift is applied
// afterwards by moving the map's origin, so the content moves with it.
#pragma once

#include <cstdint>

#include "hyposcope/cost_map.hpp"

namespace hyposcope::gen {

// Smooth terrain cost in 0..amplitude from a few seeded low-frequency waves.
void paintTerrain(CostMap& map, double amplitude, std::uint64_t seed);
// Paints a disc centred at (x, y); costs take the max (so lethal wins), unknown cells stay unknown.
void paintDisc(CostMap& map, double x, double y, double radius, std::uint8_t cost);

}  // namespace hyposcope::gen
