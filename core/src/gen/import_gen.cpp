// Importers: a ROS or Moving AI map as ground truth, seen through the grid perception model along a
// drive (a long route through its free space) or from the starts of Moving AI scenarios.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "drive.hpp"
#include "hyposcope/gen/generator.hpp"
#include "hyposcope/world/map_io.hpp"
#include "hyposcope/base/rng.hpp"
#include "hyposcope/trace/trace_metadata.hpp"
#include "base/json_io.hpp"
#include "route.hpp"

namespace hyposcope {

namespace {

std::string fixed(double v, int digits = 2) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

std::string scenarioName(std::size_t row) {
  std::ostringstream os;
  os << "s" << std::setw(4) << std::setfill('0') << row;
  return os.str();
}

void noteSkip(ImportReport& report, nlohmann::json& record, const std::string& what,
              std::ostream* progress) {
  ++report.skipped;
  if (report.skipReasons.size() < 20) report.skipReasons.push_back(what);
  if (record.size() < 200) record.push_back(what);
  if (progress) *progress << "gen: skipped " << what << "\n";
}

// One problem per scenario row: the robot at the start facing along the shortest route to the
// goal; its older maps were perceived from points behind it on the straight line it came along.
Result<void> scenarioProblems(const GeneratorParams& params, const ImportSource& source,
                              const GridTruth& gt, const gen::DrivableGrid& grid,
                              const std::filesystem::path& folder, gen::MapWriter& maps,
                              ImportReport& report, nlohmann::json& skipped,
                              std::ostream* progress) {
  auto entries = readScenario(*source.scen);
  if (!entries.ok()) return entries.error();
  const CostMap& truth = gt.truth();
  const int hyps = params.drive.hypotheses;
  const std::string scen = source.scen->string();
  for (std::size_t row = 0; row < entries->size(); ++row) {
    if (source.limit > 0 && static_cast<int>(report.index.problems.size()) >= source.limit) break;
    const ScenarioEntry& e = (*entries)[row];
    ++report.scenarios;
    const std::string where = scen + " row " + std::to_string(row + 1);
    if (e.mapWidth != truth.width() || e.mapHeight != truth.height()) {
      return makeError(ErrorKind::Invalid,
                       where + ": the scenario is for a " + std::to_string(e.mapWidth) + "x" +
                           std::to_string(e.mapHeight) + " map, but " + source.map.string() +
                           " is " + std::to_string(truth.width()) + "x" +
                           std::to_string(truth.height()));
    }
    const CellIndex from{e.startX, truth.height() - 1 - e.startY};
    const CellIndex to{e.goalX, truth.height() - 1 - e.goalY};
    auto describe = [&](const char* what, CellIndex c) {
      return where + ": " + what + " (" + std::to_string(c.x) + ", " + std::to_string(c.y) +
             ") has " + fixed(grid.clearance(c.x, c.y)) + " m of clearance, the vehicle needs " +
             fixed(grid.needed());
    };
    if (!grid.drivable(from.x, from.y)) {
      noteSkip(report, skipped, describe("start", from), progress);
      continue;
    }
    if (!grid.drivable(to.x, to.y)) {
      noteSkip(report, skipped, describe("goal", to), progress);
      continue;
    }
    const auto cells = grid.shortestPath(from, to);
    if (!cells) {
      noteSkip(report, skipped, where + ": the goal cannot be reached with the vehicle's clearance",
               progress);
      continue;
    }
    const gen::Route route = grid.toRoute(*cells);
    const double length = gen::routeLength(route);
    const auto startXY = truth.cellCenter(from.x, from.y);
    const auto goalXY = truth.cellCenter(to.x, to.y);
    double heading = 0.0;
    if (length > 1e-9) {
      const Pose2 ahead = gen::alongRoute(route, std::min(2.0, length));
      heading = std::atan2(ahead.y - startXY[1], ahead.x - startXY[0]);
    }
    // Viewpoints, newest (the start) first, stepping back along the heading while drivable.
    std::vector<Pose2> views{{startXY[0], startXY[1], heading}};
    for (int h = 1; h < hyps; ++h) {
      Pose2 v = views.back();
      const Pose2 back{startXY[0] - h * params.drive.cycleSpacing * std::cos(heading),
                       startXY[1] - h * params.drive.cycleSpacing * std::sin(heading), heading};
      bool clear = true;
      for (double t = 0.0; t <= 1.0 && clear; t += 0.05) {
        const auto c = truth.worldToCell(v.x + t * (back.x - v.x), v.y + t * (back.y - v.y));
        clear = c && grid.drivable(c->x, c->y);
      }
      if (clear) v = back;
      views.push_back(v);
    }
    // Cycles oldest first, drift a random walk from the oldest map.
    const std::uint64_t seed = Rng::derive(params.seed, 0x5CE7, row).next();
    Rng driftRng = Rng::derive(seed, 0xD21F7);
    const gen::DriftBias bias = gen::drawDriftBias(seed);
    std::vector<gen::DriveCycle> cycles;
    Pose2 drift;
    for (int c = 0; c < hyps; ++c) {
      const Pose2& view = views[static_cast<std::size_t>(hyps - 1 - c)];
      if (c > 0) gen::stepDrift(params.perception, driftRng, bias, view.yaw, drift);
      cycles.push_back({view, drift, 0.0});
    }
    const std::string id = scenarioName(row);
    std::vector<CostMap> perceived;
    perceived.reserve(static_cast<std::size_t>(hyps));
    for (int c = 0; c < hyps; ++c) {
      perceived.push_back(
          perceiveGrid(gt, params.perception, cycles[c].robot, cycles[c].drift, seed, c));
    }
    Problem p;
    p.name = params.name + "-" + id;
    for (int h = 0; h < hyps; ++h)
      p.mapPaths.push_back("maps/" + id + "_c" + std::to_string(hyps - 1 - h) + ".yaml");
    p.vehicle = params.vehicle;
    p.lattice = params.lattice;
    const gen::DriveCycle& now = cycles.back();
    const Pose2 start = gen::applyDrift(now.drift, now.robot, now.robot);
    p.start = {start.x, start.y, start.yaw, params.drive.startSpeed};
    const Pose2 goal = gen::applyDrift(now.drift, now.robot, {goalXY[0], goalXY[1], 0.0});
    p.goal.x = goal.x;
    p.goal.y = goal.y;
    p.goal.positionTolerance = params.drive.goalTolerance;
    std::string why;
    const CostMap& primary = perceived.back();
    if (gen::validInMap(p, maps.crop() ? gen::cropToKnown(primary) : primary, why) !=
        gen::Validity::Valid) {
      noteSkip(report, skipped, where + ": " + why, progress);
      continue;
    }
    for (int c = 0; c < hyps; ++c) {
      if (auto w = maps.write(id + "_c" + std::to_string(c), perceived[c]); !w.ok())
        return w.error();
    }
    const std::filesystem::path file = folder / (p.name + ".json");
    if (auto w = writeProblem(p, file); !w.ok()) return w.error();
    report.index.problems.push_back(std::filesystem::absolute(file));
    if (progress) *progress << "gen: " << p.name << " (" << fixed(length, 1) << " m route)\n";
  }
  return {};
}

}  // namespace

namespace gen {

Result<CostMap> loadTruthMap(const ImportSource& source) {
  std::string ext = source.map.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext == ".map") return readMovingAiMap(source.map, source.resolution);
  if (ext == ".yaml" || ext == ".yml") return readRosMap(source.map);
  return makeError(ErrorKind::Unsupported,
                   source.map.string() + ": unknown map extension '" + ext +
                       "' (expected .yaml/.yml for a ROS map or .map for Moving AI)");
}

Result<std::string> fileContentHash(const std::filesystem::path& file) {
  auto text = jsonio::readText(file, "file");
  if (!text.ok()) return text.error();
  std::uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a 64, as costMapContentHash
  for (unsigned char c : *text) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return std::string(buf);
}

}  // namespace gen

