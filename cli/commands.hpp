// The hyposcope subcommands. Each lives in its own cmd_*.cpp and takes the arguments after its name.
#pragma once

#include <string>
#include <vector>

namespace hyposcope::cli {

using Argv = std::vector<std::string>;

int runMap(const Argv& args);   // map info FILE
int runPlan(const Argv& args);  // plan PROBLEM
int runGen(const Argv& args);   // gen (datasets)
int runTrace(const Argv& args);  // trace info/export/bookmark(s)/state/diff FILE
int runRender(const Argv& args);  // render TRACE --step K -o OUT
int runFigure(const Argv& args);  // figure PROBLEM --modes ... -o OUT
int runBench(const Argv& args);  // bench DATASET, bench merge DIR..., bench --drives SCENARIOS
int runBenchDrives(const Argv& args);  // bench --drives SCENARIOS (from runBench)
int runView(const Argv& args);   // view [TRACE | PROBLEM]: runs hyposcope-viewer
int runServe(const Argv& args);  // serve [--port N]: runs hyposcope-server
int runDrive(const Argv& args);  // drive SCENARIO: a closed-loop drive

}  // namespace hyposcope::cli
