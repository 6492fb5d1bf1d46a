// hyposcope: the command-line front end. Every subcommand answers --help.
#include <cstring>
#include <iostream>
#include <string_view>

#include "commands.hpp"
#include "hyposcope/base/build_info.hpp"

namespace {

int runVersion(const hyposcope::cli::Argv&) {
  std::cout << hyposcope::buildInfoString() << "\n";
  return 0;
}

struct Command {
  std::string_view name;
  std::string_view summary;
  int (*run)(const hyposcope::cli::Argv&);
};

// One line per subcommand; add a command here when its cmd_*.cpp exists.
const Command kCommands[] = {
    {"plan", "plan one problem in a search mode and print the result", hyposcope::cli::runPlan},
    {"bench", "benchmark a dataset in every mode: the paper's table, CSV, JSON, box plots", hyposcope::cli::runBench},
    {"drive", "drive a simulated vehicle, replanning every cycle; plan-consistency metrics", hyposcope::cli::runDrive},
    {"gen", "generate datasets of inconsistent map histories (gen demo)", hyposcope::cli::runGen},
    {"version", "print the version and git revision", runVersion},
    {"map", "inspect map files (map info FILE)", hyposcope::cli::runMap},
    {"trace", "inspect, replay and export trace files (info, state, diff, export)", hyposcope::cli::runTrace},
    {"render", "draw one trace step as PNG (off-screen OpenGL) or SVG", hyposcope::cli::runRender},
    {"figure", "plan a problem in several modes and draw the comparison figure", hyposcope::cli::runFigure},
    {"view", "open a trace or a problem in the desktop debugger (hyposcope-viewer)", hyposcope::cli::runView},
    {"serve", "run the HTTP inspection server and web inspector (hyposcope-server)", hyposcope::cli::runServe},
};

void printHelp(std::ostream& os) {
  os << "hyposcope - multi-hypothesis kinodynamic lattice planning across inconsistent maps\n\n"
        "Usage: hyposcope <command> [options]\n\nCommands:\n";
  for (const auto& c : kCommands) os << "  " << c.name << std::string(10 - c.name.size(), ' ') << c.summary << "\n";
  os << "\nRun 'hyposcope <command> --help' for a command's options.\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    printHelp(std::cerr);
    return 2;
  }
  const std::string_view cmd = argv[1];
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    printHelp(std::cout);
    return 0;
  }
  if (cmd == "--version") {
    std::cout << hyposcope::buildInfoString() << "\n";
    return 0;
  }
  hyposcope::cli::Argv rest(argv + 2, argv + argc);
  for (const auto& c : kCommands) {
    if (c.name == cmd) return c.run(rest);
  }
  std::cerr << "hyposcope: unknown command '" << cmd << "'\n";
  printHelp(std::cerr);
  return 2;
}
