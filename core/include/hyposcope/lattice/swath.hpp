// Swaths: the planning-grid cells a primitive's vehicle footprint sweeps, as offsets from the
// start cell. The lattice position of the start is the centre of the start cell (planning_grid.hpp),
// so a swath depends only on (primitive, grid resolution) and is computed once per search space.
//
// A cell belongs to the footprint of a pose when its square and the footprint rectangle (length x
// width, centred on the pose, long side along the heading) overlap with positive area; the cell
// containing the pose itself is always included. The swath is the union over all samples.
#pragma once

#include <compare>
#include <cstdint>
#include <vector>

#include "hyposcope/lattice/control_set.hpp"
#include "hyposcope/problem/params.hpp"

namespace hyposcope {

struct CellOffset {
  std::int32_t dx = 0;
  std::int32_t dy = 0;
  auto operator<=>(const CellOffset&) const = default;  // row-major order (dy, then dx) is below
};
[[nodiscard]] inline bool rowMajorLess(const CellOffset& a, const CellOffset& b) {
  return a.dy != b.dy ? a.dy < b.dy : a.dx < b.dx;
}

// The cells of one footprint rectangle at (x, y, heading), positions in metres relative to the
// centre of cell (0, 0), appended to out (unsorted, may repeat).
void appendFootprintCells(double x, double y, double heading, double length, double width, double resolution,
                          std::vector<CellOffset>& out);
// The cell containing a point given in metres relative to the centre of cell (0, 0).
[[nodiscard]] CellOffset cellOf(double x, double y, double resolution);

struct Swath {
  std::vector<CellOffset> cells;    // sorted row-major, unique, includes every centre cell
  std::vector<CellOffset> centres;  // the cells containing the samples' centres, sorted, unique
  std::int32_t minDx = 0, maxDx = 0, minDy = 0, maxDy = 0;  // bounding box of cells
};
[[nodiscard]] Swath computeSwath(const Primitive& primitive, const VehicleParams& vehicle, double resolution);
// The swath rotated by quarterTurns * 90 degrees counter-clockwise about the start cell's centre:
// the exact swath of the rotated primitive (the grid is symmetric about that centre), up to
// rectangle edges lying exactly on cell borders.
[[nodiscard]] Swath rotateSwath(const Swath& swath, int quarterTurns);
// The footprint of a single pose at the centre of cell (0, 0), sorted and unique.
[[nodiscard]] Swath computeFootprint(double heading, const VehicleParams& vehicle, double resolution);

}  // namespace hyposcope
