// hyposcope plan PROBLEM: plan one problem and print what happened.
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "args.hpp"
#include "commands.hpp"
#include "hyposcope/search/planner.hpp"
#include "hyposcope/problem/problem.hpp"
#include "trace_output.hpp"

namespace hyposcope::cli {

namespace {

constexpr const char* kHelp = R"(Usage: hyposcope plan PROBLEM [options]

Plans one problem file and prints status, path duration, planning time, expansions and the
epsilon reached.

Options:
  --mode M          sh | veh | peh | geh | gegrh (default: the problem's planner.mode)
  --time-limit S    wall-clock deadline in seconds (default: the problem's; 0 = none)
  --epsilon E       initial ARA* heuristic inflation (default: the problem's, 2.0)
  --hypotheses N    use only the newest N maps of the problem
  --trace FILE      record the search: FILE.jsonl writes one JSON object per event,
                    any other name writes a binary trace file (see docs/trace_format.md)
  --json            print the result, including the path, as JSON
  --help            this text
)";

nlohmann::json resultToJson(const Problem& problem, Mode mode, const SolveResult& r) {
  nlohmann::json j;
  j["problem"] = problem.name;
  j["mode"] = std::string(modeName(mode));
  j["hypotheses"] = problem.world.size();
  j["status"] = std::string(solveStatusName(r.status));
  if (!r.message.empty()) j["message"] = r.message;
  j["solved"] = hasSolution(r.status);
  j["path_duration"] = r.pathDuration;
  j["search_cost"] = r.searchCost;
  j["epsilon"] = r.epsilon;
  j["planning_time"] = r.stats.planningTime;
  j["time_to_first_solution"] = r.stats.timeToFirstSolution;
  j["expansions"] = r.stats.expansions;
  j["reroute_expansions"] = r.stats.rerouteExpansions;
  j["generated"] = r.stats.generated;
  j["reroutes"] = r.stats.reroutes;
  j["failed_reroutes"] = r.stats.failedReroutes;
  j["revisions"] = r.stats.revisions;
  j["iterations"] = r.stats.iterations;
  auto& path = j["path"] = nlohmann::json::array();
  for (const LatticeState& s : r.path) path.push_back({s.x, s.y, s.heading, s.speed});
  auto& traj = j["trajectory"] = nlohmann::json::array();
  for (const TrajectoryPose& p : r.trajectory) traj.push_back({p.x, p.y, p.heading, p.speed});
  return j;
}

}  // namespace

int runPlan(const Argv& argv) {
  Args args(argv, {"mode", "time-limit", "epsilon", "hypotheses", "trace"}, {"json"});
  if (args.help()) {
    std::cout << kHelp;
    return 0;
  }
  if (!args.ok()) return usageError("plan", args.error());
  if (args.positional().size() != 1) return usageError("plan", "expected exactly one PROBLEM file");

  auto problem = readProblem(args.positional()[0]);
  if (!problem.ok()) {
    std::cerr << "hyposcope plan: " << problem.error().message << "\n";
    return 1;
  }
  Problem& p = problem.value();
  if (auto m = args.get("mode")) {
    auto mode = parseMode(*m);
    if (!mode.ok()) return usageError("plan", mode.error().message);
    p.planner.mode = mode.value();
  }
  const auto timeLimit = args.number("time-limit");
  const auto epsilon = args.number("epsilon");
  const auto hyps = args.integer("hypotheses");
  if (!args.ok()) return usageError("plan", args.error());
  if (timeLimit) {
    if (*timeLimit < 0) return usageError("plan", "--time-limit must be >= 0");
    p.planner.timeLimit = *timeLimit;
  }
  if (epsilon) {
    if (*epsilon < 1.0) return usageError("plan", "--epsilon must be >= 1");
    p.planner.initialEpsilon = *epsilon;
  }
  if (hyps) {
    if (*hyps < 1 || static_cast<std::size_t>(*hyps) > p.world.size()) {
      return usageError("plan", "--hypotheses must be between 1 and " + std::to_string(p.world.size()) +
                                    " (the problem's map count)");
    }
    p.world = p.world.newest(static_cast<std::size_t>(*hyps));
    p.mapPaths.resize(static_cast<std::size_t>(*hyps));
  }

  std::unique_ptr<TraceSink> sink;
  if (auto traceFile = args.get("trace")) {
    auto s = openTraceOutput(*traceFile, p);
    if (!s.ok()) {
      std::cerr << "hyposcope plan: " << s.error().message << "\n";
      return 1;
    }
    sink = std::move(s.value());
  }

  auto planner = makePlanner(p.planner.mode);
  const SolveResult r = planner->solve(p, StopCondition::after(p.planner.timeLimit), sink.get());

  if (args.has("json")) {
    std::cout << resultToJson(p, p.planner.mode, r).dump(2) << "\n";
  } else {
    std::cout << std::fixed << std::setprecision(3);
    std::cout << "problem     " << p.name << " (" << p.world.size() << " hypotheses)\n"
              << "mode        " << modeName(p.planner.mode) << "\n"
              << "status      " << solveStatusName(r.status) << (r.message.empty() ? "" : " - " + r.message) << "\n";
    if (hasSolution(r.status)) {
      std::cout << "duration    " << r.pathDuration << " s (primary trajectory, " << r.path.size() << " states)\n"
                << "cost        " << r.searchCost << " s (the search's objective)\n"
                << "epsilon     " << r.epsilon << "\n";
    }
    std::cout << "planning    " << r.stats.planningTime << " s";
    if (r.stats.timeToFirstSolution >= 0) std::cout << " (first solution " << r.stats.timeToFirstSolution << " s)";
    std::cout << "\nexpansions  " << r.stats.expansions << " (+" << r.stats.rerouteExpansions << " in "
              << r.stats.reroutes << " reroutes, " << r.stats.failedReroutes << " failed; " << r.stats.revisions
              << " revisions; " << r.stats.iterations << " ARA* iterations)\n";
  }
  return hasSolution(r.status) ? 0 : 3;
}

}  // namespace hyposcope::cli
