// hyposcope gen: generate datasets of inconsistent map histories, from a simulated field or from a
// map file taken as ground truth.
#include <iomanip>
#include <iostream>
#include <sstream>

#include "args.hpp"
#include "commands.hpp"
#include "hyposcope/generator.hpp"

namespace hyposcope::cli {

namespace {

constexpr const char* kHelp = R"(Usage: hyposcope gen NAME [options]
       hyposcope gen --from-map FILE [--scen FILE.scen] [options]

Generates a dataset of planning problems whose maps disagree the way successive perception
outputs do (flickering detections, phantom obstacles, eroded and dilated outlines, drifting
state estimates, limited sensor range and field of view). Deterministic: the same seed and
parameters give the same files, byte for byte. Every parameter and seed used is recorded in
the dataset's generator.json. docs/datasets.md describes the models.

Datasets:
  demo              the bundled demo dataset (datasets/demo): one drive, 4 problems, 3 maps each
  field221          the bundled benchmark (datasets/field221): 221 problems from 8 drives over
                    seeded 120 m x 120 m fields, 3 maps each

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

Options:
  --out DIR         output folder (default: datasets/NAME)
  --seed N          override the recorded seed
  --set K=V[,K=V]   override generator parameters (listed below)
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

}  // namespace

int runGen(const Argv& argv) {
  Args args(argv,
            {"out", "seed", "set", "from-map", "scen", "resolution", "clearance", "limit", "name"},
            {});
  if (args.help()) {
    std::cout << kHelp;
    printParams(std::cout);
    return 0;
  }
  if (!args.ok()) return usageError("gen", args.error());
  const auto fromMap = args.get("from-map");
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
      return usageError("gen", "expected a dataset NAME (demo, field221) or --from-map");
    name = args.positional()[0];
    if (name == "demo") {
      params = demoParams();
    } else if (name == "field221") {
      params = field221Params();
    } else {
      return usageError("gen", "unknown dataset '" + name + "': expected demo or field221");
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
    auto index = generateDataset(params, out, &std::cerr);
    if (!index.ok()) {
      std::cerr << "hyposcope gen: " << index.error().message << "\n";
      return 1;
    }
    std::cout << "wrote " << index->problems.size() << " problems to " << out << "\n";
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
