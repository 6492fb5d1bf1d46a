#include "hyposcope/session/trace_problem.hpp"

#include "hyposcope/trace/trace_metadata.hpp"

namespace hyposcope {
namespace {

const nlohmann::json* field(const nlohmann::json& j, const char* a, const char* b = nullptr) {
  if (!j.is_object() || !j.contains(a)) return nullptr;
  const nlohmann::json& x = j[a];
  if (!b) return &x;
  return x.is_object() && x.contains(b) ? &x[b] : nullptr;
}

// The recorded map hashes must match; the maps beyond the trace's are dropped.
Result<Problem> checkedAgainst(Problem problem, const nlohmann::json& metadata, const std::string& where) {
  const nlohmann::json* maps = field(metadata, "maps");
  if (!maps || !maps->is_array()) return problem;  // nothing recorded to check against
  if (maps->size() > problem.world.size()) {
    return makeError(ErrorKind::Invalid, where + " has " + std::to_string(problem.world.size()) +
                                             " maps but the trace was planned on " + std::to_string(maps->size()));
  }
  for (std::size_t i = 0; i < maps->size(); ++i) {
    const std::string want = (*maps)[i].is_object() ? (*maps)[i].value("hash", std::string()) : std::string();
    const std::string have = costMapContentHashString(problem.world.at(i));
    if (!want.empty() && want != have) {
      const std::string name = i < problem.mapPaths.size() ? problem.mapPaths[i] : "map " + std::to_string(i);
      return makeError(ErrorKind::Invalid, where + ": " + name + " has content " + have +
                                               " but the trace was planned on " + want +
                                               " (the map changed since; give the original with --problem)");
    }
  }
  if (maps->size() < problem.world.size() && !maps->empty()) {
    problem.world = problem.world.newest(maps->size());
    problem.mapPaths.resize(maps->size());
  }
  return problem;
}

}  // namespace

Result<Problem> problemForTrace(const nlohmann::json& metadata, const std::string& traceName,
                                const std::optional<std::filesystem::path>& override) {
  if (override) {
    auto p = readProblem(*override);
    if (!p) return p.error();
    return checkedAgainst(std::move(*p), metadata, override->string());
  }
  std::string looked;
  if (const auto* file = field(metadata, "problem", "file"); file && file->is_string()) {
    const std::filesystem::path path = file->get<std::string>();
    std::error_code ec;
    if (std::filesystem::exists(path, ec)) {
      auto p = readProblem(path);
      if (!p) return p.error();
      return checkedAgainst(std::move(*p), metadata, path.string());
    }
    looked = "its problem file " + path.string() + " no longer exists";
  }
  if (const auto* doc = field(metadata, "problem", "document"); doc && doc->is_object()) {
    const std::string where = traceName + " (the problem recorded in the trace)";
    auto p = parseProblem(doc->dump(), std::filesystem::path("/"), where);
    if (p) return checkedAgainst(std::move(*p), metadata, where);
    looked += std::string(looked.empty() ? "" : "; ") + "the problem it records cannot be read: " + p.error().message;
  }
  if (looked.empty()) looked = "it names no problem file and records no problem";
  return makeError(ErrorKind::Invalid, traceName + ": cannot find the problem the trace was planned on (" + looked +
                                           "); give it with --problem FILE");
}

}  // namespace hyposcope
