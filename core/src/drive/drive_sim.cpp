#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>

#include "hyposcope/drive/drive.hpp"
#include "gen/drive.hpp"
#include "hyposcope/lattice/swath.hpp"

namespace hyposcope {

namespace {

constexpr double kMinSegmentSpeed = 0.05;  // m/s: a pose at standstill still takes finite time to leave
constexpr double kMovedEpsilon = 0.05;     // m: less than this in a cycle is standing still

double wrapAngle(double a) { return std::remainder(a, 2.0 * M_PI); }

TrajectoryPose lerp(const TrajectoryPose& a, const TrajectoryPose& b, double f) {
  TrajectoryPose p;
  p.x = static_cast<float>(a.x + f * (b.x - a.x));
  p.y = static_cast<float>(a.y + f * (b.y - a.y));
  p.heading = static_cast<float>(a.heading + f * wrapAngle(b.heading - a.heading));
  p.speed = static_cast<float>(a.speed + f * (b.speed - a.speed));
  return p;
}

double segmentTime(const TrajectoryPose& a, const TrajectoryPose& b) {
  const double ds = std::hypot(b.x - a.x, b.y - a.y);
  return ds / std::max(kMinSegmentSpeed, 0.5 * (a.speed + b.speed));
}

// Follows `plan` for `seconds`: the poses driven (first = plan's first), and what is left of the
// plan from where the vehicle stopped (empty when it reached the plan's end).
void follow(const std::vector<TrajectoryPose>& plan, double seconds, std::vector<TrajectoryPose>& driven,
            std::vector<TrajectoryPose>& rest) {
  driven.assign(1, plan.front());
  rest.clear();
  double t = 0.0;
  for (std::size_t i = 0; i + 1 < plan.size(); ++i) {
    const double st = segmentTime(plan[i], plan[i + 1]);
    if (t + st >= seconds) {
      const TrajectoryPose end = lerp(plan[i], plan[i + 1], st > 0.0 ? (seconds - t) / st : 1.0);
      driven.push_back(end);
      rest.push_back(end);
      rest.insert(rest.end(), plan.begin() + static_cast<std::ptrdiff_t>(i + 1), plan.end());
      return;
    }
    t += st;
    driven.push_back(plan[i + 1]);
  }
  driven.back().speed = 0.0f;  // the plan's end: the vehicle stops there
}

Path2 toPath(const std::vector<TrajectoryPose>& poses) {
  Path2 p;
  p.reserve(poses.size());
  for (const TrajectoryPose& q : poses) p.push_back({q.x, q.y});
  return p;
}

// The first pose of `driven` (checked every half cell along it) whose footprint hits the truth.
std::optional<std::size_t> firstCollision(const CostMap& truth, const VehicleParams& v,
                                          const std::vector<TrajectoryPose>& driven) {
  const double step = 0.5 * truth.resolution();
  for (std::size_t i = 0; i < driven.size(); ++i) {
    if (footprintCollides(truth, v, driven[i].x, driven[i].y, driven[i].heading)) return i;
    if (i + 1 == driven.size()) break;
    const double len = std::hypot(driven[i + 1].x - driven[i].x, driven[i + 1].y - driven[i].y);
    const int n = static_cast<int>(std::ceil(len / step));
    for (int k = 1; k < n; ++k) {
      const TrajectoryPose q = lerp(driven[i], driven[i + 1], static_cast<double>(k) / n);
      if (footprintCollides(truth, v, q.x, q.y, q.heading)) return i + 1;
    }
  }
  return std::nullopt;
}

// The obstacles both plans avoided: lethal in both cycles' newest maps, on the truth's grid. Each
// plan is free of its own map's obstacles, so a cluster of these lies wholly on one side of each
// plan (a phantom seen in only one map could lie across the other plan and is left out).
std::vector<ObstacleCluster> clustersBetween(const CostMap& truth, const CostMap& a, const CostMap& b) {
  CostMap grid = truth;
  auto& cells = grid.mutableData();
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const auto centre = grid.cellCenter(x, y);
      const auto ca = a.costAt(centre[0], centre[1]), cb = b.costAt(centre[0], centre[1]);
      const bool both = ca && *ca == kLethalCost && cb && *cb == kLethalCost;
      cells[static_cast<std::size_t>(y) * grid.width() + x] = both ? kLethalCost : 0;
    }
  }
  return obstacleClusters(grid);
}

