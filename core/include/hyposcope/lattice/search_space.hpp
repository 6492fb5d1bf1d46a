// The multi-world-hypothesis KEASL-style search space: lattice states, kinodynamic edges, their
// per-hypothesis validity and traversal time, the goal test and the heuristic. The search
// algorithms (ARA* and the five modes) see the world only through this class.
//
// Frame: the lattice is anchored at the start position, so lattice (0, 0) is the start exactly;
// world position of lattice (i, j) = start + (i, j) * spacing. Every hypothesis is resampled once
// at build time into a planning grid aligned with the lattice (resolution spacing / k, k integer),
// so every primitive's swath is a list of cell offsets: collision checking is a lookup.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "hyposcope/lattice/control_set.hpp"
#include "hyposcope/trace/events.hpp"
#include "hyposcope/lattice/planning_grid.hpp"
#include "hyposcope/problem/problem.hpp"

namespace hyposcope {

inline constexpr double kInfiniteCost = std::numeric_limits<double>::infinity();

// One generated edge from a state along one primitive to one end speed.
struct EdgeEval {
  LatticeState to;
  std::uint16_t primitive = 0;
  std::uint32_t validityMask = 0;  // bit h: the swath is collision-free in hypothesis h
  // bit h: collision-free AND kinodynamically feasible in h (duration[h] finite). An edge is usable
  // in hypothesis h exactly when this bit is set; validityMask alone ignores the speed limits.
  std::uint32_t feasibleMask = 0;
  // Traversal time in seconds in each hypothesis (terrain differs per map); kInfiniteCost where
  // the edge collides there or its speed change is infeasible there. With lattice.reverse it is
  // the edge's search cost: the time plus the reversing and cusp costs (docs/search_space.md).
  std::array<double, kMaxHypotheses> duration{};
  // OutsideMap when the swath leaves the planning grid; Kinodynamic when the speed change is
  // infeasible even on free terrain, or in every collision-free hypothesis; else Kept (the search
  // mode decides validity from validityMask / feasibleMask).
  EdgeVerdict verdict = EdgeVerdict::Kept;
  [[nodiscard]] bool usableIn(std::size_t h) const { return ((feasibleMask >> h) & 1u) != 0; }
};

// One edge usable in one hypothesis, with both ends: what searches inside a single hypothesis
// (reroutes, forwards or backwards from the goal region) need of an edge.
struct LatticeEdge {
  LatticeState from;
  LatticeState to;
  std::uint16_t primitive = 0;
  double duration = kInfiniteCost;  // s in that hypothesis
};

// Which hypotheses' free space the 2D heuristic may pass through.
enum class FreeSpace : std::uint8_t {
  Primary,      // SH: free in hypothesis 0
  Every,        // VEH: free in every hypothesis
  Any,          // PEH/GEH/GEGRH: free in at least one hypothesis
};

class SearchSpace {
 public:
  [[nodiscard]] static Result<SearchSpace> build(const Problem& problem);
  SearchSpace(SearchSpace&&) noexcept;
  SearchSpace& operator=(SearchSpace&&) noexcept;
  ~SearchSpace();

  [[nodiscard]] std::size_t numHypotheses() const;
  [[nodiscard]] const ControlSet& controlSet() const;
  [[nodiscard]] const LatticeParams& lattice() const;
  [[nodiscard]] const VehicleParams& vehicle() const;
  // The planning grid's geometry (resolution, extent, the cell of lattice (0, 0)).
  [[nodiscard]] const GridFrame& gridFrame() const;

  // The start snapped to the lattice: position exact, heading and speed to the nearest level.
  [[nodiscard]] LatticeState startState() const;
  // Bit h set when the vehicle footprint at s is collision-free in hypothesis h.
  [[nodiscard]] std::uint32_t stateValidityMask(const LatticeState& s) const;
  // Some lattice state inside the goal region is collision-free in the primary hypothesis.
  [[nodiscard]] bool goalReachableInPrimary() const;
  [[nodiscard]] bool isGoal(const LatticeState& s) const;

