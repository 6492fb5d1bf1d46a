// Generator of inconsistent map histories: a ground-truth off-road field and a perception model
// that turns it into the cost maps a robot would have built at successive planning cycles along
// a drive (docs/datasets.md describes every parameter). Deterministic by seed on every machine.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "hyposcope/cost_map.hpp"
#include "hyposcope/problem.hpp"
#include "hyposcope/result.hpp"

namespace hyposcope {

enum class ObjectKind : std::uint8_t { Rock, Tree, Vegetation };

struct FieldObject {
  ObjectKind kind = ObjectKind::Rock;
  double x = 0.0, y = 0.0;  // m, world
  double radius = 0.5;      // m
  std::uint8_t cost = kLethalCost;  // vegetation: its traversal cost (1..253)
};

struct FieldParams {
  double width = 120.0;       // m
  double height = 120.0;      // m
  double resolution = 0.25;   // m/cell
  int rockCount = 140;        // scattered rocks, radius 0.4 .. 1.4 m
  int treeClusters = 18;      // clusters of 4..12 trees, radius 0.3 .. 0.8 m
  int vegetationPatches = 30; // costly vegetation, radius 2 .. 6 m, cost 80 .. 200
  int walls = 3;              // lines of obstacle clusters across the field with 1-2 gaps (choke points)
  double gapWidth = 4.0;      // m, width of a choke point
  double terrainAmplitude = 50.0;  // max smooth terrain cost
  double clearRadius = 3.0;   // m kept free around the drive route's waypoints
};

struct Field {
  FieldParams params;
  std::vector<FieldObject> objects;
  CostMap truth;  // the rendered ground truth (no perception error)
  std::vector<std::array<double, 2>> route;  // the drive's waypoints, start to end
};

struct PerceptionParams {
  double sensorRange = 45.0;        // m; beyond it the map is unknown (255)
  double fieldOfView = 3.6652;      // rad (210 deg) centred on the heading
  double rockDetection = 0.8;       // probability a rock is marked in one cycle
  double treeDetection = 0.9;
  double vegetationLethal = 0.15;   // probability vegetation is classified lethal in one cycle
  double phantomRate = 0.35;        // probability a vegetation patch holds a phantom lethal blob
  double radiusSigma = 0.15;        // m, per-cycle erosion/dilation of each obstacle
  double shiftSigma = 0.25;         // m, per-cycle state-estimation shift of older maps
  double rotationSigma = 0.010;     // rad, per-cycle state-estimation rotation of older maps
};

struct DriveParams {
  int cycles = 8;               // planning cycles along the drive
  double cycleSpacing = 6.0;    // m driven between cycles
  double goalAheadMin = 30.0;   // m
  double goalAheadMax = 80.0;   // m
  int hypotheses = 3;           // newest maps per problem
};

struct GeneratorParams {
  std::uint64_t seed = 1;
  std::string name = "dataset";
  FieldParams field;
  PerceptionParams perception;
  DriveParams drive;
  int drives = 1;
};

[[nodiscard]] Field generateField(const FieldParams& params, std::uint64_t seed);
// The map the robot builds at one cycle, seen from `robot` (x, y, heading). `driftPose` is the
// state-estimation error of that cycle, applied to the map's origin (shift and rotation).
[[nodiscard]] CostMap perceive(const Field& field, const PerceptionParams& params, const Pose2& robot,
                               const Pose2& drift, std::uint64_t seed, int cycle);

// Generates a dataset folder: index.json, problem files and map files (ROS YAML + PNG).
// Progress lines go to `progress` when given.
[[nodiscard]] Result<DatasetIndex> generateDataset(const GeneratorParams& params, const std::filesystem::path& folder,
                                                   std::ostream* progress = nullptr);

// The parameters of the bundled demo dataset (datasets/demo).
[[nodiscard]] GeneratorParams demoParams();

}  // namespace hyposcope