// The inverse of gen::applyDrift: undoes a drift (rotation about `about`, then shift).
Pose2 undoDrift(const Pose2& drift, const Pose2& about, const Pose2& p) {
  const double c = std::cos(-drift.yaw), s = std::sin(-drift.yaw);
  const double dx = p.x - drift.x - about.x, dy = p.y - drift.y - about.y;
  return {about.x + c * dx - s * dy, about.y + s * dx + c * dy, p.yaw - drift.yaw};
}

// A map perceived at some cycle, with where the vehicle was and the estimate's error then.
struct SeenMap {
  CostMap map;  // registered to the true frame
  Pose2 robot;
  Pose2 drift;
};

// Map `seen` as the vehicle holds it at the cycle of `now`: misregistered by the drift between.
CostMap heldAt(const SeenMap& seen, const SeenMap& now) {
  const Pose2 origin = undoDrift(now.drift, now.robot, gen::applyDrift(seen.drift, seen.robot, seen.map.origin()));
  if (origin == seen.map.origin()) return seen.map;
  CostMap m = CostMap::create(seen.map.width(), seen.map.height(), seen.map.resolution(), origin).value();
  m.mutableData() = seen.map.data();
  return m;
}

void summarise(DriveResult& r) {
  int pairs = 0, planned = 0;
  double devSum = 0.0, timeSum = 0.0;
  for (const DriveCycleRecord& c : r.cycles) {
    timeSum += c.planningTime;
    r.planningTimeMax = std::max(r.planningTimeMax, c.planningTime);
    ++planned;
    if (!c.compared) continue;
    ++pairs;
    devSum += c.vsPrevious.meanDeviation;
    r.maxDeviation = std::max(r.maxDeviation, c.vsPrevious.maxDeviation);
    r.sideSwitches += c.vsPrevious.sideSwitches > 0 ? 1 : 0;
    r.switchedClusters += c.vsPrevious.sideSwitches;
  }
  r.meanDeviation = pairs > 0 ? devSum / pairs : 0.0;
  r.planningTimeMean = planned > 0 ? timeSum / planned : 0.0;
  for (std::size_t i = 0; i + 1 < r.executed.size(); ++i) {
    r.distance += std::hypot(r.executed[i + 1].x - r.executed[i].x, r.executed[i + 1].y - r.executed[i].y);
  }
}

}  // namespace

std::string_view driveOutcomeName(DriveOutcome o) {
  switch (o) {
    case DriveOutcome::Reached: return "reached";
    case DriveOutcome::Collision: return "collision";
    case DriveOutcome::Stuck: return "stuck";
    case DriveOutcome::TimeCap: return "time_cap";
  }
  return "?";
}

bool footprintCollides(const CostMap& truth, const VehicleParams& vehicle, double x, double y, double heading) {
  const auto cell = truth.worldToCell(x, y);
  if (!cell) return true;
  const auto centre = truth.cellCenter(cell->x, cell->y);
  thread_local std::vector<CellOffset> cells;
  cells.clear();
  appendFootprintCells(x - centre[0], y - centre[1], heading, vehicle.length, vehicle.width, truth.resolution(), cells);
  for (const CellOffset& o : cells) {
    const auto c = truth.cellCost(cell->x + o.dx, cell->y + o.dy);
    if (!c || *c == kLethalCost) return true;
  }
  return false;
}

