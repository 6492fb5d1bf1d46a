// Generator of inconsistent map histories: a ground-truth off-road field and a perception model
// that turns it into the cost maps a robot would have built at successive planning cycles along
// a drive (docs/datasets.md describes every parameter). Deterministic by seed on every machine.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "hyposcope/world/cost_map.hpp"
#include "hyposcope/problem/params.hpp"
#include "hyposcope/problem/problem.hpp"
#include "hyposcope/base/result.hpp"

namespace hyposcope {

enum class ObjectKind : std::uint8_t { Rock, Tree, Vegetation };

struct FieldObject {
  ObjectKind kind = ObjectKind::Rock;
  double x = 0.0, y = 0.0;          // m, world
  double radius = 0.5;              // m
  std::uint8_t cost = kLethalCost;  // vegetation: its traversal cost (1..253)
};

struct FieldParams {
  double width = 120.0;        // m
  double height = 120.0;       // m
  double resolution = 0.25;    // m/cell
  int rockCount = 140;         // scattered rocks, radius 0.4 .. 1.4 m
  int treeClusters = 18;       // clusters of 4..12 trees, radius 0.3 .. 0.8 m
  int vegetationPatches = 30;  // costly vegetation, radius 2 .. 6 m, cost 80 .. 200
  int walls = 3;  // lines of obstacle clusters across the field with 1-2 gaps (choke points)
  double gapWidth = 4.0;           // m, width of a choke point
  double terrainAmplitude = 50.0;  // max smooth terrain cost
  double clearRadius = 3.0;        // m kept free around the drive route's waypoints
  // 0: the route wanders across the field and clearRadius cuts its own lane through any wall it
  // crosses. 1: the route steers through a gap of each wall, as a robot drives through the
  // field's choke points.
  int routeThroughGaps = 0;
};

struct Field {
  FieldParams params;
  std::vector<FieldObject> objects;
  CostMap truth;                             // the rendered ground truth (no perception error)
  std::vector<std::array<double, 2>> route;  // the drive's waypoints, start to end
};

struct PerceptionParams {
  double sensorRange = 45.0;    // m; beyond it the map is unknown (255)
  double fieldOfView = 3.6652;  // rad (210 deg) centred on the heading
  double rockDetection = 0.8;   // probability a rock is marked in one cycle
  double treeDetection = 0.9;
  double vegetationLethal = 0.15;  // probability vegetation is classified lethal in one cycle
  double phantomRate = 0.35;       // probability a vegetation patch holds a phantom lethal blob
  double radiusSigma = 0.15;       // m, per-cycle erosion/dilation of each obstacle
  double shiftSigma = 0.25;        // m, per-cycle state-estimation shift of older maps
  double rotationSigma = 0.010;    // rad, per-cycle state-estimation rotation of older maps
  // Misregistration: the systematic part of the drift (odometry bias), so that a map's
  // displacement against a newer one grows linearly with its age. Per cycle the estimate moves
  // this far along the robot's heading and turns this much about the robot; the two signs are
  // drawn once per drive (per scenario row for imports). 0 = off (docs/datasets.md).
  double biasShift = 0.0;     // m per cycle
  double biasRotation = 0.0;  // rad per cycle
  // Cells within this distance of the robot are cleared of obstacles (the robot stands on them,
  // as costmap_2d's footprint clearing does). 0 = off.
  double footprintClear = 0.0;  // m
  // Grid ground truth (imported maps) only: obstacle cells are split into pieces at most
  // pieceSize across, each detected with obstacleDetection per cycle; phantom blobs also appear
  // on free ground at freePhantomDensity per 1000 m^2 of sensed area and cycle.
  double obstacleDetection = 0.9;
  double pieceSize = 2.0;           // m
  double freePhantomDensity = 0.0;  // blobs per 1000 m^2
  // Crop each written map to the cells the sensor saw (plus the cleared footprint), with the
  // origin moved so every cell keeps its world position. 0 = write the whole grid.
  int cropToSensed = 0;
};

struct DriveParams {
  int cycles = 8;              // planning cycles along the drive (at most)
  double cycleSpacing = 6.0;   // m driven between cycles
  double firstCycleAt = 2.0;   // m along the route of the first cycle
  double goalAheadMin = 30.0;  // m along the route ahead of the robot
  double goalAheadMax = 80.0;  // m
  double goalTolerance = 2.0;  // m, goal region radius
  double startSpeed = 1.0;     // m/s, the robot's speed at the start state
  int hypotheses = 3;          // newest maps per problem
};

struct GeneratorParams {
  std::uint64_t seed = 1;
  std::string name = "dataset";
  FieldParams field;
  PerceptionParams perception;
  DriveParams drive;
  int drives = 1;
  int maxProblems = 0;  // stop after writing this many problems (0 = every problem of every drive)
  VehicleParams vehicle;  // written into every problem (the planner's defaults unless changed)
  LatticeParams lattice;
};

// ---- Declared parameters (names as in generator.json and `gen --set NAME=VALUE`)
struct GeneratorParamSpec {
  std::string name;  // "perception.sensor_range"
  std::string unit;
  std::string help;
  double min = 0.0;
  double max = 0.0;
  bool integer = false;
  std::function<double(const GeneratorParams&)> get;
  std::function<void(GeneratorParams&, double)> set;
  // Added after generator.json version 2 was fixed: a record without it was made with the
  // value 0, and the value is written only when it is not 0, so older records stay as they are.
  bool omittedWhenZero = false;
};
[[nodiscard]] const std::vector<GeneratorParamSpec>& generatorParamSpecs();
// Sets one parameter by name after checking its range; the error names the parameter.
[[nodiscard]] Result<void> setGeneratorParam(GeneratorParams& params, std::string_view name,
                                             double value);
// Parses "NAME=VALUE[,NAME=VALUE...]" and applies every assignment.
[[nodiscard]] Result<void> applyGeneratorSettings(GeneratorParams& params,
                                                  std::string_view settings);

// ---- The field model
[[nodiscard]] Field generateField(const FieldParams& params, std::uint64_t seed);
// The map the robot builds at one cycle, seen from `robot` (x, y, heading). `driftPose` is the
// state-estimation error of that cycle, applied to the map's origin (shift and rotation).
[[nodiscard]] CostMap perceive(const Field& field, const PerceptionParams& params,
                               const Pose2& robot, const Pose2& drift, std::uint64_t seed,
                               int cycle);

// ---- The grid model: any cost map as ground truth (imported ROS and Moving AI maps).
// Precomputes the obstacle pieces and costly patches of a truth map once per drive.
class GridTruth {
 public:
  struct Piece {
    std::vector<std::uint32_t> cells;     // indices into the truth grid
    std::vector<std::uint32_t> boundary;  // cells of the piece next to a cell outside the class
    std::vector<float> depth;             // per cell of `cells`: m from its centre to the outline
    float maxDepth = 0.0f;                // the piece's core, which erosion never removes
  };
  [[nodiscard]] static GridTruth build(CostMap truth, double pieceSize);
  [[nodiscard]] const CostMap& truth() const { return truth_; }
  [[nodiscard]] const std::vector<Piece>& obstacles() const { return obstacles_; }
  [[nodiscard]] const std::vector<Piece>& patches() const { return patches_; }

