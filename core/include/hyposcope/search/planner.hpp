// One interface for the five search modes: Planner::solve(problem, stop, sink) -> SolveResult.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "hyposcope/trace/events.hpp"
#include "hyposcope/problem/problem.hpp"
#include "hyposcope/trace/trace_sink.hpp"

namespace hyposcope {

enum class SolveStatus {
  Optimal,                // epsilon reached 1.0 within the deadline
  TimeLimitWithSolution,  // the deadline passed; the best solution so far is returned
  TimeLimitNoSolution,    // the deadline passed before any solution
  NoPath,                 // the search space was exhausted without reaching the goal
  InvalidStart,           // the start footprint collides in the primary map, or lies outside it
  InvalidGoal,            // no collision-free lattice state in the goal region, or outside every map
  InvalidProblem,         // parameters rejected (empty control set, zero top speed, ...)
};
std::string_view solveStatusName(SolveStatus s);
[[nodiscard]] inline bool hasSolution(SolveStatus s) {
  return s == SolveStatus::Optimal || s == SolveStatus::TimeLimitWithSolution;
}

// When to stop: a wall-clock deadline (steady clock), an optional expansion budget and an optional
// flag another thread may set.
struct StopCondition {
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  std::uint64_t maxExpansions = 0;  // 0 = no budget
  const std::atomic<bool>* cancel = nullptr;

  [[nodiscard]] static StopCondition after(double seconds);
  [[nodiscard]] static StopCondition none() { return {}; }
};

struct SolveStats {
  std::uint64_t expansions = 0;         // main-search expansions
  std::uint64_t rerouteExpansions = 0;  // expansions inside reroute sub-searches
  std::uint64_t generated = 0;          // edges generated
  std::uint64_t reroutes = 0;
  std::uint64_t failedReroutes = 0;
  std::uint64_t revisions = 0;
  std::uint32_t iterations = 0;         // ARA* iterations started
  double planningTime = 0.0;            // s
  double timeToFirstSolution = -1.0;    // s, -1 when none
};

struct SolveResult {
  SolveStatus status = SolveStatus::NoPath;
  std::string message;                  // human-readable detail for the non-solution statuses
  std::vector<LatticeState> path;       // lattice states start .. goal (primary trajectory)
  std::vector<TrajectoryPose> trajectory;  // dense poses along the primary trajectory
  // s the robot drives along the primary trajectory; with lattice.reverse its cost, which adds the
  // reversing and cusp costs to the time (docs/search_space.md, "Reverse motion")
  double pathDuration = 0.0;
  double searchCost = 0.0;              // s, the cost the search optimised (mean over hypotheses)
  double epsilon = 0.0;                 // epsilon of the returned solution
  SolveStats stats;
};

class Planner {
 public:
  virtual ~Planner() = default;
  [[nodiscard]] virtual Mode mode() const = 0;
  // Plans with problem.planner's parameters (its mode field is ignored: the planner's mode wins).
  // sink may be nullptr (tracing off).
  virtual SolveResult solve(const Problem& problem, const StopCondition& stop, TraceSink* sink) = 0;
};

[[nodiscard]] std::unique_ptr<Planner> makePlanner(Mode mode);

}  // namespace hyposcope