DriveResult runDrive(const DriveWorld& world, const DriveConfig& config, DriveObserver* observer) {
  DriveResult r;
  const double period = 1.0 / std::max(1e-3, config.cycleHz);
  const auto planner = makePlanner(config.mode);
  std::deque<SeenMap> seen;  // newest first
  StartState state = world.start;
  std::vector<TrajectoryPose> current, driven, rest;  // the plan being followed
  std::vector<TrajectoryPose> lastPlan;               // the last plan made, for consistency
  CostMap lastMap;
  int still = 0;
  r.executed.push_back({static_cast<float>(state.x), static_cast<float>(state.y),
                        static_cast<float>(state.heading), static_cast<float>(state.speed)});
  for (int cycle = 0;; ++cycle) {
    if (std::hypot(state.x - world.goal.x, state.y - world.goal.y) <= world.goal.positionTolerance) {
      r.outcome = DriveOutcome::Reached;
      r.message = "reached the goal";
      break;
    }
    if (r.time >= config.timeCap) {
      r.outcome = DriveOutcome::TimeCap;
      r.message = "the time cap passed before the goal";
      break;
    }
    const Pose2 robot{state.x, state.y, state.heading};
    seen.push_front({world.perceive(robot, cycle), robot, world.drift ? world.drift(cycle, robot) : Pose2{}});
    while (static_cast<int>(seen.size()) > std::max(1, config.hypotheses)) seen.pop_back();
    std::vector<CostMap> maps;
    for (const SeenMap& m : seen) maps.push_back(heldAt(m, seen.front()));

    Problem p;
    p.name = "cycle " + std::to_string(cycle);
    auto stack = WorldStack::create(maps);
    if (!stack) {
      r.outcome = DriveOutcome::Stuck;
      r.message = "cycle " + std::to_string(cycle) + ": " + stack.error().message;
      break;
    }
    p.world = std::move(stack).value();
    p.start = state;
    p.goal = world.goal;
    p.vehicle = world.vehicle;
    p.lattice = world.lattice;
    p.planner = world.planner;
    p.planner.mode = config.mode;
    StopCondition stop = config.secondsPerCycle > 0.0 ? StopCondition::after(config.secondsPerCycle) : StopCondition::none();
    stop.maxExpansions = config.expansionsPerCycle;
    TraceSink* sink = observer ? observer->cycleSink(cycle, p) : nullptr;
    const SolveResult solved = planner->solve(p, stop, sink);

    DriveCycleRecord rec;
    rec.cycle = cycle;
    rec.time = r.time;
    rec.state = state;
    rec.status = solved.status;
    rec.planningTime = solved.stats.planningTime;
    rec.expansions = solved.stats.expansions + solved.stats.rerouteExpansions;
    if (std::find(config.keepMapsAt.begin(), config.keepMapsAt.end(), cycle) != config.keepMapsAt.end()) {
      rec.newestMap = std::make_shared<const CostMap>(maps.front());
    }
    if (hasSolution(solved.status) && solved.trajectory.size() >= 2) {
      rec.plan = solved.trajectory;
      rec.followed = true;
      if (!lastPlan.empty()) {
        rec.compared = true;
        rec.vsPrevious = comparePlans(toPath(lastPlan), toPath(rec.plan), clustersBetween(world.truth, lastMap, maps.front()));
      }
      lastPlan = rec.plan;
      lastMap = maps.front();
      current = rec.plan;
    }
    if (observer) observer->cycleDone(rec, p);
    r.cycles.push_back(std::move(rec));

    double moved = 0.0;
    if (current.size() >= 2) {
      follow(current, period, driven, rest);
      if (const auto hit = firstCollision(world.truth, world.vehicle, driven)) {
        r.executed.insert(r.executed.end(), driven.begin() + 1, driven.begin() + static_cast<std::ptrdiff_t>(*hit + 1));
        r.collisions = 1;
        r.outcome = DriveOutcome::Collision;
        r.message = "collided with the ground truth at cycle " + std::to_string(cycle);
        break;
      }
      for (std::size_t i = 0; i + 1 < driven.size(); ++i) {
        moved += std::hypot(driven[i + 1].x - driven[i].x, driven[i + 1].y - driven[i].y);
      }
      r.executed.insert(r.executed.end(), driven.begin() + 1, driven.end());
      const TrajectoryPose& end = driven.back();
      state = {end.x, end.y, end.heading, end.speed};
      current = rest;
    } else {
      state.speed = 0.0;  // no plan to follow: the vehicle stands
    }
    r.time += period;
    still = moved < kMovedEpsilon ? still + 1 : 0;
    if (still >= config.stuckCycles) {
      r.outcome = DriveOutcome::Stuck;
      r.message = "no progress for " + std::to_string(still) + " cycles";
      break;
    }
  }
  summarise(r);
  return r;
}

}  // namespace hyposcope
