#include "hyposcope/search/planner.hpp"

#include <cmath>

#include "emitter.hpp"
#include "engine.hpp"
#include "hyposcope/lattice/search_space.hpp"

namespace hyposcope {

std::string_view solveStatusName(SolveStatus s) {
  switch (s) {
    case SolveStatus::Optimal: return "optimal";
    case SolveStatus::TimeLimitWithSolution: return "time_limit_with_solution";
    case SolveStatus::TimeLimitNoSolution: return "time_limit_no_solution";
    case SolveStatus::NoPath: return "no_path";
    case SolveStatus::InvalidStart: return "invalid_start";
    case SolveStatus::InvalidGoal: return "invalid_goal";
    case SolveStatus::InvalidProblem: return "invalid_problem";
  }
  return "?";
}

StopCondition StopCondition::after(double seconds) {
  StopCondition s;
  if (seconds > 0.0 && std::isfinite(seconds)) {
    s.deadline = std::chrono::steady_clock::now() +
                 std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
  }
  return s;
}

namespace {

class LatticePlanner final : public Planner {
 public:
  explicit LatticePlanner(Mode mode) : mode_(mode) {}
  [[nodiscard]] Mode mode() const override { return mode_; }

  SolveResult solve(const Problem& problem, const StopCondition& stop, TraceSink* sink) override {
    const auto t0 = std::chrono::steady_clock::now();
    search::Emitter emitter(sink, t0);
    SolveResult result;
    auto invalid = [&](SolveStatus status, std::string message) {
      result.status = status;
      result.message = std::move(message);
      result.stats.planningTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (emitter.on()) {
        emitter.emit(0, SearchFinished{FinishReason::Invalid, 0, result.stats.planningTime, 0.0, false});
      }
      if (sink) sink->finish();
      return result;
    };

    PlannerParams params = problem.planner;
    params.mode = mode_;
    if (auto v = validate(params); !v.ok()) return invalid(SolveStatus::InvalidProblem, v.error().message);
    if (!problem.world.insideAny(problem.goal.x, problem.goal.y)) {
      return invalid(SolveStatus::InvalidGoal, "the goal lies outside every map");
    }
    Problem p = problem;
    p.planner = params;
    auto space = SearchSpace::build(p);
    if (!space.ok()) return invalid(SolveStatus::InvalidProblem, space.error().message);
    const LatticeState start = space->startState();
    if (!(space->stateValidityMask(start) & 1u)) {
      return invalid(SolveStatus::InvalidStart, "the start footprint collides in the primary map or lies outside it");
    }
    if (!space->goalReachableInPrimary()) {
      return invalid(SolveStatus::InvalidGoal, "no collision-free lattice state lies inside the goal region");
    }
    if (space->isGoal(start)) {
      result.status = SolveStatus::Optimal;
      result.path = {start};
      result.epsilon = 1.0;
      result.stats.planningTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (emitter.on()) {
        emitter.emit(0, SearchStarted{mode_, static_cast<std::uint32_t>(space->numHypotheses()), 0, start, 1.0,
                                      params.timeLimit});
        emitter.emit(0, SearchFinished{FinishReason::Optimal, 0, result.stats.planningTime, 1.0, true});
      }
      if (sink) sink->finish();
      return result;
    }
    search::Engine engine(*space, mode_, params, stop, emitter, t0);
    result = engine.run();
    if (sink) sink->finish();
    return result;
  }

 private:
  Mode mode_;
};

}  // namespace

std::unique_ptr<Planner> makePlanner(Mode mode) { return std::make_unique<LatticePlanner>(mode); }

}  // namespace hyposcope
