// Small helpers shared by the JSON readers and writers of core (problem files, dataset indexes):
// every function returns an Error naming the file and never lets an exception escape.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "hyposcope/base/result.hpp"

namespace hyposcope::jsonio {

// "source: field: what".
[[nodiscard]] Error fieldError(ErrorKind kind, const std::string& source, const std::string& field,
                               const std::string& what);
// The whole file; `what` names the expected content in the error ("problem file").
[[nodiscard]] Result<std::string> readText(const std::filesystem::path& file, const char* what);
// A JSON object; syntax errors are reported as source:LINE:COL.
[[nodiscard]] Result<nlohmann::json> parseJson(const std::string& text, const std::string& source);
// Every key of obj must be in allowed; `where` is the dotted path of obj ("" at the top).
[[nodiscard]] Result<void> checkKeys(const nlohmann::json& obj,
                                     const std::set<std::string>& allowed,
                                     const std::string& source, const std::string& where);
// "format" equal to `format` and integer "version" equal to `version`, else ErrorKind::Version.
[[nodiscard]] Result<void> checkHeader(const nlohmann::json& j, const char* format, int version,
                                       const std::string& source);
[[nodiscard]] Result<void> writeText(const std::string& text, const std::filesystem::path& file);

}  // namespace hyposcope::jsonio