 private:
  CostMap truth_;
  std::vector<Piece> obstacles_;  // lethal cells
  std::vector<Piece> patches_;    // costly cells (1..253)
};
[[nodiscard]] CostMap perceiveGrid(const GridTruth& truth, const PerceptionParams& params,
                                   const Pose2& robot, const Pose2& drift, std::uint64_t seed,
                                   int cycle);

// ---- Datasets
struct GenerateOptions {
  // Write only these problems (names without the dataset prefix, e.g. "d03_c17") and the maps
  // they use; index.json and generator.json are then not written, and dataset.max_problems does
  // not apply (a listed problem past the dataset's end is written too). Empty = everything.
  std::set<std::string> only;
  std::ostream* progress = nullptr;  // one line per problem
};

// Generates a dataset folder: index.json, generator.json (every parameter and seed), problem
// files and map files (ROS YAML + PNG).
[[nodiscard]] Result<DatasetIndex> generateDataset(const GeneratorParams& params,
                                                   const std::filesystem::path& folder,
                                                   std::ostream* progress = nullptr);
[[nodiscard]] Result<DatasetIndex> generateDataset(const GeneratorParams& params,
                                                   const std::filesystem::path& folder,
                                                   const GenerateOptions& options);

// The parameters of the bundled datasets (datasets/demo, datasets/field221, datasets/drift221).
[[nodiscard]] GeneratorParams demoParams();
[[nodiscard]] GeneratorParams field221Params();
// field221 with misregistered older maps (the odometry bias above); everything else, the seed
// included, as field221.
[[nodiscard]] GeneratorParams drift221Params();

// ---- Importers: a map file as ground truth.
struct ImportSource {
  std::filesystem::path map;  // ROS .yaml or Moving AI .map
  std::optional<std::filesystem::path>
      scen;                 // Moving AI scenarios: one problem per start/goal pair
  double resolution = 1.0;  // m/cell of a Moving AI map
  double clearance = 0.3;   // m of free space required beyond the vehicle's half width
  int limit = 0;            // at most this many scenario problems (0 = all)
  // How generator.json names the map and the scenario file; empty: `map` and `scen` as given.
  // gen --config keeps the record's names when the files are given at another place.
  std::string mapRecordedAs;
  std::string scenRecordedAs;
};
struct ImportReport {
  DatasetIndex index;
  int scenarios = 0;                     // rows read from the .scen
  int skipped = 0;                       // rows that gave no problem
  std::vector<std::string> skipReasons;  // "line 12: start not drivable", at most 20 kept
  double routeLength = 0.0;              // m, the drive's route (without --scen)
};
// The importer's defaults: the perception model of field221 with phantoms on free ground.
[[nodiscard]] GeneratorParams importParams();
[[nodiscard]] Result<ImportReport> generateFromMap(const GeneratorParams& params,
                                                   const ImportSource& source,
                                                   const std::filesystem::path& folder,
                                                   std::ostream* progress = nullptr);

// ---- generator.json: every dataset's record of how it was made, and regeneration from it.
inline constexpr const char* kGeneratorRecordFormat = "hyposcope-generator";
inline constexpr int kGeneratorRecordVersion = 2;
inline constexpr const char* kGeneratorRecordFile = "generator.json";

// "field": a simulated off-road field (gen NAME); "map": a map file as ground truth (gen
// --from-map, with or without --scen).
enum class DatasetKind : std::uint8_t { Field, Map };
[[nodiscard]] const char* datasetKindName(DatasetKind kind);

// What a record says is needed to make its dataset again: the outputs it also lists (problem
// counts, drives, skipped cycles) are not read.
struct GeneratorRecord {
  DatasetKind kind = DatasetKind::Field;
  GeneratorParams params;  // name, seed and every declared parameter
  // kind Map: the source as recorded (map and scen as written, relative to the folder gen ran
  // in) and the content hashes of the map (costMapContentHashString of the map as read) and of
  // the scenario file's bytes ("" without --scen).
  ImportSource source;
  std::string mapHash;
  std::string scenHash;
};
// Checks format, version, kind, name, seed, every parameter (present, a number, in range; no
// unknown ones) and, for kind Map, the source fields. Errors name the file and the field.
[[nodiscard]] Result<GeneratorRecord> readGeneratorRecord(const std::filesystem::path& file);

struct RegenerateOptions {
  // kind Map: read the map / scenario file from here instead of the recorded path (the record's
  // names are still the ones written); the content hash must match either way.
  std::optional<std::filesystem::path> map;
  std::optional<std::filesystem::path> scen;
  std::set<std::string> only;  // kind Field: as GenerateOptions::only
  std::ostream* progress = nullptr;
};
// Writes the record's dataset into `folder`: generateDataset for a field, generateFromMap for a
// map after checking that the source files exist and have the recorded content hashes (errors
// name `recordFile` and the field: "x/generator.json: source.map_hash: ...").
[[nodiscard]] Result<DatasetIndex> regenerateDataset(const GeneratorRecord& record,
                                                     const std::filesystem::path& recordFile,
                                                     const std::filesystem::path& folder,
                                                     const RegenerateOptions& options = {});

}  // namespace hyposcope
