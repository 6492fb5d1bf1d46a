// Small text helpers the command line and the benchmarks share.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace hyposcope {

// "a,b,,c" -> {"a", "b", "", "c"}: every item, empty ones too (so a caller can name a stray comma);
// "" -> {""}.
[[nodiscard]] std::vector<std::string> splitItems(std::string_view text, char separator = ',');

}  // namespace hyposcope
