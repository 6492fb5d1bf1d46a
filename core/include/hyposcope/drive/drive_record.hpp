// A recorded drive (`hyposcope drive --out DIR`): DIR/drive.json ("format": "hyposcope-drive")
// names every cycle's trace and maps, the plan it made, the vehicle's state, the driven path and
// the ground truth (DIR/truth.yaml). Read back here so that front ends step through a drive by
// cycle as well as by event, and play it back (docs/drives.md). GL-free.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hyposcope/base/result.hpp"
#include "hyposcope/problem/problem.hpp"
#include "hyposcope/scene/scene.hpp"
#include "hyposcope/trace/events.hpp"
#include "hyposcope/world/cost_map.hpp"

namespace hyposcope {

inline constexpr const char* kDriveRecordFormat = "hyposcope-drive";
inline constexpr int kDriveRecordVersion = 1;
inline constexpr const char* kDriveRecordFile = "drive.json";

struct RecordedCycle {
  int cycle = 0;
  double time = 0.0;   // s of driving when it planned
  StartState state;    // the vehicle's true state then
  std::string status;  // solveStatusName()
  bool followed = false;
  double planningTime = 0.0;
  std::uint64_t expansions = 0;
  std::filesystem::path trace;               // absolute; empty when not recorded
  std::vector<std::filesystem::path> maps;   // absolute, newest first
  std::vector<TrajectoryPose> plan;          // empty without a solution
  bool compared = false;                     // deviation and switches hold a comparison
  double meanDeviation = 0.0;
  int sideSwitches = 0;
};

struct DriveRecord {
  std::filesystem::path dir;  // the folder of drive.json
  std::string scenario;
  int index = 0;
  Mode mode = Mode::SH;
  int hypotheses = 1;
  double cycleHz = 2.0;
  std::string outcome, message;
  double time = 0.0, distance = 0.0;
  int collisions = 0, sideSwitches = 0;
  std::optional<std::filesystem::path> truthMap;  // absolute; absent in drives recorded before it was kept
  std::optional<GoalRegion> goal;
  std::vector<RecordedCycle> cycles;
  std::vector<TrajectoryPose> executed;  // the path driven
};

// `path` is drive.json or the folder holding it. Relative trace and map names are resolved
// against that folder. Errors name the file and the field.
[[nodiscard]] Result<DriveRecord> readDriveRecord(const std::filesystem::path& path);

// The playback picture of cycle `i` (an index into record.cycles): the ground truth (grey), the
// newest map of that cycle over it (tinted, when given), the path driven up to then, the plan made
// then, the vehicle and the goal. Either map may be null.
[[nodiscard]] Scene drivePlaybackScene(const DriveRecord& record, std::size_t i, std::shared_ptr<const CostMap> truth,
                                       std::shared_ptr<const CostMap> newest, const Palette& palette = Palette::paper());

}  // namespace hyposcope
