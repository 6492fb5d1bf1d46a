// Drives through generated fields and writes the planning problems of each cycle as a dataset.
#include <ostream>

#include "drive.hpp"
#include "hyposcope/gen/generator.hpp"
#include "hyposcope/world/map_io.hpp"
#include "hyposcope/base/rng.hpp"

namespace hyposcope {

GeneratorParams demoParams() {
  GeneratorParams g;
  g.seed = 20261213;
  g.name = "demo";
  g.field.width = 64.0;
  g.field.height = 48.0;
  g.field.rockCount = 45;
  g.field.treeClusters = 6;
  g.field.vegetationPatches = 10;
  g.field.walls = 2;
  g.perception.sensorRange = 40.0;
  g.drive.cycles = 6;
  g.drive.cycleSpacing = 3.0;
  g.drive.goalAheadMin = 30.0;
  g.drive.goalAheadMax = 40.0;
  g.drive.hypotheses = 3;
  g.drives = 1;
  return g;
}

GeneratorParams field221Params() {
  // docs/datasets.md, "field221", gives the reason for every value that differs from the defaults.
  GeneratorParams g;
  g.seed = 221;
  g.name = "field221";
  g.drives = 10;
  g.maxProblems = 221;
  g.drive.cycles = 40;
  g.drive.cycleSpacing = 3.0;
  g.drive.goalAheadMin = 30.0;
  g.drive.goalAheadMax = 80.0;
  g.drive.hypotheses = 3;
  g.field.clearRadius = 2.0;
  g.field.routeThroughGaps = 1;
  g.perception.footprintClear = 1.5;
  return g;
}

GeneratorParams drift221Params() {
  // docs/datasets.md, "drift221": how the bias was chosen (before any planning on the data).
  GeneratorParams g = field221Params();
  g.name = "drift221";
  g.perception.biasShift = g.perception.shiftSigma;
  g.perception.biasRotation = g.perception.rotationSigma;
  return g;
}

Result<DatasetIndex> generateDataset(const GeneratorParams& params,
                                     const std::filesystem::path& folder, std::ostream* progress) {
  GenerateOptions options;
  options.progress = progress;
  return generateDataset(params, folder, options);
}

Result<DatasetIndex> generateDataset(const GeneratorParams& params,
                                     const std::filesystem::path& folder,
                                     const GenerateOptions& options) {
  std::error_code ec;
  std::filesystem::create_directories(folder / "maps", ec);
  if (ec)
    return makeError(ErrorKind::Io,
                     folder.string() + ": cannot create the folder: " + ec.message());
  if (params.drive.hypotheses < 1 || params.drive.hypotheses > params.drive.cycles) {
    return makeError(ErrorKind::Invalid, "drive.hypotheses must be between 1 and drive.cycles");
  }
  if (params.drive.goalAheadMax < params.drive.goalAheadMin) {
    return makeError(ErrorKind::Invalid, "drive.goal_ahead_max must be >= drive.goal_ahead_min");
  }
  DatasetIndex index;
  index.name = params.name;
  index.root = std::filesystem::absolute(folder);
  gen::MapWriter maps(folder, params.perception.cropToSensed != 0);
  gen::DriveTally tally;
  nlohmann::json drivesRecord = nlohmann::json::array();
  for (int d = 0; d < params.drives; ++d) {
    if (options.only.empty() && params.maxProblems > 0 && tally.problems >= params.maxProblems)
      break;
    const std::uint64_t seed =
        Rng::derive(params.seed, 0xD21FE, static_cast<std::uint64_t>(d)).next();
    const Field field = generateField(params.field, seed);
    const std::vector<gen::DriveCycle> cycles = gen::planDrive(field.route, params, seed);
    const std::size_t before = tally.written.size();
    const std::size_t skippedBefore = tally.skipped.size();
    auto perceiveCycle = [&](int c) {
      return perceive(field, params.perception, cycles[c].robot, cycles[c].drift, seed, c);
    };
    if (auto w = gen::writeDriveProblems(params, field.route, cycles, d, seed, perceiveCycle,
                                         options, folder, maps, index, tally);
        !w.ok()) {
      return w.error();
    }
    drivesRecord.push_back({{"drive", d},
                            {"seed", seed},
                            {"route_length", gen::routeLength(field.route)},
                            {"cycles", cycles.size()},
                            {"problems", tally.written.size() - before},
                            {"skipped", tally.skipped.size() - skippedBefore}});
  }
  if (!options.only.empty()) return index;
  if (auto w = writeDatasetIndex(index); !w.ok()) return w.error();
  const nlohmann::json extra = {{"problems", index.problems.size()},
                                {"maps", maps.count()},
                                {"skipped", tally.skipped},
                                {"drives", drivesRecord}};
  if (auto w = gen::writeGeneratorRecord(DatasetKind::Field, params, extra, folder); !w.ok())
    return w.error();
  return index;
}

}  // namespace hyposcope
