// Closed-loop drives per mode: N seeded drives of a scenario (default datasets/drives/
// demo_field.json, 30 drives) in SH, VEH and GEGRH over the newest 3 maps, all in one run, with
// the drive metrics side by side and each mode's ratios to SH: side switches per 100 m, mean
// consecutive-plan deviation, time to goal (drives that reached it in both modes), collisions.
// The same as `hyposcope bench --drives`, with the bundled scenario as the default.
// Usage: bench_drives [--scenario FILE] [--drives N] [--hypotheses N] [--modes sh,veh,gegrh] [--out DIR]
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "hyposcope/base/build_info.hpp"
#include "hyposcope/bench/drive_bench.hpp"

using namespace hyposcope;

int main(int argc, char** argv) {
  std::string scenario = std::string(HYPOSCOPE_SOURCE_DIR) + "/datasets/drives/demo_field.json";
  std::string out;
  DriveBenchSettings settings;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help") {
      std::cout << "Usage: bench_drives [--scenario FILE] [--drives N] [--hypotheses N] [--modes sh,veh,gegrh] [--out DIR]\n"
                   "N seeded closed-loop drives of the scenario per mode, the drive metrics side by side\n"
                   "and each mode against SH; --out also writes the CSV, JSON, box plots and plans figure.\n";
      return 0;
    } else if (a == "--scenario" && i + 1 < argc) {
      scenario = argv[++i];
    } else if (a == "--drives" && i + 1 < argc) {
      settings.drives = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--hypotheses" && i + 1 < argc) {
      settings.hypotheses = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--modes" && i + 1 < argc) {
      auto modes = parseModeList(argv[++i]);
      if (!modes) {
        std::cerr << "bench_drives: " << modes.error().message << "\n";
        return 2;
      }
      settings.modes = *modes;
    } else if (a == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else {
      std::cerr << "bench_drives: unknown argument '" << a << "' (see --help)\n";
      return 2;
    }
  }
  std::printf("bench_drives  %s\n", buildInfoString().c_str());
  if (out.empty()) settings.figureDrive = -1;
  auto results = runDriveBench({scenario}, settings, "bench_drives", [](const DriveBenchProgress& p) {
    std::fprintf(stderr, "%zu/%zu  drive %d %s: %s  %.0f s\n", p.done, p.total, p.drive,
                 std::string(modeName(p.mode)).c_str(), p.outcome.c_str(), p.elapsed);
  });
  if (!results) {
    std::cerr << "bench_drives: " << results.error().message << "\n";
    return 1;
  }
  std::cout << driveBenchMarkdown(*results);
  if (!out.empty()) {
    if (auto w = writeDriveBenchOutputs(*results, out); !w) {
      std::cerr << "bench_drives: " << w.error().message << "\n";
      return 1;
    }
    std::printf("written to %s/\n", out.c_str());
  }
  return 0;
}
