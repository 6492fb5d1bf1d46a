// Exact squared Euclidean distance transform on a grid (Felzenszwalb and Huttenlocher, "Distance
// Transforms of Sampled Functions"), in cell units. Plain IEEE arithmetic, so the same on every
// machine.
#pragma once

#include <vector>

namespace hyposcope::gen {

// grid: row-major w x h, 0 at the sites and +infinity elsewhere; on return each cell holds the
// squared distance (cells^2) to the nearest site, +infinity when there is no site at all.
void squaredDistanceTransform(std::vector<double>& grid, int w, int h);

}  // namespace hyposcope::gen