GeneratorParams importParams() {
  GeneratorParams g = field221Params();
  g.name = "imported";
  g.seed = 1;
  g.maxProblems = 0;
  g.drives = 1;
  g.drive.cycles = 1000;
  g.perception.freePhantomDensity = 1.0;
  return g;
}

Result<ImportReport> generateFromMap(const GeneratorParams& params, const ImportSource& source,
                                     const std::filesystem::path& folder, std::ostream* progress) {
  if (params.drive.hypotheses < 1 || params.drive.hypotheses > params.drive.cycles) {
    return makeError(ErrorKind::Invalid, "drive.hypotheses must be between 1 and drive.cycles");
  }
  if (params.drive.goalAheadMax < params.drive.goalAheadMin) {
    return makeError(ErrorKind::Invalid, "drive.goal_ahead_max must be >= drive.goal_ahead_min");
  }
  if (!(source.resolution > 0.0) || !std::isfinite(source.resolution)) {
    return makeError(ErrorKind::Invalid, "--resolution must be a finite number > 0");
  }
  if (!(source.clearance >= 0.0) || !std::isfinite(source.clearance)) {
    return makeError(ErrorKind::Invalid, "--clearance must be a finite number >= 0");
  }
  auto truth = gen::loadTruthMap(source);
  if (!truth.ok()) return truth.error();
  // The record names the sources and their content, so gen --config can check it has the same.
  const std::string mapHash = costMapContentHashString(*truth);
  std::string scenHash;
  if (source.scen) {
    auto h = gen::fileContentHash(*source.scen);
    if (!h.ok()) return h.error();
    scenHash = *h;
  }
  const GridTruth gt = GridTruth::build(std::move(truth).value(), params.perception.pieceSize);
  const double needed =
      0.5 * std::max(params.vehicle.length, params.vehicle.width) + source.clearance;
  const gen::DrivableGrid grid = gen::DrivableGrid::build(gt.truth(), needed);
  if (grid.drivableCount() == 0) {
    return makeError(ErrorKind::Invalid,
                     source.map.string() + ": no cell has the " + fixed(needed) +
                         " m of clearance the vehicle needs (half its length " +
                         fixed(0.5 * std::max(params.vehicle.length, params.vehicle.width)) +
                         " m + --clearance " + fixed(source.clearance) +
                         " m); try a smaller vehicle (--set vehicle.length=...,vehicle.width=...)"
                         " or, for a Moving AI map, a larger --resolution");
  }
  std::error_code ec;
  std::filesystem::create_directories(folder / "maps", ec);
  if (ec)
    return makeError(ErrorKind::Io,
                     folder.string() + ": cannot create the folder: " + ec.message());

  ImportReport report;
  report.index.name = params.name;
  report.index.root = std::filesystem::absolute(folder);
  gen::MapWriter maps(folder, params.perception.cropToSensed != 0);
  nlohmann::json skipped = nlohmann::json::array();
  nlohmann::json extra;
  const std::string mapName =
      source.mapRecordedAs.empty() ? source.map.string() : source.mapRecordedAs;
  const std::string scenName = !source.scen                    ? std::string()
                               : source.scenRecordedAs.empty() ? source.scen->string()
                                                               : source.scenRecordedAs;
  extra["source"] = {{"map", mapName},
                     {"map_hash", mapHash},
                     {"scen", scenName},
                     {"scen_hash", scenHash},
                     {"resolution", source.resolution},
                     {"clearance", source.clearance},
                     {"limit", source.limit}};
  if (source.scen) {
    if (auto r =
            scenarioProblems(params, source, gt, grid, folder, maps, report, skipped, progress);
        !r.ok()) {
      return r.error();
    }
    extra["scenarios"] = report.scenarios;
  } else {
    const std::uint64_t seed = Rng::derive(params.seed, 0xD21FE, 0).next();
    const auto from = grid.randomCell(seed);
    const gen::Route route = grid.toRoute(grid.pathToFarthest(*from));
    report.routeLength = gen::routeLength(route);
    if (report.routeLength < params.drive.firstCycleAt + params.drive.goalAheadMin) {
      return makeError(ErrorKind::Invalid,
                       source.map.string() +
                           ": the drive's route through the drivable space is only " +
                           fixed(report.routeLength, 1) +
                           " m long, too short for a goal drive.goal_ahead_min = " +
                           fixed(params.drive.goalAheadMin, 1) +
                           " m ahead (lower it with --set drive.goal_ahead_min=...)");
    }
    const std::vector<gen::DriveCycle> cycles = gen::planDrive(route, params, seed);
    gen::DriveTally tally;
    auto perceiveCycle = [&](int c) {
      return perceiveGrid(gt, params.perception, cycles[c].robot, cycles[c].drift, seed, c);
    };
    GenerateOptions options;
    options.progress = progress;
    if (auto w = gen::writeDriveProblems(params, route, cycles, 0, seed, perceiveCycle, options,
                                         folder, maps, report.index, tally);
        !w.ok()) {
      return w.error();
    }
    for (const auto& s : tally.skipped) {
      ++report.skipped;
      if (report.skipReasons.size() < 20) report.skipReasons.push_back(s.get<std::string>());
    }
    skipped = tally.skipped;
    extra["route_length"] = report.routeLength;
    extra["cycles"] = cycles.size();
  }
  if (auto w = writeDatasetIndex(report.index); !w.ok()) return w.error();
  extra["problems"] = report.index.problems.size();
  extra["maps"] = maps.count();
  extra["skipped_count"] = report.skipped;
  extra["skipped"] = skipped;
  if (auto w = gen::writeGeneratorRecord(DatasetKind::Map, params, extra, folder); !w.ok())
    return w.error();
  return report;
}

}  // namespace hyposcope
