// Drives through generated fields and writes the planning problems of each cycle as a dataset.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "hyposcope/generator.hpp"
#include "hyposcope/map_io.hpp"
#include "hyposcope/rng.hpp"

namespace hyposcope {

namespace {

// Point and tangent at arc length s along a polyline (clamped to its ends).
Pose2 alongRoute(const std::vector<std::array<double, 2>>& route, double s) {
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

double routeLength(const std::vector<std::array<double, 2>>& route) {
  double acc = 0.0;
  for (std::size_t i = 1; i < route.size(); ++i) {
    acc += std::hypot(route[i][0] - route[i - 1][0], route[i][1] - route[i - 1][1]);
  }
  return acc;
}

// Applies a map's drift (rotation about `about`, then shift) to a point of the true frame.
Pose2 applyDrift(const Pose2& drift, const Pose2& about, const Pose2& p) {
  const double c = std::cos(drift.yaw);
  const double s = std::sin(drift.yaw);
  const double dx = p.x - about.x;
  const double dy = p.y - about.y;
  return {about.x + c * dx - s * dy + drift.x, about.y + s * dx + c * dy + drift.y, p.yaw + drift.yaw};
}

std::string cycleName(int drive, int cycle) {
  std::ostringstream os;
  os << "d" << std::setw(2) << std::setfill('0') << drive << "_c" << std::setw(2) << std::setfill('0') << cycle;
  return os.str();
}

}  // namespace

GeneratorParams demoParams() {
  GeneratorParams g;
  g.seed = 20261213;
  g.name = "demo";
  g.field.width = 64.0;
  g.field.height = 48.0;
  g.field.rockCount = 45;
  g.field.treeClusters = 6;
  g.field.vegetationPatches = 10;
  g.field.walls = 2;
  g.perception.sensorRange = 40.0;
  g.drive.cycles = 6;
  g.drive.cycleSpacing = 3.0;
  g.drive.goalAheadMin = 30.0;
  g.drive.goalAheadMax = 40.0;
  g.drive.hypotheses = 3;
  g.drives = 1;
  return g;
}

Result<DatasetIndex> generateDataset(const GeneratorParams& params, const std::filesystem::path& folder,
                                     std::ostream* progress) {
  std::error_code ec;
  std::filesystem::create_directories(folder / "maps", ec);
  if (ec) return makeError(ErrorKind::Io, folder.string() + ": cannot create the folder: " + ec.message());
  if (params.drive.hypotheses < 1 || params.drive.hypotheses > params.drive.cycles) {
    return makeError(ErrorKind::Invalid, "drive.hypotheses must be between 1 and drive.cycles");
  }
  DatasetIndex index;
  index.name = params.name;
  index.root = std::filesystem::absolute(folder);
  const int hyps = params.drive.hypotheses;

  for (int d = 0; d < params.drives; ++d) {
    const std::uint64_t seed = Rng::derive(params.seed, 0xD21FE, static_cast<std::uint64_t>(d)).next();
    const Field field = generateField(params.field, seed);
    const double length = routeLength(field.route);
    Rng driftRng = Rng::derive(seed, 0xD21F7);
    Pose2 drift;
    std::vector<Pose2> robots;
    std::vector<Pose2> drifts;
    for (int c = 0; c < params.drive.cycles; ++c) {
      const double s = 2.0 + c * params.drive.cycleSpacing;
      if (s > length - params.drive.goalAheadMin) break;
      const Pose2 robot = alongRoute(field.route, s);
      if (c > 0) {  // state estimation drifts as a random walk between cycles
        drift.x += driftRng.normal(0.0, params.perception.shiftSigma);
        drift.y += driftRng.normal(0.0, params.perception.shiftSigma);
        drift.yaw += driftRng.normal(0.0, params.perception.rotationSigma);
      }
      robots.push_back(robot);
      drifts.push_back(drift);
      const CostMap map = perceive(field, params.perception, robot, drift, seed, c);
      const std::string name = cycleName(d, c);
      if (auto w = writeRosMap(map, folder / "maps" / (name + ".yaml"), name + ".png"); !w.ok()) return w.error();
    }
    Rng goalRng = Rng::derive(seed, 0x60A1);
    for (int k = hyps - 1; k < static_cast<int>(robots.size()); ++k) {
      Problem p;
      p.name = params.name + "-" + cycleName(d, k);
      for (int h = 0; h < hyps; ++h) p.mapPaths.push_back("maps/" + cycleName(d, k - h) + ".yaml");
      // Start and goal in the newest map's frame (the robot's belief at cycle k).
      const Pose2 start = applyDrift(drifts[k], robots[k], robots[k]);
      p.start = {start.x, start.y, start.yaw, 1.0};
      const double sNow = 2.0 + k * params.drive.cycleSpacing;
      const double ahead = goalRng.uniform(params.drive.goalAheadMin, params.drive.goalAheadMax);
      const Pose2 goalTrue = alongRoute(field.route, std::min(sNow + ahead, length));
      const Pose2 goal = applyDrift(drifts[k], robots[k], goalTrue);
      p.goal.x = goal.x;
      p.goal.y = goal.y;
      p.goal.positionTolerance = 2.0;
      const std::filesystem::path file = folder / (p.name + ".json");
      if (auto w = writeProblem(p, file); !w.ok()) return w.error();
      index.problems.push_back(std::filesystem::absolute(file));
      if (progress) *progress << "gen: " << p.name << " (" << hyps << " maps)\n";
    }
  }
  if (auto w = writeDatasetIndex(index); !w.ok()) return w.error();
  return index;
}

}  // namespace hyposcope