  // Builds the heuristic table for a free-space choice (a 2D Dijkstra from the goal region); call
  // before heuristic() with that choice. Preparing the same choice again is free.
  void prepareHeuristic(FreeSpace freeSpace);
  // Admissible lower bound on the traversal time from s to the goal region (docs/algorithms.md).
  // Without a prepared table it is the straight-line bound. +infinity when the goal cannot be
  // reached through that free space at all (so no path exists).
  [[nodiscard]] double heuristic(const LatticeState& s, FreeSpace freeSpace) const;
  // The same within one hypothesis (free = collision-free in h), for reroutes inside h.
  void prepareHeuristicFor(std::size_t hypothesis);
  [[nodiscard]] double heuristicIn(const LatticeState& s, std::size_t hypothesis) const;

  // Every edge out of s: one per primitive from s.heading and per end speed index (all of them,
  // including unusable ones with their verdict). Replaces the contents of out; allocates nothing
  // once out has capacity.
  void successors(const LatticeState& s, std::vector<EdgeEval>& out) const;
  // The edges out of s usable in hypothesis h (collision-free and feasible there), with their
  // duration in h: successors(s) with only bit h looked at, checking only h's map.
  void successorsIn(const LatticeState& s, std::size_t h, std::vector<LatticeEdge>& out) const;
  // The edges into t usable in hypothesis h: the inverse control set (every primitive ending at
  // t's heading, from every start speed), each checked exactly as the forward edge from its start
  // is (same swath, same speed profile, so the same duration successors gives it in h).
  void predecessorsIn(const LatticeState& t, std::size_t h, std::vector<LatticeEdge>& out) const;
  // What a hypothesis disputes (GEGRH's graph revision): planning-grid cells as linear indices
  // (GridFrame::index order), `marks` one byte per cell, costs as the effective layer holds them
  // (kBlockedCost = 254 for blocked).
  // The highest cost in h under the edge's swath from s along `primitive` (0 outside the grid).
  [[nodiscard]] std::uint8_t swathMaxCost(const LatticeState& s, std::uint16_t primitive, std::size_t h) const;
  // The cells of that swath whose cost in h is at least minCost (appended).
  void swathCellsAtLeast(const LatticeState& s, std::uint16_t primitive, std::size_t h, std::uint8_t minCost,
                         std::vector<std::size_t>& out) const;
  // Marks (sets to 1) every cell of cost >= minCost in h that is 8-connected to one of `seeds`
  // through such cells: the obstacle (minCost 254), or the slow ground, the seeds belong to.
  void markComponent(std::size_t h, const std::vector<std::size_t>& seeds, std::uint8_t minCost,
                     std::vector<std::uint8_t>& marks) const;
  // Whether a cell of the edge's swath is marked.
  [[nodiscard]] bool swathTouchesMarked(const LatticeState& s, std::uint16_t primitive,
                                        const std::vector<std::uint8_t>& marks) const;
  // Every lattice state inside the goal region, at every speed (the sources of a backward search).
  [[nodiscard]] std::vector<LatticeState> goalStates() const;
  // The single edge from s along primitive id to end speed index (used by reroutes and revision).
  [[nodiscard]] EdgeEval evaluate(const LatticeState& s, std::uint16_t primitive, std::uint8_t endSpeed) const;

  // World pose and speed of a lattice state.
  [[nodiscard]] Pose2 pose(const LatticeState& s) const;
  // Signed: negative while reversing, 0 at the standstill levels that reverse motion adds.
  [[nodiscard]] double speed(const LatticeState& s) const;
  // Speed indices: lattice.speedLevels, then with reverse motion the reverse levels and the two
  // standstill levels (after forward, after reverse motion); docs/search_space.md.
  [[nodiscard]] std::size_t speedLevelCount() const;
  // The state was reached in reverse (moving backwards, or stopped after doing so).
  [[nodiscard]] bool reversing(const LatticeState& s) const;
  // Dense poses along an edge with the speed profile used for its time in hypothesis h (one per
  // primitive sample; replaces out). Speeds are meaningful only where the edge is feasible in h,
  // and negative along a reverse primitive (a cusp is where the sign flips, through 0).
  void edgeTrajectory(const LatticeState& from, std::uint16_t primitive, std::uint8_t endSpeed,
                      std::size_t hypothesis, std::vector<TrajectoryPose>& out) const;

 private:
  SearchSpace();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hyposcope
