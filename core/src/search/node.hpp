// A node of the recombinant search graph: one lattice state, its costs in every hypothesis,
// its back-pointer, and the per-hypothesis history the multi-hypothesis modes need.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "hyposcope/trace/events.hpp"
#include "hyposcope/lattice/lattice_state.hpp"
#include "hyposcope/world/world_stack.hpp"

namespace hyposcope::search {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

enum class NodeStatus : std::uint8_t { New, Open, Closed, Incons, Removed, Invalid };

struct Node {
  LatticeState state;
  double g = kInf;  // the search's cost: primary time (SH, VEH) or mean over hypotheses
  double h = 0.0;
  NodeId parent = kNoNode;
  std::uint16_t primitive = 0;      // primitive of the edge from parent
  std::uint32_t edgeMask = 0;       // validity mask of the edge from parent
  NodeStatus status = NodeStatus::New;
  bool isGoal = false;
  bool evaluated = false;           // goal node whose goal-edge cost has been updated
  // A goal node whose last evaluated path left no trajectory valid in the primary: the next path
  // that reaches it is taken whatever its cost (it is another way into the same goal state).
  bool dropped = false;
  std::int32_t goalRecord = -1;     // index of its evaluation (SearchGraph::goalRecords)
  std::array<double, kMaxHypotheses> gh{};  // g in each hypothesis
  // PEH: the node's history in hypothesis h attaches to hParent[h], through the plain edge from
  // parent (hSegment[h] < 0) or through reroute hSegment[h]. consistentMask bit h: the history
  // in h is collision-free; when clear, hDivergence[h] is the last node where it still was.
  std::array<NodeId, kMaxHypotheses> hParent{};
  std::array<std::int32_t, kMaxHypotheses> hSegment{};
  std::array<NodeId, kMaxHypotheses> hDivergence{};
  std::uint32_t consistentMask = 0;
};

// What a reroute produced: a path inside one hypothesis.
struct RerouteResult {
  bool success = false;
  double cost = 0.0;                    // seconds in the hypothesis
  std::vector<LatticeState> states;     // from .. end, lattice states
  std::vector<std::uint16_t> primitives;  // primitive into states[i] (i >= 1)
  std::vector<TrajectoryPose> trajectory;
  std::uint64_t expansions = 0;
  ContextId context = 0;
  NodeId fromNode = kNoNode;            // where it started (after any back-off)
  bool exhausted = false;               // failed having searched all it could reach, not out of budget
};

// A goal node's evaluation: per hypothesis, its cost and the trajectory the hypothesis would drive.
struct GoalRecord {
  std::array<double, kMaxHypotheses> cost{};
  std::array<bool, kMaxHypotheses> rerouted{};
  std::array<bool, kMaxHypotheses> failed{};
  std::vector<LatticeState> primaryStates;  // the primary hypothesis's lattice path, start .. goal
  std::vector<TrajectoryPose> primaryTrajectory;
  double primaryDuration = 0.0;
  bool primaryValid = false;
};

}  // namespace hyposcope::search
