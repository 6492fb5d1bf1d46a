// The generator's parameters, declared once: name, unit, range and help, read by generator.json,
// `hyposcope gen --set`, `gen --help` and docs/datasets.md.
#include <charconv>
#include <cmath>
#include <string>

#include "hyposcope/gen/generator.hpp"

namespace hyposcope {

namespace {

template <class Group, class T>
GeneratorParamSpec spec(std::string name, std::string unit, double lo, double hi,
                        Group GeneratorParams::*group, T Group::*member, std::string help) {
  GeneratorParamSpec s;
  s.name = std::move(name);
  s.unit = std::move(unit);
  s.help = std::move(help);
  s.min = lo;
  s.max = hi;
  s.integer = std::is_integral_v<T>;
  s.get = [group, member](const GeneratorParams& g) {
    return static_cast<double>((g.*group).*member);
  };
  s.set = [group, member](GeneratorParams& g, double v) { (g.*group).*member = static_cast<T>(v); };
  return s;
}

template <class T>
GeneratorParamSpec topSpec(std::string name, std::string unit, double lo, double hi,
                           T GeneratorParams::*member, std::string help) {
  GeneratorParamSpec s;
  s.name = std::move(name);
  s.unit = std::move(unit);
  s.help = std::move(help);
  s.min = lo;
  s.max = hi;
  s.integer = std::is_integral_v<T>;
  s.get = [member](const GeneratorParams& g) { return static_cast<double>(g.*member); };
  s.set = [member](GeneratorParams& g, double v) { g.*member = static_cast<T>(v); };
  return s;
}

// The vehicle and lattice entries take their ranges and help from the planner's own declarations.
template <class Group, class T>
GeneratorParamSpec plannerSpec(std::string_view group, std::string_view name,
                               Group GeneratorParams::*g, T Group::*member) {
  for (const ParamSpec& p : parameterSpecs()) {
    if (p.group == group && p.name == name) {
      return spec(std::string(group) + "." + std::string(name), std::string(p.unit), p.min, p.max,
                  g, member, std::string(p.help) + " (written into every problem)");
    }
  }
  throw std::logic_error("plannerSpec: no planner parameter " + std::string(group) + "." +
                         std::string(name));
}

using G = GeneratorParams;

}  // namespace

const std::vector<GeneratorParamSpec>& generatorParamSpecs() {
  static const std::vector<GeneratorParamSpec> specs = [] {
    std::vector<GeneratorParamSpec> s;
    s.push_back(topSpec("dataset.drives", "", 1, 1000, &G::drives,
                        "simulated drives, each over its own field"));
    s.push_back(topSpec("dataset.max_problems", "", 0, 1e6, &G::maxProblems,
                        "stop after this many problems (0 = all problems of all drives)"));
    s.push_back(spec("field.width", "m", 1, 4096, &G::field, &FieldParams::width,
                     "ground-truth field width"));
    s.push_back(spec("field.height", "m", 1, 4096, &G::field, &FieldParams::height,
                     "ground-truth field height"));
    s.push_back(spec("field.resolution", "m/cell", 0.01, 10, &G::field, &FieldParams::resolution,
                     "cell size of the field and of every map"));
    s.push_back(spec("field.rocks", "", 0, 100000, &G::field, &FieldParams::rockCount,
                     "scattered rocks, radius 0.4-1.4 m"));
    s.push_back(spec("field.tree_clusters", "", 0, 100000, &G::field, &FieldParams::treeClusters,
                     "clusters of 4-12 trees (radius 0.3-0.8 m, spread 2.5 m)"));
    s.push_back(spec("field.vegetation", "", 0, 100000, &G::field, &FieldParams::vegetationPatches,
                     "costly vegetation patches, radius 2-6 m, cost 80-200"));
    s.push_back(spec("field.walls", "", 0, 1000, &G::field, &FieldParams::walls,
                     "lines of trees and rocks across the field with 1-2 gaps (choke points)"));
    s.push_back(spec("field.gap_width", "m", 0, 100, &G::field, &FieldParams::gapWidth,
                     "width of a choke point"));
    s.push_back(spec("field.terrain_amplitude", "cost", 0, 253, &G::field,
                     &FieldParams::terrainAmplitude,
                     "highest smooth terrain cost (sum of 4 long waves, lower half free)"));
    s.push_back(spec("field.clear_radius", "m", 0, 100, &G::field, &FieldParams::clearRadius,
                     "no rock or tree within this distance of the drive route"));
    s.push_back(spec(
        "field.route_through_gaps", "", 0, 1, &G::field, &FieldParams::routeThroughGaps,
        "1 = the route steers through a gap of each wall (0 = it wanders and cuts its own lane)"));
    s.push_back(spec("perception.sensor_range", "m", 0.5, 10000, &G::perception,
                     &PerceptionParams::sensorRange, "beyond it the map is unknown"));
    s.push_back(spec("perception.field_of_view", "rad", 0.01, 6.2832, &G::perception,
                     &PerceptionParams::fieldOfView,
                     "sensed sector centred on the heading (3.6652 = 210 deg)"));
    s.push_back(spec("perception.rock_detection", "", 0, 1, &G::perception,
                     &PerceptionParams::rockDetection,
                     "probability a rock is marked in one cycle"));
    s.push_back(spec("perception.tree_detection", "", 0, 1, &G::perception,
                     &PerceptionParams::treeDetection,
                     "probability a tree is marked in one cycle"));
    s.push_back(spec("perception.vegetation_lethal", "", 0, 1, &G::perception,
                     &PerceptionParams::vegetationLethal,
                     "probability a vegetation patch's core (or an imported costly piece) is "
                     "classified lethal"));
    s.push_back(spec(
        "perception.phantom_rate", "", 0, 1, &G::perception, &PerceptionParams::phantomRate,
        "probability a vegetation patch holds a phantom lethal blob (0.5-1.2 m) in one cycle"));
    s.push_back(spec("perception.radius_sigma", "m", 0, 100, &G::perception,
                     &PerceptionParams::radiusSigma,
                     "per-cycle erosion/dilation of each obstacle's outline (normal sigma)"));
    s.push_back(spec("perception.shift_sigma", "m", 0, 100, &G::perception,
                     &PerceptionParams::shiftSigma,
                     "state-estimation random walk: shift per cycle and axis (normal sigma)"));
    s.push_back(spec(
        "perception.rotation_sigma", "rad", 0, 1, &G::perception, &PerceptionParams::rotationSigma,
        "state-estimation random walk: rotation per cycle about the robot (normal sigma)"));
    s.push_back(spec("perception.bias_shift", "m", 0, 100, &G::perception,
                     &PerceptionParams::biasShift,
                     "misregistration: systematic drift along the robot's heading per cycle "
                     "(sign drawn per drive; 0 = off)"));
    s.back().omittedWhenZero = true;
    s.push_back(spec("perception.bias_rotation", "rad", 0, 1, &G::perception,
                     &PerceptionParams::biasRotation,
                     "misregistration: systematic drift rotation about the robot per cycle "
                     "(sign drawn per drive; 0 = off)"));
    s.back().omittedWhenZero = true;
    s.push_back(spec("perception.footprint_clear", "m", 0, 100, &G::perception,
                     &PerceptionParams::footprintClear,
                     "obstacles within this distance of the robot are cleared (0 = off)"));
    s.push_back(spec("perception.obstacle_detection", "", 0, 1, &G::perception,
                     &PerceptionParams::obstacleDetection,
                     "imported maps: probability a piece of obstacle is marked"));
    s.push_back(spec("perception.piece_size", "m", 0.01, 1000, &G::perception,
                     &PerceptionParams::pieceSize,
                     "imported maps: obstacles and costly areas are split into pieces this wide"));
    s.push_back(spec("perception.free_phantom_density", "1/1000 m^2", 0, 1000, &G::perception,
                     &PerceptionParams::freePhantomDensity,
                     "imported maps: phantom lethal blobs (0.3-0.8 m) on free ground per cycle"));
    s.push_back(spec("perception.crop", "", 0, 1, &G::perception, &PerceptionParams::cropToSensed,
                     "1 = write each map cropped to its known cells (origin moved to match)"));
    s.push_back(spec("drive.cycles", "", 1, 100000, &G::drive, &DriveParams::cycles,
                     "planning cycles per drive (at most; a drive ends when the goal would pass "
                     "its route's end)"));
    s.push_back(spec("drive.cycle_spacing", "m", 0.01, 1000, &G::drive, &DriveParams::cycleSpacing,
                     "distance driven between planning cycles"));
    s.push_back(spec("drive.first_cycle_at", "m", 0, 1000, &G::drive, &DriveParams::firstCycleAt,
                     "distance along the route of the first cycle"));
    s.push_back(
        spec("drive.goal_ahead_min", "m", 0, 10000, &G::drive, &DriveParams::goalAheadMin,
             "goal distance ahead of the robot along the route, drawn uniformly from [min, max]"));
    s.push_back(spec("drive.goal_ahead_max", "m", 0, 10000, &G::drive, &DriveParams::goalAheadMax,
                     "see goal_ahead_min"));
    s.push_back(spec("drive.goal_tolerance", "m", 0.01, 100, &G::drive, &DriveParams::goalTolerance,
                     "goal region radius"));
    s.push_back(spec("drive.start_speed", "m/s", 0, 50, &G::drive, &DriveParams::startSpeed,
                     "the robot's speed in every start state"));
    s.push_back(spec("drive.hypotheses", "", 1, 8, &G::drive, &DriveParams::hypotheses,
                     "maps per problem: the newest (primary) first"));
    s.push_back(plannerSpec("vehicle", "length", &G::vehicle, &VehicleParams::length));
    s.push_back(plannerSpec("vehicle", "width", &G::vehicle, &VehicleParams::width));
    s.push_back(plannerSpec("vehicle", "max_speed", &G::vehicle, &VehicleParams::maxSpeed));
    s.push_back(plannerSpec("vehicle", "min_turning_radius", &G::vehicle,
                            &VehicleParams::minTurningRadius));
    s.push_back(plannerSpec("lattice", "spacing", &G::lattice, &LatticeParams::spacing));
    return s;
  }();
  return specs;
}

Result<void> setGeneratorParam(GeneratorParams& params, std::string_view name, double value) {
  for (const auto& s : generatorParamSpecs()) {
    if (s.name != name) continue;
    if (!std::isfinite(value) || value < s.min || value > s.max) {
      return makeError(ErrorKind::Invalid, "generator parameter " + s.name + ": " +
                                               std::to_string(value) + " is outside [" +
                                               std::to_string(s.min) + ", " +
                                               std::to_string(s.max) + "]");
    }
    if (s.integer && value != std::floor(value)) {
      return makeError(ErrorKind::Invalid,
                       "generator parameter " + s.name + ": expected an integer");
    }
    s.set(params, value);
    return {};
  }
  return makeError(ErrorKind::Invalid, "unknown generator parameter '" + std::string(name) +
                                           "' (hyposcope gen --help lists them)");
}

Result<void> applyGeneratorSettings(GeneratorParams& params, std::string_view settings) {
  std::size_t pos = 0;
  while (pos <= settings.size()) {
    const std::size_t comma = settings.find(',', pos);
    const std::string_view item = settings.substr(
        pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos);
    const std::size_t eq = item.find('=');
    if (eq == std::string_view::npos || eq == 0) {
      return makeError(ErrorKind::Invalid,
                       "--set: expected NAME=VALUE, got '" + std::string(item) + "'");
    }
    const std::string_view name = item.substr(0, eq);
    const std::string text(item.substr(eq + 1));
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || text.empty()) {
      return makeError(ErrorKind::Invalid,
                       "--set " + std::string(name) + ": '" + text + "' is not a number");
    }
    if (auto r = setGeneratorParam(params, name, value); !r.ok()) return r;
    if (comma == std::string_view::npos) break;
    pos = comma + 1;
  }
  return {};
}

}  // namespace hyposcope
