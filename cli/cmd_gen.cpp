// hyposcope gen: generate datasets of inconsistent map histories, from a simulated field or from a
// map file taken as ground truth.
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "args.hpp"
#include "commands.hpp"
#include "hyposcope/base/text.hpp"
#include "hyposcope/gen/generator.hpp"

namespace hyposcope::cli {

namespace {

constexpr const char* kHelp = R"(Usage: hyposcope gen NAME [options]
       hyposcope gen --from-map FILE [--scen FILE.scen] [options]
       hyposcope gen --config DIR/generator.json --out DIR [--only IDS]

Generates a dataset of planning problems whose maps disagree the way successive perception
outputs do (flickering detections, phantom obstacles, eroded and dilated outlines, drifting
state estimates, limited sensor range and field of view). Deterministic: the same seed and
parameters give the same files, byte for byte. Every parameter and seed used is recorded in
the dataset's generator.json. docs/datasets.md describes the models.

Datasets:
  demo              the bundled demo dataset (datasets/demo): one drive, 4 problems, 3 maps each
  field221          the bundled benchmark (datasets/field221): 221 problems from 8 drives over
                    seeded 120 m x 120 m fields, 3 maps each
  drift221          field221 with misregistered older maps (perception.bias_shift and
                    bias_rotation: a systematic drift that grows with a map's age)

Importers (the map is the ground truth; the perception model makes the successive maps):
  --from-map FILE   a ROS map_server YAML (+ PGM/PNG image) or a Moving AI .map
  --scen FILE       Moving AI scenarios: each start/goal row becomes one problem, seen from the
                    start facing along the shortest route to the goal; rows whose start or goal
                    lacks the vehicle's clearance, or that cannot be connected, are skipped and
                    counted. Without --scen: one drive along the shortest route from a seeded
                    drivable cell to the drivable cell farthest from it.
  --resolution M    m per cell of a Moving AI map (default 1.0)
  --clearance M     free space needed beyond half the vehicle's length (default 0.3 m)
  --limit N         at most N scenario problems (default 0 = all rows)
  --name NAME       dataset name, the prefix of every problem (default: the map file's stem)

Regenerating a dataset from its record:
  --config FILE     a dataset's generator.json: writes that dataset again, byte for byte, from
                    the record alone (kind, name, seed and every parameter; for a dataset made
                    with --from-map also the map and scenario file, which must have the content
                    hashes the record gives). Needs --out; takes no NAME, --seed, --set or
                    importer option. Recorded map paths are relative to the folder gen ran in:
                    give a moved map with --from-map FILE and a moved scenario file with --scen
                    FILE. Exit status 3 when the written generator.json differs from FILE (the
                    files were written, but are not the recorded dataset: another C library or
                    zlib, see docs/datasets.md, "Reproducibility")

Options:
  --out DIR         output folder (default: datasets/NAME; required with --config)
  --seed N          override the recorded seed
  --set K=V[,K=V]   override generator parameters (listed below)
  --only IDS        write only these problems, e.g. d00_c02,d04_c17 (the name without the
                    dataset prefix), and the maps they use; no index.json or generator.json.
                    Generated fields only (NAME or --config of a field)
  --help            this text

Parameters (defaults for demo / field221 / the importers). field.*, dataset.*, rock_detection
and tree_detection act on generated fields only; obstacle_detection, piece_size and
free_phantom_density on imported maps only; the rest on both.
)";

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

void printParams(std::ostream& os) {
  const GeneratorParams demo = demoParams();
  const GeneratorParams field = field221Params();
  const GeneratorParams imp = importParams();
  for (const auto& s : generatorParamSpecs()) {
    std::ostringstream defaults;
    defaults << num(s.get(demo)) << " / " << num(s.get(field)) << " / " << num(s.get(imp));
    os << "  " << std::left << std::setw(32) << s.name << std::setw(24) << defaults.str() << " "
       << (s.unit.empty() ? "" : "[" + s.unit + "] ") << s.help << "\n";
  }
}

std::set<std::string> splitIds(const std::string& list) {
  std::set<std::string> ids;
  for (std::string& id : splitItems(list)) {
    if (!id.empty()) ids.insert(std::move(id));
  }
  return ids;
}

// Names the --only problems that were not written: unknown, or skipped by the generator.
void reportUnwritten(const std::set<std::string>& only, const DatasetIndex& index,
                     const std::string& name) {
  const std::string prefix = name + "-";
  std::set<std::string> written;
  for (const auto& p : index.problems) written.insert(p.stem().string().substr(prefix.size()));
  for (const std::string& id : only) {
    if (!written.count(id)) {
      std::cerr << "hyposcope gen: --only " << id
                << ": not written (no such cycle, or the generator skipped it)\n";
    }
  }
}

// gen --config FILE: the dataset the record describes, checked against the record afterwards.
int runFromRecord(const Args& args, const std::string& config) {
  if (!args.positional().empty())
    return usageError("gen", "give either a dataset NAME or --config, not both");
  for (const char* flag : {"seed", "set", "resolution", "clearance", "limit", "name"}) {
    if (args.has(flag)) {
      return usageError("gen", std::string("--") + flag +
                                   " cannot be combined with --config: the record gives every "
                                   "setting (use gen NAME or --from-map for variations)");
    }
  }
  const auto out = args.get("out");
  if (!out) return usageError("gen", "--config needs --out DIR (the folder to write into)");
  auto record = readGeneratorRecord(config);
  if (!record.ok()) {
    std::cerr << "hyposcope gen: " << record.error().message << "\n";
    return 1;
  }
  // Read before writing: --out may be the record's own folder.
  const auto parse = [](const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return nlohmann::json::parse(in, nullptr, false);
  };
  const nlohmann::json before = parse(config);
  RegenerateOptions options;
  if (auto m = args.get("from-map")) options.map = *m;
  if (auto s = args.get("scen")) options.scen = *s;
  if (auto only = args.get("only")) options.only = splitIds(*only);
  options.progress = &std::cerr;
  auto index = regenerateDataset(*record, config, *out, options);
  if (!index.ok()) {
    std::cerr << "hyposcope gen: " << index.error().message << "\n";
    return 1;
  }
  std::cout << "wrote " << index->problems.size() << " problems to " << *out << "\n";
  if (!options.only.empty()) {
    reportUnwritten(options.only, *index, record->params.name);
    return 0;
  }
  // The record lists what it wrote (problems, drives, skipped cycles): the new one must agree.
  const nlohmann::json after = parse(std::filesystem::path(*out) / kGeneratorRecordFile);
  if (before == after) {
    std::cout << "generator.json equals " << config << "\n";
    return 0;
  }
  std::string differs;
  for (const auto& item : before.items()) {
    if (!after.contains(item.key()) || after[item.key()] != item.value()) {
      differs += (differs.empty() ? "" : ", ") + item.key();
    }
  }
  std::cerr << "hyposcope gen: the written " << kGeneratorRecordFile << " differs from " << config
            << " in: " << (differs.empty() ? std::string("its keys") : differs)
            << "; the files are not the recorded dataset (docs/datasets.md, Reproducibility)\n";
  return 3;
}

}  // namespace

int runGen(const Argv& argv) {
  Args args(argv,
            {"out", "seed", "set", "from-map", "scen", "resolution", "clearance", "limit", "name",
             "config", "only"},
            {});
  if (args.help()) {
    std::cout << kHelp;
    printParams(std::cout);
    return 0;
  }
  if (!args.ok()) return usageError("gen", args.error());
  if (auto config = args.get("config")) return runFromRecord(args, *config);
  const auto fromMap = args.get("from-map");
  if (fromMap && args.has("only"))
    return usageError("gen", "--only works for generated fields, not with --from-map");
  GeneratorParams params;
  std::string name;
  if (fromMap) {
    if (!args.positional().empty())
      return usageError("gen", "give either a dataset NAME or --from-map, not both");
    params = importParams();
    name = args.get("name").value_or(std::filesystem::path(*fromMap).stem().string());
    params.name = name;
  } else {
    for (const char* flag : {"scen", "resolution", "clearance", "limit", "name"}) {
      if (args.has(flag)) return usageError("gen", std::string("--") + flag + " needs --from-map");
    }
    if (args.positional().size() != 1)
      return usageError("gen", "expected a dataset NAME (demo, field221, drift221) or --from-map");
    name = args.positional()[0];
    if (name == "demo") {
      params = demoParams();
    } else if (name == "field221") {
      params = field221Params();
    } else if (name == "drift221") {
      params = drift221Params();
    } else {
      return usageError("gen",
                        "unknown dataset '" + name + "': expected demo, field221 or drift221");
    }
  }
  const auto seed = args.integer("seed");
  const auto resolution = args.number("resolution");
  const auto clearance = args.number("clearance");
  const auto limit = args.integer("limit");
  if (!args.ok()) return usageError("gen", args.error());
  if (seed) {
    if (*seed < 0) return usageError("gen", "--seed must be >= 0");
    params.seed = static_cast<std::uint64_t>(*seed);
  }
  if (auto set = args.get("set")) {
    if (auto r = applyGeneratorSettings(params, *set); !r.ok())
      return usageError("gen", r.error().message);
  }
  const std::string out = args.get("out").value_or("datasets/" + name);

  if (!fromMap) {
    GenerateOptions options;
    options.progress = &std::cerr;
    if (auto only = args.get("only")) options.only = splitIds(*only);
    auto index = generateDataset(params, out, options);
    if (!index.ok()) {
      std::cerr << "hyposcope gen: " << index.error().message << "\n";
      return 1;
    }
    std::cout << "wrote " << index->problems.size() << " problems to " << out << "\n";
    reportUnwritten(options.only, *index, params.name);
    return 0;
  }

  ImportSource source;
  source.map = *fromMap;
  if (auto scen = args.get("scen")) source.scen = *scen;
  if (resolution) source.resolution = *resolution;
  if (clearance) source.clearance = *clearance;
  if (limit) {
    if (*limit < 0) return usageError("gen", "--limit must be >= 0");
    source.limit = static_cast<int>(*limit);
  }
  auto report = generateFromMap(params, source, out, &std::cerr);
  if (!report.ok()) {
    std::cerr << "hyposcope gen: " << report.error().message << "\n";
    return 1;
  }
  std::cout << "wrote " << report->index.problems.size() << " problems to " << out;
  if (source.scen) {
    std::cout << " from " << report->scenarios << " scenario rows (" << report->skipped
              << " skipped)\n";
  } else {
    std::cout << " along a " << std::fixed << std::setprecision(1) << report->routeLength
              << " m route (" << report->skipped << " cycles skipped)\n";
  }
  for (const auto& why : report->skipReasons) std::cout << "  skipped: " << why << "\n";
  if (report->skipped > static_cast<int>(report->skipReasons.size())) {
    std::cout << "  ... and " << report->skipped - static_cast<int>(report->skipReasons.size())
              << " more (generator.json lists up to 200)\n";
  }
  return 0;
}

}  // namespace hyposcope::cli
