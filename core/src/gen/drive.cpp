#include "drive.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "base/json_io.hpp"
#include "hyposcope/world/map_io.hpp"
#include "hyposcope/search/planner.hpp"
#include "hyposcope/base/rng.hpp"
#include "hyposcope/lattice/search_space.hpp"

namespace hyposcope::gen {

Pose2 alongRoute(const Route& route, double s) {
  double acc = 0.0;
  for (std::size_t i = 1; i < route.size(); ++i) {
    const double dx = route[i][0] - route[i - 1][0];
    const double dy = route[i][1] - route[i - 1][1];
    const double len = std::hypot(dx, dy);
    if (acc + len >= s || i + 1 == route.size()) {
      const double t = len > 0 ? std::clamp((s - acc) / len, 0.0, 1.0) : 0.0;
      return {route[i - 1][0] + t * dx, route[i - 1][1] + t * dy, std::atan2(dy, dx)};
    }
    acc += len;
  }
  return {route.front()[0], route.front()[1], 0.0};
}

double routeLength(const Route& route) {
  double acc = 0.0;
  for (std::size_t i = 1; i < route.size(); ++i) {
    acc += std::hypot(route[i][0] - route[i - 1][0], route[i][1] - route[i - 1][1]);
  }
  return acc;
}

Pose2 applyDrift(const Pose2& drift, const Pose2& about, const Pose2& p) {
  const double c = std::cos(drift.yaw);
  const double s = std::sin(drift.yaw);
  const double dx = p.x - about.x;
  const double dy = p.y - about.y;
  return {about.x + c * dx - s * dy + drift.x, about.y + s * dx + c * dy + drift.y,
          p.yaw + drift.yaw};
}

std::string cycleName(int drive, int cycle) {
  std::ostringstream os;
  os << "d" << std::setw(2) << std::setfill('0') << drive << "_c" << std::setw(2)
     << std::setfill('0') << cycle;
  return os.str();
}

DriftBias drawDriftBias(std::uint64_t seed) {
  // Its own stream: the random walk's draws, and so every dataset made without bias, stay as
  // they were before the bias existed.
  Rng rng = Rng::derive(seed, 0xB1A5);
  DriftBias b;
  b.shiftSign = rng.chance(0.5) ? 1.0 : -1.0;
  b.rotationSign = rng.chance(0.5) ? 1.0 : -1.0;
  return b;
}

void stepDrift(const PerceptionParams& p, Rng& walk, const DriftBias& bias, double heading,
               Pose2& drift) {
  drift.x += walk.normal(0.0, p.shiftSigma);
  drift.y += walk.normal(0.0, p.shiftSigma);
  drift.yaw += walk.normal(0.0, p.rotationSigma);
  if (p.biasShift != 0.0) {
    drift.x += bias.shiftSign * p.biasShift * std::cos(heading);
    drift.y += bias.shiftSign * p.biasShift * std::sin(heading);
  }
  if (p.biasRotation != 0.0) drift.yaw += bias.rotationSign * p.biasRotation;
}

std::vector<DriveCycle> planDrive(const Route& route, const GeneratorParams& params,
                                  std::uint64_t driveSeed) {
  const double length = routeLength(route);
  Rng driftRng = Rng::derive(driveSeed, 0xD21F7);
  const DriftBias bias = drawDriftBias(driveSeed);
  Pose2 drift;
  std::vector<DriveCycle> out;
  for (int c = 0; c < params.drive.cycles; ++c) {
    const double s = params.drive.firstCycleAt + c * params.drive.cycleSpacing;
    if (s > length - params.drive.goalAheadMin) break;
    const Pose2 robot = alongRoute(route, s);
    // State estimation drifts between cycles: a random walk, plus the bias when set.
    if (c > 0) stepDrift(params.perception, driftRng, bias, robot.yaw, drift);
    out.push_back({robot, drift, s});
  }
  return out;
}

Validity validInMap(const Problem& problem, const CostMap& map, std::string& why) {
  Problem p = problem;
  auto world = WorldStack::create({map});
  if (!world.ok()) {
    why = world.error().message;
    return Validity::BadStart;
  }
  p.world = std::move(world).value();
  if (!p.world.insideAny(p.goal.x, p.goal.y)) {
    why = "the goal lies outside the primary map";
    return Validity::BadGoal;
  }
  auto space = SearchSpace::build(p);
  if (!space.ok()) {
    why = space.error().message;
    return Validity::BadStart;
  }
  if (!(space->stateValidityMask(space->startState()) & 1u)) {
    why = "the start footprint collides in the primary map";
    return Validity::BadStart;
  }
  if (!space->goalReachableInPrimary()) {
    why = "no collision-free lattice state in the goal region of the primary map";
    return Validity::BadGoal;
  }
  // The robot must be able to move: some edge out of the start is usable in the primary map
  // (a phantom just ahead, inside the stopping distance, leaves none).
  std::vector<EdgeEval> edges;
  space->successors(space->startState(), edges);
  if (std::none_of(edges.begin(), edges.end(), [](const EdgeEval& e) { return e.usableIn(0); })) {
    why =
        "no edge out of the start is usable in the primary map (an obstacle within stopping "
        "distance)";
    return Validity::BadStart;
  }
  // And the goal region must be connected to the start through the primary map's free space
  // (the planner's own 2D reachability bound; kinodynamic solvability is not checked).
  space->prepareHeuristic(FreeSpace::Primary);
  if (!std::isfinite(space->heuristic(space->startState(), FreeSpace::Primary))) {
    why = "the goal region is not connected to the start through the primary map's free space";
    return Validity::BadGoal;
  }
  // Last, the lattice search itself in the primary map, with a fixed expansion budget (so the
  // verdict is the same on every machine): a problem whose search space is exhausted has no path.
  // A search that runs out of budget is kept (it is only slow).
  StopCondition stop;
  stop.maxExpansions = kSolvableBudget;
  const SolveResult r = makePlanner(Mode::SH)->solve(p, stop, nullptr);
  if (r.status == SolveStatus::NoPath) {
    why = "the lattice search in the primary map is exhausted after " +
          std::to_string(r.stats.expansions) +
          " expansions: the vehicle cannot get from the start to the goal";
    return Validity::BadStart;
  }
  return Validity::Valid;
}

std::optional<Problem> makeDriveProblem(const GeneratorParams& params, const Route& route,
                                        const std::vector<DriveCycle>& cycles, int k,
                                        double goalAhead, const CostMap& primary,
                                        const std::vector<std::string>& mapPaths,
                                        std::string& why) {
  const DriveCycle& now = cycles[static_cast<std::size_t>(k)];
  const double length = routeLength(route);
  Problem p;
  p.mapPaths = mapPaths;
  p.vehicle = params.vehicle;
  p.lattice = params.lattice;
  // Start and goal in the newest map's frame (the robot's belief at cycle k).
  const Pose2 start = applyDrift(now.drift, now.robot, now.robot);
  p.start = {start.x, start.y, start.yaw, params.drive.startSpeed};
  p.goal.positionTolerance = params.drive.goalTolerance;
  const double lo = now.s + params.drive.goalAheadMin;
  const double hi = std::min(now.s + params.drive.goalAheadMax, length);
  const double s0 = std::min(now.s + goalAhead, length);
  bool first = true;
  for (int step = 0; step <= 2 * static_cast<int>(std::ceil(hi - lo)) + 2; ++step) {
    // 0, +1, -1, +2, -2, ... metres from the drawn goal, inside [lo, hi].
    const double offset = (step % 2 == 1 ? 1.0 : -1.0) * static_cast<double>((step + 1) / 2);
    const double s = s0 + offset;
    if (step > 0 && (s < lo - 1e-9 || s > hi + 1e-9)) continue;
    const Pose2 goal = applyDrift(now.drift, now.robot, alongRoute(route, s));
    p.goal.x = goal.x;
    p.goal.y = goal.y;
    std::string reason;
    const Validity v = validInMap(p, primary, reason);
    if (v == Validity::Valid) return p;
    if (first) why = reason;
    first = false;
    if (v == Validity::BadStart) return std::nullopt;  // moving the goal cannot fix the start
  }
  return std::nullopt;
}

Result<void> writeDriveProblems(const GeneratorParams& params, const Route& route,
                                const std::vector<DriveCycle>& cycles, int drive,
                                std::uint64_t driveSeed,
                                const std::function<CostMap(int)>& perceiveCycle,
                                const GenerateOptions& options, const std::filesystem::path& folder,
                                MapWriter& maps, DatasetIndex& index, DriveTally& tally) {
  const int hyps = params.drive.hypotheses;
  std::vector<CostMap> perceived(cycles.size());
  auto mapOf = [&](int c) -> const CostMap& {
    auto& m = perceived[static_cast<std::size_t>(c)];
    if (m.empty()) m = perceiveCycle(c);
    return m;
  };
  Rng goalRng = Rng::derive(driveSeed, 0x60A1);
  for (int k = hyps - 1; k < static_cast<int>(cycles.size()); ++k) {
    if (options.only.empty() && params.maxProblems > 0 && tally.problems >= params.maxProblems)
      break;
    const double ahead = goalRng.uniform(params.drive.goalAheadMin, params.drive.goalAheadMax);
    const std::string id = cycleName(drive, k);
    if (!options.only.empty() && !options.only.count(id)) continue;
    std::vector<std::string> paths;
    paths.reserve(static_cast<std::size_t>(hyps));
    for (int h = 0; h < hyps; ++h) paths.push_back("maps/" + cycleName(drive, k - h) + ".yaml");
    std::string why;
    const CostMap& primary = mapOf(k);
    auto p = makeDriveProblem(params, route, cycles, k, ahead,
                              maps.crop() ? cropToKnown(primary) : primary, paths, why);
    if (!p) {
      tally.skipped.push_back(id + ": " + why);
      if (options.progress) *options.progress << "gen: skipped " << id << ": " << why << "\n";
      continue;
    }
    p->name = params.name + "-" + id;
    for (int h = 0; h < hyps; ++h) {
      if (auto w = maps.write(cycleName(drive, k - h), mapOf(k - h)); !w.ok()) return w.error();
    }
    const std::filesystem::path file = folder / (p->name + ".json");
    if (auto w = writeProblem(*p, file); !w.ok()) return w.error();
    index.problems.push_back(std::filesystem::absolute(file));
    tally.written.push_back(file.filename().string());
    ++tally.problems;
    if (options.progress) *options.progress << "gen: " << p->name << " (" << hyps << " maps)\n";
  }
  return {};
}

CostMap cropToKnown(const CostMap& map) {
  int x0 = map.width(), y0 = map.height(), x1 = -1, y1 = -1;
  for (int cy = 0; cy < map.height(); ++cy) {
    for (int cx = 0; cx < map.width(); ++cx) {
      if (map.cellCostUnchecked(cx, cy) == kUnknownCost) continue;
      x0 = std::min(x0, cx);
      x1 = std::max(x1, cx);
      y0 = std::min(y0, cy);
      y1 = std::max(y1, cy);
    }
  }
  if (x1 < 0 || (x0 == 0 && y0 == 0 && x1 == map.width() - 1 && y1 == map.height() - 1)) return map;
  const double r = map.resolution();
  const Pose2& o = map.origin();
  const double c = std::cos(o.yaw);
  const double s = std::sin(o.yaw);
  const Pose2 origin{o.x + c * x0 * r - s * y0 * r, o.y + s * x0 * r + c * y0 * r, o.yaw};
  CostMap out = CostMap::create(x1 - x0 + 1, y1 - y0 + 1, r, origin).value();
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx)
      out.setCellCost(cx - x0, cy - y0, map.cellCostUnchecked(cx, cy));
  }
  return out;
}

