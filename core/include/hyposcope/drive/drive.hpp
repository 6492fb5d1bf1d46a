// A closed-loop drive: each cycle the perception model gives the newest map, the planner plans
// over the newest N maps (primary = newest) from the vehicle's state to the final goal, and the
// vehicle follows that plan for one cycle period through the ground truth. The drive ends at the
// goal, on a collision with the ground truth, when stuck, or at a time cap. Every cycle's plan
// is kept, so plan consistency can be measured (plan_consistency.hpp, docs/drives.md).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "hyposcope/drive/plan_consistency.hpp"
#include "hyposcope/problem/problem.hpp"
#include "hyposcope/search/planner.hpp"

namespace hyposcope {

struct DriveWorld {
  CostMap truth;  // the ground truth the vehicle collides with
  // The newest map at a cycle, seen from the vehicle's true pose, registered to the true frame.
  std::function<CostMap(const Pose2& robot, int cycle)> perceive;
  // The state-estimation error of a cycle's map (shift, and rotation about the vehicle), or empty
  // for none. The vehicle plans in its newest map's frame, where that map is right about what it
  // sees and older maps are off by how far the estimate drifted since (docs/drives.md).
  std::function<Pose2(int cycle, const Pose2& robot)> drift;
  StartState start;
  GoalRegion goal;
  VehicleParams vehicle;
  LatticeParams lattice;
  PlannerParams planner;  // its mode is replaced by DriveConfig::mode
};

struct DriveConfig {
  Mode mode = Mode::SH;
  int hypotheses = 3;                         // newest maps per plan
  double cycleHz = 2.0;                       // plans per second of driving
  double timeCap = 300.0;                     // s of driving
  int stuckCycles = 8;                        // cycles in a row without moving: stuck
  std::uint64_t expansionsPerCycle = 30000;   // per plan (0 = none): the same drive on any machine
  double secondsPerCycle = 0.0;               // wall clock per plan (0 = none)
  std::vector<int> keepMapsAt;                // cycles whose newest map the record keeps (figures)
};

enum class DriveOutcome { Reached, Collision, Stuck, TimeCap };
[[nodiscard]] std::string_view driveOutcomeName(DriveOutcome o);

struct DriveCycleRecord {
  int cycle = 0;
  double time = 0.0;             // s of driving when the cycle planned
  StartState state;              // the vehicle's true state then
  SolveStatus status = SolveStatus::NoPath;
  bool followed = false;         // this cycle's plan was followed (else the last usable one)
  double planningTime = 0.0;     // s, wall clock
  std::uint64_t expansions = 0;  // main search and reroutes
  std::vector<TrajectoryPose> plan;  // the plan's dense poses (empty without a solution)
  std::shared_ptr<const CostMap> newestMap;  // when DriveConfig::keepMapsAt names this cycle
  bool compared = false;             // vsPrevious holds a comparison with the last plan
  // Against the last plan made, around the obstacles lethal in both cycles' newest maps.
  PlanPairComparison vsPrevious;
};

struct DriveResult {
  DriveOutcome outcome = DriveOutcome::TimeCap;
  std::string message;
  std::vector<DriveCycleRecord> cycles;
  std::vector<TrajectoryPose> executed;  // the path driven, in the ground truth
  double time = 0.0;                     // s driven
  double distance = 0.0;                 // m driven
  int collisions = 0;                    // 0 or 1: a drive ends at its first collision
  // Plan consistency over consecutive plans (docs/drives.md).
  int sideSwitches = 0;       // pairs of consecutive plans that pass some cluster on different sides
  int switchedClusters = 0;   // the clusters those pairs passed on different sides, summed
  double meanDeviation = 0.0;  // m, mean over the compared pairs of their mean deviation
  double maxDeviation = 0.0;   // m
  double planningTimeMean = 0.0, planningTimeMax = 0.0;  // s
  [[nodiscard]] double sideSwitchesPer100m() const { return distance > 0 ? 100.0 * sideSwitches / distance : 0.0; }
};

// Hooks for recording: the sink that records cycle k's search (nullptr: not recorded), and a call
// after each cycle with its record and the problem it planned.
class DriveObserver {
 public:
  virtual ~DriveObserver() = default;
  virtual TraceSink* cycleSink(int /*cycle*/, const Problem& /*problem*/) { return nullptr; }
  virtual void cycleDone(const DriveCycleRecord& /*record*/, const Problem& /*problem*/) {}
};

[[nodiscard]] DriveResult runDrive(const DriveWorld& world, const DriveConfig& config,
                                   DriveObserver* observer = nullptr);

// Whether the vehicle's footprint at (x, y, heading) touches a lethal cell of `truth` (outside the
// grid counts as a collision).
[[nodiscard]] bool footprintCollides(const CostMap& truth, const VehicleParams& vehicle, double x, double y,
                                     double heading);

}  // namespace hyposcope
