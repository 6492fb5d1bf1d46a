// A planning problem: the world stack (maps newest first), start, goal, vehicle and planner
// parameters. Stored as versioned JSON ("format": "hyposcope-problem", "version": 1); see
// docs/formats.md.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hyposcope/problem/params.hpp"
#include "hyposcope/base/result.hpp"
#include "hyposcope/world/world_stack.hpp"

namespace hyposcope {

inline constexpr int kProblemFormatVersion = 1;

struct StartState {
  double x = 0.0;        // m, world frame
  double y = 0.0;        // m
  double heading = 0.0;  // rad, counter-clockwise from +x
  double speed = 0.0;    // m/s
  bool operator==(const StartState&) const = default;
};

struct GoalRegion {
  double x = 0.0;
  double y = 0.0;
  std::optional<double> heading;         // rad; absent = any heading
  double positionTolerance = 1.5;        // m
  double headingTolerance = 0.7854;      // rad (pi/4), used only when heading is set
  bool operator==(const GoalRegion&) const = default;
};

struct Problem {
  std::string name;
  std::vector<std::string> mapPaths;  // as written in the file (relative to it), newest first
  std::filesystem::path sourceFile;   // the problem file it was read from (absolute); empty if made in memory
  std::filesystem::path mapDir;       // what relative mapPaths are relative to (absolute); empty if unknown
  WorldStack world;
  StartState start;
  GoalRegion goal;
  VehicleParams vehicle;
  LatticeParams lattice;
  PlannerParams planner;
};

// Reads a problem file and every map it names (paths relative to the problem file).
[[nodiscard]] Result<Problem> readProblem(const std::filesystem::path& file);
// Parses a problem from JSON text; map paths are resolved against baseDir.
[[nodiscard]] Result<Problem> parseProblem(const std::string& json, const std::filesystem::path& baseDir,
                                           const std::string& sourceName);
// Writes the problem JSON (not the maps; the caller writes those to mapPaths).
[[nodiscard]] Result<void> writeProblem(const Problem& problem, const std::filesystem::path& file);
// The problem document writeProblem writes. With `absoluteMaps`, relative map paths are resolved
// against mapDir (when known), so the document reads back from anywhere (trace metadata).
[[nodiscard]] nlohmann::json problemToJson(const Problem& problem, bool absoluteMaps = false);
// Map i's file: mapPaths[i], resolved against mapDir when relative and mapDir is known.
[[nodiscard]] std::filesystem::path mapFile(const Problem& problem, std::size_t i);

// Checks what the reader cannot check field by field: the start inside some map, finite numbers.
[[nodiscard]] Result<void> validateProblem(const Problem& problem, const std::string& sourceName);

// A dataset is a folder with index.json: {"format": "hyposcope-dataset", "version": 1,
// "name": ..., "problems": ["p000.json", ...]}.
struct DatasetIndex {
  std::string name;
  std::filesystem::path root;
  std::vector<std::filesystem::path> problems;  // absolute paths
};
[[nodiscard]] Result<DatasetIndex> readDatasetIndex(const std::filesystem::path& folderOrIndex);
[[nodiscard]] Result<void> writeDatasetIndex(const DatasetIndex& index);

}  // namespace hyposcope
