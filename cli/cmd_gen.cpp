// hyposcope gen: generate datasets of inconsistent map histories.
#include <iostream>

#include "args.hpp"
#include "commands.hpp"
#include "hyposcope/generator.hpp"

namespace hyposcope::cli {

namespace {

constexpr const char* kHelp = R"(Usage: hyposcope gen NAME [options]

Generates a dataset of planning problems whose maps disagree the way successive perception
outputs do (flickering detections, phantom obstacles, eroded and dilated outlines, drifting
state estimates, limited sensor range). Deterministic: the same seed gives the same files.

Datasets:
  demo              the bundled demo dataset (datasets/demo): one drive, 4 problems, 3 maps each

Options:
  --out DIR         output folder (default: datasets/NAME)
  --seed N          override the recorded seed
  --help            this text
)";

}  // namespace

int runGen(const Argv& argv) {
  Args args(argv, {"out", "seed"}, {});
  if (args.help()) {
    std::cout << kHelp;
    return 0;
  }
  if (!args.ok()) return usageError("gen", args.error());
  if (args.positional().size() != 1) return usageError("gen", "expected a dataset NAME (demo)");
  const std::string name = args.positional()[0];
  GeneratorParams params;
  if (name == "demo") {
    params = demoParams();
  } else {
    return usageError("gen", "unknown dataset '" + name + "': expected demo");
  }
  const auto seed = args.integer("seed");
  if (!args.ok()) return usageError("gen", args.error());
  if (seed) params.seed = static_cast<std::uint64_t>(*seed);
  const std::string out = args.get("out").value_or("datasets/" + name);
  auto index = generateDataset(params, out, &std::cerr);
  if (!index.ok()) {
    std::cerr << "hyposcope gen: " << index.error().message << "\n";
    return 1;
  }
  std::cout << "wrote " << index->problems.size() << " problems to " << out << "\n";
  return 0;
}

}  // namespace hyposcope::cli
