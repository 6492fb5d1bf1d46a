// The hyposcope subcommands. Each lives in its own cmd_*.cpp and takes the arguments after its name.
#pragma once

#include <string>
#include <vector>

namespace hyposcope::cli {

using Argv = std::vector<std::string>;

int runMap(const Argv& args);   // map info FILE
int runPlan(const Argv& args);  // plan PROBLEM
int runGen(const Argv& args);   // gen (datasets)
int runTrace(const Argv& args);  // trace info/export/bookmark(s) FILE
int runBench(const Argv& args);  // bench DATASET, bench merge DIR...

}  // namespace hyposcope::cli
