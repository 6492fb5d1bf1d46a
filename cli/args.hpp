// A small argument parser shared by the hyposcope subcommands: positional arguments, --flag VALUE,
// --flag=VALUE, boolean --switches and --help. Unknown flags are errors, never ignored.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace hyposcope::cli {

class Args {
 public:
  // valueFlags take a value; switches do not. Names without the leading "--".
  Args(std::vector<std::string> argv, std::set<std::string> valueFlags, std::set<std::string> switches);

  [[nodiscard]] bool ok() const { return error_.empty(); }
  [[nodiscard]] const std::string& error() const { return error_; }
  [[nodiscard]] bool help() const { return has("help"); }
  [[nodiscard]] bool has(const std::string& name) const;
  [[nodiscard]] std::optional<std::string> get(const std::string& name) const;
  [[nodiscard]] const std::vector<std::string>& positional() const { return positional_; }

  // Parses a flag's value as a number; on failure records an error naming the flag.
  std::optional<double> number(const std::string& name);
  std::optional<long long> integer(const std::string& name);

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> seen_;
  std::vector<std::string> positional_;
  std::string error_;
};

// Prints "hyposcope <cmd>: <message>" and a hint to use --help; returns exit code 2.
int usageError(std::string_view command, std::string_view message);

}  // namespace hyposcope::cli
