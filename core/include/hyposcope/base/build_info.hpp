// What built this binary: recorded in benchmark outputs and trace files.
#pragma once

#include <string>

namespace hyposcope {

struct BuildInfo {
  std::string version;    // project version
  std::string gitRev;     // short git revision at configure time, or "unknown"
  std::string buildType;  // CMAKE_BUILD_TYPE
  std::string compiler;
};
const BuildInfo& buildInfo();
// "hyposcope 0.1.0 (abc123, Release, gcc 12.2.0)"
std::string buildInfoString();

}  // namespace hyposcope
