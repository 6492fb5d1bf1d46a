// A simulated drive along a route, shared by the field generator and the map importers: robot
// poses per planning cycle, the state-estimation drift, goals ahead on the route, problem
// validation in the primary map, and writing maps once each.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hyposcope/base/rng.hpp"
#include "hyposcope/gen/generator.hpp"

namespace hyposcope::gen {

using Route = std::vector<std::array<double, 2>>;

// Point and tangent at arc length s along a polyline (clamped to its ends).
[[nodiscard]] Pose2 alongRoute(const Route& route, double s);
[[nodiscard]] double routeLength(const Route& route);
// Applies a map's drift (rotation about `about`, then shift) to a point of the true frame.
[[nodiscard]] Pose2 applyDrift(const Pose2& drift, const Pose2& about, const Pose2& p);
// "d03_c17"
[[nodiscard]] std::string cycleName(int drive, int cycle);

struct DriveCycle {
  Pose2 robot;     // true pose
  Pose2 drift;     // state-estimation error of this cycle's map
  double s = 0.0;  // m along the route
};
// The signs of the drift's systematic part (perception.bias_shift, bias_rotation), drawn once
// per drive or scenario row from its seed.
struct DriftBias {
  double shiftSign = 1.0;     // +1: the estimate runs ahead along the heading, -1: behind
  double rotationSign = 1.0;  // +1: it turns left, -1: right
};
[[nodiscard]] DriftBias drawDriftBias(std::uint64_t seed);
// One cycle of drift: the random walk's step (shift_sigma, rotation_sigma) and the bias, whose
// shift points along `heading` (the robot's, rad).
void stepDrift(const PerceptionParams& params, Rng& walk, const DriftBias& bias, double heading,
               Pose2& drift);

// Cycles at s = firstCycleAt + c * cycleSpacing while a goal goalAheadMin ahead still fits on the
// route, at most drive.cycles; the drift is a random walk from zero at cycle 0 (plus the bias).
[[nodiscard]] std::vector<DriveCycle> planDrive(const Route& route, const GeneratorParams& params,
                                                std::uint64_t driveSeed);

// The problem of cycle k (maps k, k-1, ..., newest first), start and goal in map k's frame.
// The goal is drawn from goalRng once per problem, so whether a problem is written does not change
// the others. When the drawn goal admits no collision-free lattice state in the primary map, it is
// moved along the route in 1 m steps (alternately further and nearer, staying in the goal window)
// to the first one that does. Returns nullopt with `why` set when the start collides in the primary
// map or no goal works.
[[nodiscard]] std::optional<Problem> makeDriveProblem(const GeneratorParams& params,
                                                      const Route& route,
                                                      const std::vector<DriveCycle>& cycles, int k,
                                                      double goalAhead, const CostMap& primary,
                                                      const std::vector<std::string>& mapPaths,
                                                      std::string& why);

// Whether the problem is valid in `map` as its primary map: the start footprint is free, some
// edge out of the start is usable, some lattice state of the goal region is free, the goal region
// is connected to the start through free space (the planner's own tests and 2D reachability
// bound), and an SH search of kSolvableBudget expansions is not exhausted without a path.
// `why` says what failed.
inline constexpr std::uint64_t kSolvableBudget = 5000;
enum class Validity { Valid, BadStart, BadGoal };
[[nodiscard]] Validity validInMap(const Problem& problem, const CostMap& map, std::string& why);

// Writes each map once (ROS YAML + PNG), cropped to its known cells when asked.
class MapWriter {
 public:
  MapWriter(std::filesystem::path folder, bool crop) : folder_(std::move(folder)), crop_(crop) {}
  // `name` without extension; the files are maps/NAME.yaml and maps/NAME.png.
  [[nodiscard]] Result<void> write(const std::string& name, const CostMap& map);
  [[nodiscard]] bool written(const std::string& name) const { return written_.count(name) != 0; }
  [[nodiscard]] std::size_t count() const { return written_.size(); }
  [[nodiscard]] bool crop() const { return crop_; }

 private:
  std::filesystem::path folder_;
  bool crop_;
  std::map<std::string, bool> written_;
};

// What the drives wrote, and the running problem count of the dataset (for maxProblems).
struct DriveTally {
  int problems = 0;                                  // problems written so far in the dataset
  std::vector<std::string> written;                  // problem file names of this drive
  nlohmann::json skipped = nlohmann::json::array();  // "d00_c05: why"
};

// Writes the problems of one drive: cycle k >= hypotheses - 1 gives problem "<name>-dDD_cKK" on
// the maps of cycles k, k-1, ... (perceived on demand by `perceiveCycle` and written once each).
// Problems not in options.only (when set) are drawn but not written; maxProblems then does not
// apply (deciding where the dataset ends would need every earlier problem validated).
[[nodiscard]] Result<void> writeDriveProblems(const GeneratorParams& params, const Route& route,
                                              const std::vector<DriveCycle>& cycles, int drive,
                                              std::uint64_t driveSeed,
                                              const std::function<CostMap(int)>& perceiveCycle,
                                              const GenerateOptions& options,
                                              const std::filesystem::path& folder, MapWriter& maps,
                                              DatasetIndex& index, DriveTally& tally);

// The smallest sub-grid holding every known (not 255) cell, with the origin moved so each cell
// keeps its world position. An all-unknown map stays as it is.
[[nodiscard]] CostMap cropToKnown(const CostMap& map);

// Every parameter as a flat JSON object keyed by the declared names.
[[nodiscard]] nlohmann::json paramsToJson(const GeneratorParams& params);
// generator.json: format, version, kind, name, seed, every parameter, plus `extra` (source,
// drives). readGeneratorRecord (record.cpp) reads it back.
[[nodiscard]] Result<void> writeGeneratorRecord(DatasetKind kind, const GeneratorParams& params,
                                                const nlohmann::json& extra,
                                                const std::filesystem::path& folder);

// The ground truth of an import: a ROS map (.yaml/.yml) or a Moving AI map (.map, at
// source.resolution), chosen by the extension.
[[nodiscard]] Result<CostMap> loadTruthMap(const ImportSource& source);
// "fnv1a64:0123456789abcdef" over a file's bytes (the scenario file's content hash).
[[nodiscard]] Result<std::string> fileContentHash(const std::filesystem::path& file);

}  // namespace hyposcope::gen
