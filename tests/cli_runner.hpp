// Runs the hyposcope command line (HYPOSCOPE_CLI) through the shell for end-to-end tests.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace hyposcope::testing {

struct CliRun {
  int code = -1;    // exit status; -1 when the command did not exit normally
  std::string out;  // what it wrote to stdout (and stderr, with "2>&1")
};

// `redirect` says where stderr goes ("2>&1", "2>/dev/null", "2>\"file\""); `env` prefixes
// variable assignments (e.g. "LANG=C").
inline CliRun runCli(const std::string& args, const std::string& redirect = "2>&1", const std::string& env = {}) {
  CliRun r;
  const std::string cmd =
      env + (env.empty() ? "" : " ") + "\"" + std::string(HYPOSCOPE_CLI) + "\" " + args + " " + redirect;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = ::pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace hyposcope::testing
