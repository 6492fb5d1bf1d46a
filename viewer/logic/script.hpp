// The scripted mode's language (`hyposcope-viewer --script FILE`): one command a line, `#`
// comments. Parsed and checked here, GL-free; the viewer runs the commands against the real
// window one frame at a time (app/script_runner.cpp). docs/viewer.md lists the commands.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "hyposcope/base/result.hpp"

namespace hyposcope::viewer {

struct ScriptCommand {
  int line = 0;
  std::string verb;
  std::vector<std::string> args;
  [[nodiscard]] std::string where() const { return "line " + std::to_string(line) + " (" + verb + ")"; }
};

struct ScriptVerb {
  std::string_view name;
  int minArgs;
  int maxArgs;  // -1: the rest of the line is one argument
  std::string_view usage;
};
[[nodiscard]] const std::vector<ScriptVerb>& scriptVerbs();

// Every command, or the first error, naming its line and the usage of the verb.
[[nodiscard]] Result<std::vector<ScriptCommand>> parseScript(std::string_view text);
[[nodiscard]] Result<std::vector<ScriptCommand>> readScript(const std::string& path);

// A number argument; the error names the command.
[[nodiscard]] Result<double> scriptNumber(const ScriptCommand& c, std::size_t i);

}  // namespace hyposcope::viewer
