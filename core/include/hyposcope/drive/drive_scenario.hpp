// Drive scenarios: where a closed-loop drive happens. Either a generated field (the dataset
// generator's ground truth and perception model, any declared generator parameter set by name)
// or a map file the project reads (ROS YAML, Moving AI .map) as ground truth with the same
// perception model. JSON, "format": "hyposcope-drive-scenario" (docs/drives.md).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "hyposcope/base/result.hpp"
#include "hyposcope/drive/drive.hpp"
#include "hyposcope/gen/generator.hpp"

namespace hyposcope {

inline constexpr const char* kDriveScenarioFormat = "hyposcope-drive-scenario";
inline constexpr int kDriveScenarioVersion = 1;

struct DriveScenario {
  std::string name;
  GeneratorParams params;                  // field, perception, vehicle, lattice; seed
  std::optional<std::filesystem::path> truthMap;  // a map file as ground truth instead of a field
  double mapResolution = 1.0;              // m/cell of a Moving AI map
  std::optional<StartState> start;         // default: the field's route start
  std::optional<GoalRegion> goal;          // default: the field's route end
  DriveConfig config;                      // cycle rate, caps, budget (mode, hypotheses from the CLI)
  PlannerParams planner;
};

[[nodiscard]] Result<DriveScenario> readDriveScenario(const std::filesystem::path& file);
[[nodiscard]] Result<DriveScenario> parseDriveScenario(const std::string& json, const std::filesystem::path& baseDir,
                                                       const std::string& sourceName);

// The world of drive `index` of a scenario: seed + index picks the field (for generated fields)
// and the perception's draws, so seeded drives differ and each is the same on every machine.
[[nodiscard]] Result<DriveWorld> makeDriveWorld(const DriveScenario& scenario, int index = 0);

}  // namespace hyposcope
