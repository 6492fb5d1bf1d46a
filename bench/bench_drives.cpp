// Closed-loop drives per mode: N seeded drives of a scenario (default datasets/drives/
// demo_field.json, 30 drives) in SH, VEH and GEGRH over the newest 3 maps, all in one run, with
// the drive metrics side by side and GEGRH's ratios to SH: side switches per 100 m, mean
// consecutive-plan deviation, time to goal (drives that reached it in both modes), collisions.
// Usage: bench_drives [--scenario FILE] [--drives N] [--hypotheses N] [--modes sh,veh,gegrh]
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "hyposcope/base/build_info.hpp"
#include "hyposcope/base/text.hpp"
#include "hyposcope/drive/drive_scenario.hpp"

using namespace hyposcope;

namespace {

struct Totals {
  int reached = 0, collisions = 0, stuck = 0, capped = 0, switches = 0;
  double distance = 0.0, deviation = 0.0, planning = 0.0;
  int cycles = 0;
};

std::vector<Mode> parseModes(const std::string& text) {
  std::vector<Mode> out;
  for (const std::string& name : splitItems(text)) {
    auto m = parseMode(name);
    if (!m) {
      std::cerr << "bench_drives: " << m.error().message << "\n";
      std::exit(2);
    }
    out.push_back(*m);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenarioFile = std::string(HYPOSCOPE_SOURCE_DIR) + "/datasets/drives/demo_field.json";
  int drives = 30, hypotheses = 3;
  std::vector<Mode> modes{Mode::SH, Mode::VEH, Mode::GEGRH};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help") {
      std::cout << "Usage: bench_drives [--scenario FILE] [--drives N] [--hypotheses N] [--modes sh,veh,gegrh]\n"
                   "N seeded closed-loop drives of the scenario per mode, the drive metrics side by side.\n";
      return 0;
    } else if (a == "--scenario" && i + 1 < argc) {
      scenarioFile = argv[++i];
    } else if (a == "--drives" && i + 1 < argc) {
      drives = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--hypotheses" && i + 1 < argc) {
      hypotheses = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--modes" && i + 1 < argc) {
      modes = parseModes(argv[++i]);
    } else {
      std::cerr << "bench_drives: unknown argument '" << a << "' (see --help)\n";
      return 2;
    }
  }
  auto scenario = readDriveScenario(scenarioFile);
  if (!scenario) {
    std::cerr << "bench_drives: " << scenario.error().message << "\n";
    return 1;
  }
  std::printf("bench_drives  %s\nscenario %s, %d drives per mode, %d maps per plan, %.1f Hz, %llu expansions per plan\n",
              buildInfoString().c_str(), scenario->name.c_str(), drives, hypotheses, scenario->config.cycleHz,
              static_cast<unsigned long long>(scenario->config.expansionsPerCycle));
  std::map<Mode, Totals> totals;
  std::map<Mode, std::vector<double>> timeToGoal;  // per drive, -1 when not reached
  for (int d = 0; d < drives; ++d) {
    auto world = makeDriveWorld(*scenario, d);
    if (!world) {
      std::cerr << "bench_drives: drive " << d << ": " << world.error().message << "\n";
      return 1;
    }
    std::printf("drive %2d:", d);
    for (Mode m : modes) {
      DriveConfig c = scenario->config;
      c.mode = m;
      c.hypotheses = hypotheses;
      const DriveResult r = runDrive(*world, c);
      Totals& t = totals[m];
      t.reached += r.outcome == DriveOutcome::Reached;
      t.collisions += r.collisions;
      t.stuck += r.outcome == DriveOutcome::Stuck;
      t.capped += r.outcome == DriveOutcome::TimeCap;
      t.switches += r.sideSwitches;
      t.distance += r.distance;
      t.deviation += r.meanDeviation;
      t.planning += r.planningTimeMean * static_cast<double>(r.cycles.size());
      t.cycles += static_cast<int>(r.cycles.size());
      timeToGoal[m].push_back(r.outcome == DriveOutcome::Reached ? r.time : -1.0);
      std::printf("  %s %-9s %5.1f s %3d sw", std::string(modeName(m)).c_str(),
                  std::string(driveOutcomeName(r.outcome)).c_str(), r.time, r.sideSwitches);
    }
    std::printf("\n");
    std::fflush(stdout);
  }
  std::printf("\n%-6s %8s %10s %6s %8s %14s %16s %14s\n", "mode", "reached", "collisions", "stuck", "time_cap",
              "switches/100m", "mean deviation", "planning/cycle");
  for (Mode m : modes) {
    const Totals& t = totals[m];
    std::printf("%-6s %5d/%-2d %10d %6d %8d %14.2f %14.2f m %12.3f s\n", std::string(modeName(m)).c_str(), t.reached,
                drives, t.collisions, t.stuck, t.capped, t.distance > 0 ? 100.0 * t.switches / t.distance : 0.0,
                t.deviation / drives, t.cycles > 0 ? t.planning / t.cycles : 0.0);
  }
  // Paired over the drives both reached: time to goal of each mode against SH's.
  if (totals.count(Mode::SH)) {
    for (Mode m : modes) {
      if (m == Mode::SH) continue;
      double sum = 0.0, shSum = 0.0;
      int n = 0;
      for (int d = 0; d < drives; ++d) {
        const double a = timeToGoal[m][static_cast<std::size_t>(d)], b = timeToGoal[Mode::SH][static_cast<std::size_t>(d)];
        if (a < 0 || b < 0) continue;
        sum += a, shSum += b, ++n;
      }
      const Totals &t = totals[m], &sh = totals[Mode::SH];
      const double rate = t.distance > 0 ? t.switches / t.distance : 0.0, shRate = sh.distance > 0 ? sh.switches / sh.distance : 0.0;
      std::printf("%s / sh: side switches per m %.2f, time to goal %.3f (paired over %d drives both reached), collisions %d vs %d\n",
                  std::string(modeName(m)).c_str(), shRate > 0 ? rate / shRate : 0.0, shSum > 0 ? sum / shSum : 0.0, n,
                  t.collisions, sh.collisions);
    }
  }
  return 0;
}
