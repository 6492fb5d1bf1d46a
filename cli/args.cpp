#include "args.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>

namespace hyposcope::cli {

Args::Args(std::vector<std::string> argv, std::set<std::string> valueFlags, std::set<std::string> switches) {
  switches.insert("help");
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a == "-h") {
      seen_.insert("help");
      continue;
    }
    if (a.size() > 2 && a.rfind("--", 0) == 0) {
      std::string name = a.substr(2);
      std::optional<std::string> inlineValue;
      if (auto eq = name.find('='); eq != std::string::npos) {
        inlineValue = name.substr(eq + 1);
        name = name.substr(0, eq);
      }
      if (valueFlags.count(name)) {
        if (inlineValue) {
          values_[name] = *inlineValue;
        } else if (i + 1 < argv.size()) {
          values_[name] = argv[++i];
        } else {
          error_ = "--" + name + " needs a value";
          return;
        }
        seen_.insert(name);
      } else if (switches.count(name)) {
        if (inlineValue) {
          error_ = "--" + name + " takes no value";
          return;
        }
        seen_.insert(name);
      } else {
        error_ = "unknown option --" + name;
        return;
      }
      continue;
    }
    positional_.push_back(a);
  }
}

bool Args::has(const std::string& name) const { return seen_.count(name) > 0; }

std::optional<std::string> Args::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::optional<double> Args::number(const std::string& name) {
  auto v = get(name);
  if (!v) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  double d = std::strtod(v->c_str(), &end);
  if (v->empty() || *end != '\0' || errno != 0 || !std::isfinite(d)) {
    error_ = "--" + name + ": expected a number, got '" + *v + "'";
    return std::nullopt;
  }
  return d;
}

std::optional<long long> Args::integer(const std::string& name) {
  auto v = get(name);
  if (!v) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  long long d = std::strtoll(v->c_str(), &end, 10);
  if (v->empty() || *end != '\0' || errno != 0) {
    error_ = "--" + name + ": expected an integer, got '" + *v + "'";
    return std::nullopt;
  }
  return d;
}

int usageError(std::string_view command, std::string_view message) {
  std::cerr << "hyposcope " << command << ": " << message << "\n"
            << "Try 'hyposcope " << command << " --help'.\n";
  return 2;
}

}  // namespace hyposcope::cli
