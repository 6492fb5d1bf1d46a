// Arguments shared by `hyposcope drive` and `hyposcope bench --drives`.
#pragma once

#include <string>
#include <vector>

#include "hyposcope/base/result.hpp"

namespace hyposcope::cli {

// "--figure-cycles 0,1,2": at most three cycle numbers.
[[nodiscard]] Result<std::vector<int>> parseFigureCycles(const std::string& text);

}  // namespace hyposcope::cli
