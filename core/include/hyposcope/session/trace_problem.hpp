// The problem a trace was planned on, found again from the trace's own metadata.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "hyposcope/base/result.hpp"
#include "hyposcope/problem/problem.hpp"

namespace hyposcope {

// In order: the `override` file when given; the problem file the metadata names
// ("problem.file"), when it still exists; the problem document the metadata carries
// ("problem.document", maps at absolute paths), when every map it names exists. Whichever is used,
// every map's content hash must equal the one recorded beside it ("maps[i].hash"), and there must be
// as many maps as the trace has hypotheses. The error names the trace, what was looked for and
// what is missing or changed, and says how to give the problem (--problem FILE).
[[nodiscard]] Result<Problem> problemForTrace(const nlohmann::json& metadata, const std::string& traceName,
                                              const std::optional<std::filesystem::path>& override = std::nullopt);

}  // namespace hyposcope