Result<void> MapWriter::write(const std::string& name, const CostMap& map) {
  if (written(name)) return {};
  const CostMap& out = crop_ ? cropToKnown(map) : map;
  if (auto w = writeRosMap(out, folder_ / "maps" / (name + ".yaml"), name + ".png"); !w.ok())
    return w.error();
  written_[name] = true;
  return {};
}

nlohmann::json paramsToJson(const GeneratorParams& params) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& s : generatorParamSpecs()) {
    const double v = s.get(params);
    if (s.omittedWhenZero && v == 0.0) continue;
    if (s.integer) {
      j[s.name] = static_cast<long long>(v);
    } else {
      j[s.name] = v;
    }
  }
  return j;
}

Result<void> writeGeneratorRecord(DatasetKind kind, const GeneratorParams& params,
                                  const nlohmann::json& extra,
                                  const std::filesystem::path& folder) {
  nlohmann::json j;
  j["format"] = kGeneratorRecordFormat;
  j["version"] = kGeneratorRecordVersion;
  j["kind"] = datasetKindName(kind);
  j["name"] = params.name;
  j["seed"] = params.seed;
  j["params"] = paramsToJson(params);
  for (const auto& [key, value] : extra.items()) j[key] = value;
  return jsonio::writeText(j.dump(2) + "\n", folder / "generator.json");
}

}  // namespace hyposcope::gen
