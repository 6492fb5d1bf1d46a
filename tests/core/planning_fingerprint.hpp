// A fingerprint of planning runs on shipped problems: for each (problem, mode) the status, the
// search counters, the cost and a hash of the path and trajectory, under an expansion budget (no
// deadline, so the runs are deterministic). tests/data/planning_fingerprint.json holds the
// fingerprint the planner gave before reverse driving existed; test_reverse.cpp checks that the
// planner with reverse driving off still gives it. Header-only so the same code can be compiled
// against an older tree to make that file again (docs/benchmark.md, "Reverse driving").
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hyposcope/problem/problem.hpp"
#include "hyposcope/search/planner.hpp"

namespace hyposcope::testing {

inline std::uint64_t fnv1a(std::uint64_t h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ULL;
  return h;
}

inline std::string pathHash(const SolveResult& r) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const LatticeState& s : r.path) {
    const std::int32_t v[4] = {s.x, s.y, s.heading, s.speed};
    h = fnv1a(h, v, sizeof v);
  }
  for (const TrajectoryPose& q : r.trajectory) {
    const float v[4] = {q.x, q.y, q.heading, q.speed};
    h = fnv1a(h, v, sizeof v);
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

struct FingerprintCase {
  const char* file;  // under datasets/
  Mode mode;
  std::size_t hypotheses;
};

inline const std::vector<FingerprintCase>& fingerprintCases() {
  static const std::vector<FingerprintCase> cases = {
      {"field221/field221-d00_c02.json", Mode::SH, 1},    {"field221/field221-d01_c10.json", Mode::SH, 1},
      {"field221/field221-d02_c07.json", Mode::VEH, 2},   {"field221/field221-d03_c09.json", Mode::GEH, 2},
      {"field221/field221-d04_c36.json", Mode::GEGRH, 2}, {"field221/field221-d05_c27.json", Mode::PEH, 2},
      {"field221/field221-d06_c09.json", Mode::GEGRH, 3}, {"demo/demo-d00_c03.json", Mode::SH, 1},
      {"demo/demo-d00_c04.json", Mode::GEGRH, 2},
  };
  return cases;
}

inline constexpr std::uint64_t kFingerprintExpansions = 1500;

// One JSON object per case; a case whose problem cannot be read records the error.
inline nlohmann::json planningFingerprint(const std::filesystem::path& datasets) {
  nlohmann::json out = nlohmann::json::array();
  for (const FingerprintCase& c : fingerprintCases()) {
    nlohmann::json j{{"problem", c.file}, {"mode", std::string(modeName(c.mode))}, {"hypotheses", c.hypotheses}};
    auto p = readProblem(datasets / c.file);
    if (!p) {
      j["error"] = p.error().message;
      out.push_back(j);
      continue;
    }
    if (c.hypotheses < p->world.size()) {
      p->world = p->world.newest(c.hypotheses);
      p->mapPaths.resize(c.hypotheses);
    }
    StopCondition stop;
    stop.maxExpansions = kFingerprintExpansions;
    const SolveResult r = makePlanner(c.mode)->solve(*p, stop, nullptr);
    j["status"] = std::string(solveStatusName(r.status));
    j["expansions"] = r.stats.expansions;
    j["reroute_expansions"] = r.stats.rerouteExpansions;
    j["generated"] = r.stats.generated;
    j["reroutes"] = r.stats.reroutes;
    j["revisions"] = r.stats.revisions;
    j["iterations"] = r.stats.iterations;
    j["search_cost"] = r.searchCost;
    j["path_duration"] = r.pathDuration;
    j["epsilon"] = r.epsilon;
    j["path_states"] = r.path.size();
    j["path_hash"] = pathHash(r);
    out.push_back(j);
  }
  return out;
}

}  // namespace hyposcope::testing
