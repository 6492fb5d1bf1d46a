// hyposcope view / hyposcope serve: the desktop viewer and the HTTP server are programs of their
// own (hyposcope-viewer, hyposcope-server) so that the CLI links no ImGui, GLFW or HTTP code;
// these commands run the one built beside this executable with the same arguments.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "commands.hpp"

namespace hyposcope::cli {
namespace {

std::filesystem::path selfDirectory() {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : self.parent_path();
}

int runSibling(const char* command, const char* program, const Argv& args) {
  const std::filesystem::path exe = selfDirectory() / program;
  std::vector<std::string> argv{exe.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> raw;
  for (auto& a : argv) raw.push_back(a.data());
  raw.push_back(nullptr);
  ::execv(exe.c_str(), raw.data());
  // execv returns only on failure.
  std::cerr << "hyposcope " << command << ": cannot run " << exe.string() << ": " << std::strerror(errno)
            << "\n(build it with `make`; it sits beside the hyposcope executable)\n";
  return 1;
}

}  // namespace

int runView(const Argv& args) { return runSibling("view", "hyposcope-viewer", args); }
int runServe(const Argv& args) { return runSibling("serve", "hyposcope-server", args); }

}  // namespace hyposcope::cli
