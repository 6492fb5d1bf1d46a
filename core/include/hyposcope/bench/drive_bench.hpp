// The drive benchmark (`hyposcope bench --drives`): many seeded closed-loop drives of each
// scenario in each mode, the drive metrics per mode (reached, collisions, side switches per
// 100 m, consecutive-plan deviation, time to goal, planning time per cycle) and each mode's
// ratios to SH, written as Markdown, CSV, versioned JSON and SVG box plots, with a figure of one
// drive's successive plans per scenario (docs/drives.md).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "hyposcope/base/result.hpp"
#include "hyposcope/bench/bench_stats.hpp"
#include "hyposcope/bench/benchmark.hpp"
#include "hyposcope/problem/params.hpp"

namespace hyposcope {

inline constexpr const char* kDriveBenchFormat = "hyposcope-drive-bench";
inline constexpr int kDriveBenchFormatVersion = 1;

struct DriveBenchSettings {
  std::vector<Mode> modes{Mode::SH, Mode::VEH, Mode::GEGRH};
  int hypotheses = 3;                    // newest maps per plan (SH plans on the newest alone)
  int drives = 30;                       // seeded drives per scenario: indices 0 .. drives-1
  int figureDrive = 0;                   // the drive whose plans the figure shows (-1: no figure)
  std::vector<int> figureCycles{0, 1, 2};  // at most three
};

struct DriveBenchScenario {
  std::string name;
  std::string path;
  double cycleHz = 0.0;
  std::uint64_t expansionsPerCycle = 0;
  double timeCap = 0.0;
};

struct DriveRunRecord {
  std::string scenario;  // its name
  int drive = 0;         // the seeded drive's index
  Mode mode = Mode::SH;
  int hypotheses = 1;       // maps per plan (1 for SH)
  std::string outcome;      // driveOutcomeName(), or "error" when the drive could not start
  std::string message;
  double time = 0.0;        // s driven
  double distance = 0.0;    // m driven
  int collisions = 0;
  int sideSwitches = 0;
  int switchedClusters = 0;
  double meanDeviation = 0.0;  // m
  double maxDeviation = 0.0;   // m
  double planningTimeMean = 0.0, planningTimeMax = 0.0;  // s per cycle
  int cycles = 0;
  std::uint64_t expansions = 0;  // over every cycle
  [[nodiscard]] bool reached() const { return outcome == "reached"; }
  [[nodiscard]] double sideSwitchesPer100m() const { return distance > 0 ? 100.0 * sideSwitches / distance : 0.0; }
};

struct DriveBenchResults {
  DriveBenchSettings settings;
  std::vector<DriveBenchScenario> scenarios;
  RunEnvironment source;
  std::vector<DriveRunRecord> runs;  // scenario order, drive, settings mode order
  // One SVG of successive plans per scenario (empty when settings.figureDrive < 0).
  std::vector<std::pair<std::string, std::string>> figures;  // (file name, SVG text)
};

// One scenario and mode over its drives.
struct DriveGroupSummary {
  std::string scenario;
  Mode mode = Mode::SH;
  int drives = 0, errors = 0, reached = 0, collisions = 0, stuck = 0, timeCap = 0;
  double distance = 0.0;  // m, summed
  int sideSwitches = 0;   // summed
  // Pooled over the drives: 100 * switches / distance.
  [[nodiscard]] double sideSwitchesPer100m() const { return distance > 0 ? 100.0 * sideSwitches / distance : 0.0; }
  std::vector<double> switchRates, deviations, timesToGoal, planningTimes;  // samples, per drive
  SampleSummary switchRate, deviation, timeToGoal, planningTime;             // of those samples
};
[[nodiscard]] std::vector<DriveGroupSummary> summarizeDrives(const DriveBenchResults& results);

// A mode against SH in one scenario: side switches per metre (pooled rates), time to goal paired
// over the drives both reached, collisions.
struct DriveRatioToSh {
  std::string scenario;
  Mode mode = Mode::SH;
  double sideSwitches = 0.0;  // NaN when SH never switched
  double timeToGoal = 0.0;    // NaN when no drive was reached by both
  int paired = 0;
  int collisions = 0, shCollisions = 0;
};
[[nodiscard]] std::vector<DriveRatioToSh> driveRatiosToSh(const DriveBenchResults& results);

struct DriveBenchProgress {
  std::size_t done = 0, total = 0;  // drives (of every scenario and mode)
  std::string scenario;
  int drive = 0;
  Mode mode = Mode::SH;
  std::string outcome;
  double elapsed = 0.0;  // s since the start
};

// Reads every scenario first (a bad file stops everything before the first drive, naming it),
// then drives them. A drive whose world cannot be made is recorded as "error" and the rest go on.
[[nodiscard]] Result<DriveBenchResults> runDriveBench(const std::vector<std::filesystem::path>& scenarios,
                                                      const DriveBenchSettings& settings, std::string command,
                                                      const std::function<void(const DriveBenchProgress&)>& progress = {});

[[nodiscard]] std::string driveBenchMarkdown(const DriveBenchResults& results);
[[nodiscard]] std::string driveBenchCsv(const DriveBenchResults& results);
[[nodiscard]] std::string driveBenchJson(const DriveBenchResults& results);
enum class DriveBoxMetric { SideSwitchesPer100m, MeanDeviation, TimeToGoal, PlanningTime };
[[nodiscard]] std::string driveBoxPlotSvg(const DriveBenchResults& results, DriveBoxMetric metric);

inline constexpr const char* kDriveBenchMarkdownFile = "summary.md";
inline constexpr const char* kDriveBenchCsvFile = "drives.csv";
inline constexpr const char* kDriveBenchJsonFile = "drives.json";
// Writes the three tables, four box plots (box_side_switches.svg, box_deviation.svg,
// box_time_to_goal.svg, box_planning_time.svg) and the figures into dir (created if needed).
[[nodiscard]] Result<void> writeDriveBenchOutputs(const DriveBenchResults& results, const std::filesystem::path& dir);

}  // namespace hyposcope
