// SearchSpace's private state, shared by search_space.cpp (build, states, heuristic) and
// search_space_edges.cpp (successors, evaluate, trajectories).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "hyposcope/lattice/kinodynamics.hpp"
#include "hyposcope/lattice/planning_grid.hpp"
#include "hyposcope/lattice/search_space.hpp"
#include "hyposcope/lattice/swath.hpp"

namespace hyposcope {

// Everything precomputed for one primitive on this search space's grid.
struct PrimitiveData {
  std::vector<std::int32_t> cells;    // swath as linear offsets from the start cell
  std::vector<std::int32_t> centres;  // the sample centre cells only (the cheap pre-check)
  std::int32_t minDx = 0, maxDx = 0, minDy = 0, maxDy = 0;
  bool reverse = false;  // the primitive is driven backwards
  ProfileInputs profile;
  // Kinematics on free terrain (terrain cap = maxSpeed), index v0 * levels + v1. A tighter
  // terrain cap leaves a feasible result unchanged when its maxSpeed is within the cap, and can
  // never make an infeasible one feasible.
  std::vector<EdgeKinematics> freeTerrain;
  // Durations under a tighter terrain cap, by ((v0 * levels + v1) * kCappedCosts + maxCost):
  // NaN until first needed, +infinity when infeasible. Filled lazily by const queries, so one
  // search space must not be queried from two threads at once.
  mutable std::vector<double> capped;
};
inline constexpr std::size_t kCappedCosts = 254;  // traversable costs 0..253

// Swaths cached per (primitive, grid resolution): one grid per search space, so one table.
struct SwathTable {
  double resolution = 0.0;
  std::vector<Swath> swaths;  // by primitive id
};

struct FootprintData {
  std::vector<std::int32_t> cells;
  std::int32_t minDx = 0, maxDx = 0, minDy = 0, maxDy = 0;
};

// What a speed index means (docs/search_space.md, "Reverse motion"): moving forward or in reverse
// at a level, or at standstill, remembering the direction of the last motion (for the cusp cost).
enum class Gear : std::uint8_t { Forward, Reverse, StoppedForward, StoppedReverse };

// The data lives in a namespace-level struct so that helpers in the .cpp files can take it.
struct SearchSpaceState {
  VehicleParams vehicle;
  VehicleParams reverseVehicle;  // vehicle with maxSpeed = maxReverseSpeed: reverse edges' limits
  LatticeParams lattice;
  // By speed index: the signed speed (m/s, negative in reverse) and its gear. Without reverse
  // motion exactly lattice.speedLevels, all Forward; with it, then the reverse levels, then the two
  // standstill levels (kept last so forward indices do not move).
  std::vector<double> speedTable;
  std::vector<Gear> gears;
  PlannerParams planner;
  GoalRegion goal;
  StartState start;
  ControlSet controls;
  GridFrame frame;
  std::vector<std::vector<std::uint8_t>> effective;  // per hypothesis, 0..253 or kBlockedCost
  SwathTable swathTable;
  std::vector<PrimitiveData> primitives;             // by primitive id
  std::array<FootprintData, kNumHeadings> footprints;
  LatticeState startState;
  std::array<std::vector<std::uint32_t>, 3> freeSpaceSteps;     // by FreeSpace, empty until prepared
  std::vector<std::vector<std::uint32_t>> hypothesisSteps;      // by hypothesis, empty until prepared

  [[nodiscard]] std::size_t levels() const { return speedTable.size(); }
  [[nodiscard]] double speedOf(std::size_t index) const { return std::abs(speedTable[index]); }
  [[nodiscard]] const VehicleParams& vehicleFor(bool reverse) const { return reverse ? reverseVehicle : vehicle; }
  // Whether a primitive driven `reverse` (or not) may go from speed index v0 to v1: it starts in
  // its own direction or at standstill and ends in its own direction or stopped after it.
  [[nodiscard]] bool canStart(bool reverse, std::size_t v0) const {
    return gears[v0] != (reverse ? Gear::Forward : Gear::Reverse);
  }
  [[nodiscard]] bool canEnd(bool reverse, std::size_t v1) const {
    const Gear b = gears[v1];
    return reverse ? b == Gear::Reverse || b == Gear::StoppedReverse : b == Gear::Forward || b == Gear::StoppedForward;
  }
  [[nodiscard]] bool compatible(bool reverse, std::size_t v0, std::size_t v1) const {
    return canStart(reverse, v0) && canEnd(reverse, v1);
  }
  // The search cost of an edge that takes `time` seconds: the time, plus with reverse motion the
  // reversing surcharge and the cusp cost when the edge leaves standstill the other way.
  [[nodiscard]] double edgeCost(bool reverse, std::size_t v0, double time) const {
    if (!lattice.reverse) return time;
    const bool cusp = reverse ? gears[v0] == Gear::StoppedForward : gears[v0] == Gear::StoppedReverse;
    return time + (reverse ? lattice.reverseTimeCost * time : 0.0) + (cusp ? lattice.directionChangeCost : 0.0);
  }
  // Linear index of the cell of a lattice position, or nullopt outside the grid.
  [[nodiscard]] std::optional<std::size_t> cellOf(const LatticeState& s) const;
  [[nodiscard]] bool boxInside(const CellIndex& c, std::int32_t minDx, std::int32_t maxDx, std::int32_t minDy,
                               std::int32_t maxDy) const {
    return c.x + minDx >= 0 && c.y + minDy >= 0 && c.x + maxDx < frame.width && c.y + maxDy < frame.height;
  }
  [[nodiscard]] CellIndex latticeCell(const LatticeState& s) const { return frame.latticeToCell(s.x, s.y); }
  [[nodiscard]] double heuristicFromSteps(const LatticeState& s, const std::vector<std::uint32_t>& steps) const;
  [[nodiscard]] std::vector<std::uint8_t> freeMask(FreeSpace fs) const;
};

struct SearchSpace::Impl : SearchSpaceState {};

}  // namespace hyposcope
