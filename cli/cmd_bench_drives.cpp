// hyposcope bench --drives SCENARIOS: many seeded closed-loop drives per mode, the drive metrics
// as a table, CSV, JSON, box plots and a figure of one drive's successive plans.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "args.hpp"
#include "commands.hpp"
#include "drive_args.hpp"
#include "hyposcope/base/text.hpp"
#include "hyposcope/bench/drive_bench.hpp"

namespace hyposcope::cli {

namespace {

constexpr const char* kHelp = R"(Usage: hyposcope bench --drives SCENARIO[,SCENARIO...] [options]

Drives every scenario (a drive scenario file, docs/drives.md) --seeds times in every mode: seeded
drive i of a scenario is the same field, perception and drift in every mode and on every machine
(each plan has a fixed expansion budget). Writes into the output folder summary.md (per scenario
and mode: reached, collisions, stuck, time cap, side switches per 100 m, consecutive-plan
deviation, time to goal, planning time per cycle, and each mode against SH), drives.csv (one row
per drive), drives.json (everything, versioned), box plots (box_side_switches.svg,
box_deviation.svg, box_time_to_goal.svg, box_planning_time.svg) and plans_SCENARIO.svg (drive
--figure-drive in every mode: its plans at --figure-cycles over the overlaid newest maps). The
table is also printed on stdout; progress goes to stderr.

Options:
  --drives LIST       drive scenario files, comma-separated (required)
  --modes LIST        modes, comma-separated (default sh,veh,gegrh)
  --hypotheses N      newest maps per plan for the multi-hypothesis modes (default 3)
  --seeds N           seeded drives per scenario and mode (default 30)
  --figure-drive I    the drive shown in the plans figure (default 0; -1 for none)
  --figure-cycles L   its cycles, comma-separated, at most three (default 0,1,2)
  --out DIR           output folder (default out/bench-drives)
  --help              this text

Exit status: 0 done; 3 done, but some drives could not start (outcome "error"); 1 a scenario
could not be read or an output not written; 2 bad usage.
)";

Result<DriveBenchSettings> settingsFrom(Args& args) {
  DriveBenchSettings s;
  if (auto m = args.get("modes")) {
    auto modes = parseModeList(*m);
    if (!modes) return modes.error();
    s.modes = *modes;
  }
  const auto hyps = args.integer("hypotheses");
  const auto seeds = args.integer("seeds");
  const auto figure = args.integer("figure-drive");
  if (!args.ok()) return makeError(ErrorKind::Invalid, args.error());
  if (hyps) {
    if (*hyps < 1 || *hyps > 8) return makeError(ErrorKind::Invalid, "--hypotheses must be between 1 and 8");
    s.hypotheses = static_cast<int>(*hyps);
  }
  if (seeds) {
    if (*seeds < 1 || *seeds > 100000) return makeError(ErrorKind::Invalid, "--seeds must be between 1 and 100000");
    s.drives = static_cast<int>(*seeds);
  }
  if (figure) {
    if (*figure < -1 || *figure >= s.drives) {
      return makeError(ErrorKind::Invalid, "--figure-drive must be -1 or a drive below --seeds");
    }
    s.figureDrive = static_cast<int>(*figure);
  }
  if (auto c = args.get("figure-cycles")) {
    auto cycles = parseFigureCycles(*c);
    if (!cycles) return cycles.error();
    s.figureCycles = *cycles;
  }
  return s;
}

// One line per finished drive on stderr; redrawn in place on a terminal.
void showProgress(const DriveBenchProgress& p, bool tty) {
  char line[256];
  const double eta = p.done > 0 ? p.elapsed * static_cast<double>(p.total - p.done) / static_cast<double>(p.done) : 0;
  std::snprintf(line, sizeof line, "%zu/%zu drives  %s drive %d %s: %s  %.0f s elapsed, ETA %.0f s", p.done, p.total,
                p.scenario.c_str(), p.drive, std::string(modeName(p.mode)).c_str(), p.outcome.c_str(), p.elapsed, eta);
  if (tty) {
    std::fprintf(stderr, "\r%-110s", line);
    if (p.done == p.total) std::fprintf(stderr, "\n");
  } else {
    std::fprintf(stderr, "%s\n", line);
  }
  std::fflush(stderr);
}

}  // namespace

int runBenchDrives(const Argv& argv) {
  Args args(argv, {"drives", "modes", "hypotheses", "seeds", "figure-drive", "figure-cycles", "out"}, {});
  // "--drives --help" asks for this text too (Args would take --help as the list).
  const bool help = std::find(argv.begin(), argv.end(), "--help") != argv.end() ||
                    std::find(argv.begin(), argv.end(), "-h") != argv.end();
  if (help || args.help()) {
    std::cout << kHelp;
    return 0;
  }
  if (!args.ok()) return usageError("bench --drives", args.error());
  if (!args.positional().empty()) {
    return usageError("bench --drives", "unexpected argument '" + args.positional()[0] + "' (scenarios go in --drives)");
  }
  const auto list = args.get("drives");
  if (!list || list->empty()) return usageError("bench --drives", "--drives needs at least one scenario file");
  auto settings = settingsFrom(args);
  if (!settings) return usageError("bench --drives", settings.error().message);
  std::vector<std::filesystem::path> scenarios;
  for (const std::string& s : splitItems(*list)) scenarios.emplace_back(s);
  std::string command = "hyposcope bench";
  for (const std::string& a : argv) command += " " + a;
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  auto results = runDriveBench(scenarios, *settings, command, [&](const DriveBenchProgress& p) { showProgress(p, tty); });
  if (!results) {
    std::cerr << "hyposcope bench --drives: " << results.error().message << "\n";
    return 1;
  }
  const std::string out = args.get("out").value_or("out/bench-drives");
  if (auto w = writeDriveBenchOutputs(*results, out); !w) {
    std::cerr << "hyposcope bench --drives: " << w.error().message << "\n";
    return 1;
  }
  std::cout << driveBenchMarkdown(*results);
  std::size_t errors = 0;
  for (const DriveRunRecord& r : results->runs) errors += r.outcome == "error" ? 1 : 0;
  std::cerr << "hyposcope bench --drives: " << results->runs.size() << " drives written to " << out << "/\n";
  if (errors > 0) {
    std::cerr << "hyposcope bench --drives: " << errors << " drive(s) could not start (see summary.md)\n";
    return 3;
  }
  return 0;
}

}  // namespace hyposcope::cli
