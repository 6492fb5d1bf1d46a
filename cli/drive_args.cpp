#include "drive_args.hpp"

#include <cstdlib>

#include "hyposcope/base/text.hpp"

namespace hyposcope::cli {

Result<std::vector<int>> parseFigureCycles(const std::string& text) {
  std::vector<int> cycles;
  for (const std::string& c : splitItems(text)) {
    char* end = nullptr;
    const long v = std::strtol(c.c_str(), &end, 10);
    if (c.empty() || *end != '\0' || v < 0 || v > 1000000) {
      return makeError(ErrorKind::Invalid, "--figure-cycles: '" + c + "' is not a cycle number");
    }
    cycles.push_back(static_cast<int>(v));
  }
  if (cycles.size() > 3) return makeError(ErrorKind::Invalid, "--figure-cycles: at most three cycles");
  return cycles;
}

}  // namespace hyposcope::cli
