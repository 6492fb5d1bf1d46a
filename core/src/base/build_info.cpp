#include "hyposcope/base/build_info.hpp"

#include "hyposcope_git_rev.h"  // generated at build time (cmake/GitRevision.cmake)

namespace hyposcope {

const BuildInfo& buildInfo() {
  static const BuildInfo info{HYPOSCOPE_VERSION, HYPOSCOPE_GIT_REV, HYPOSCOPE_BUILD_TYPE,
#if defined(__clang__)
                              "clang " __clang_version__
#elif defined(__GNUC__)
                              "gcc " __VERSION__
#else
                              "unknown compiler"
#endif
  };
  return info;
}

std::string buildInfoString() {
  const auto& b = buildInfo();
  return "hyposcope " + b.version + " (" + b.gitRev + ", " + b.buildType + ", " + b.compiler + ")";
}

}  // namespace hyposcope
