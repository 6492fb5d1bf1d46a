// The standard trace metadata block and the content hashes of the maps it names.
#include "hyposcope/trace/trace_metadata.hpp"

#include <bit>
#include <cstdio>

#include "hyposcope/base/build_info.hpp"

namespace hyposcope {
namespace {

constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ull;
constexpr std::uint64_t kFnvPrime = 0x100000001b3ull;

void mix(std::uint64_t& h, std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) {
    h ^= (v >> (8 * i)) & 0xFFu;
    h *= kFnvPrime;
  }
}

}  // namespace

std::uint64_t costMapContentHash(const CostMap& map) {
  std::uint64_t h = kFnvOffset;
  mix(h, static_cast<std::uint32_t>(map.width()), 4);
  mix(h, static_cast<std::uint32_t>(map.height()), 4);
  mix(h, std::bit_cast<std::uint64_t>(map.resolution()), 8);
  mix(h, std::bit_cast<std::uint64_t>(map.origin().x), 8);
  mix(h, std::bit_cast<std::uint64_t>(map.origin().y), 8);
  mix(h, std::bit_cast<std::uint64_t>(map.origin().yaw), 8);
  for (std::uint8_t c : map.data()) {
    h ^= c;
    h *= kFnvPrime;
  }
  return h;
}

std::string costMapContentHashString(const CostMap& map) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "fnv1a64:%016llx", static_cast<unsigned long long>(costMapContentHash(map)));
  return buf;
}

nlohmann::json traceMetadata(const Problem& problem) {
  using nlohmann::json;
  const BuildInfo& b = buildInfo();
  json maps = json::array();
  for (std::size_t i = 0; i < problem.world.size(); ++i) {
    const CostMap& m = problem.world.at(i);
    maps.push_back({{"path", i < problem.mapPaths.size() ? json(problem.mapPaths[i]) : json(nullptr)},
                    {"hash", costMapContentHashString(m)},
                    {"width", m.width()},
                    {"height", m.height()},
                    {"resolution", m.resolution()},
                    {"origin", {m.origin().x, m.origin().y, m.origin().yaw}}});
  }
  json goal = {{"x", problem.goal.x},
               {"y", problem.goal.y},
               {"positionTolerance", problem.goal.positionTolerance},
               {"headingTolerance", problem.goal.headingTolerance}};
  goal["heading"] = problem.goal.heading ? json(*problem.goal.heading) : json(nullptr);
  const VehicleParams& v = problem.vehicle;
  const PlannerParams& p = problem.planner;
  json meta = {{"format", "hyposcope-trace-metadata"},
          {"version", kTraceMetadataVersion},
          {"build", {{"version", b.version}, {"gitRev", b.gitRev}, {"buildType", b.buildType}, {"compiler", b.compiler}}},
          {"problem",
           {{"name", problem.name},
            {"start", {{"x", problem.start.x}, {"y", problem.start.y}, {"heading", problem.start.heading},
                       {"speed", problem.start.speed}}},
            {"goal", goal}}},
          {"maps", maps},
          {"vehicle",
           {{"length", v.length}, {"width", v.width}, {"maxSpeed", v.maxSpeed}, {"maxAcceleration", v.maxAcceleration},
            {"maxDeceleration", v.maxDeceleration}, {"maxLateralAcceleration", v.maxLateralAcceleration},
            {"minTurningRadius", v.minTurningRadius}, {"terrainSpeedFloor", v.terrainSpeedFloor}}},
          {"lattice", {{"spacing", problem.lattice.spacing}, {"speedLevels", problem.lattice.speedLevels}}},
          {"planner",
           {{"mode", modeName(p.mode)}, {"timeLimit", p.timeLimit}, {"initialEpsilon", p.initialEpsilon},
            {"epsilonStep", p.epsilonStep}, {"clockCheckInterval", p.clockCheckInterval},
            {"unknownPolicy", unknownPolicyName(p.unknownPolicy)}, {"unknownCost", p.unknownCost},
            {"rerouteTimeShare", p.rerouteTimeShare}, {"rerouteMaxExpansions", p.rerouteMaxExpansions},
            {"failedReroutePenalty", p.failedReroutePenalty},
            {"goalReroutes", rerouteSearchName(p.goalReroutes)}, {"revisionScope", revisionScopeName(p.revisionScope)},
            {"hypothesisHeuristic", hypothesisHeuristicName(p.hypothesisHeuristic)}}},
          {"mode", modeName(p.mode)}};
  // Where the problem can be found again (DebugSession, `hyposcope render`): its file, and the
  // whole document with absolute map paths for when the file has moved.
  if (problem.lattice.reverse) {  // recorded only when on: traces without reverse driving are as before
    meta["vehicle"]["maxReverseSpeed"] = v.maxReverseSpeed;
    meta["lattice"]["reverse"] = true;
    meta["lattice"]["reverseSpeedLevels"] = problem.lattice.reverseSpeedLevels;
    meta["lattice"]["directionChangeCost"] = problem.lattice.directionChangeCost;
    meta["lattice"]["reverseTimeCost"] = problem.lattice.reverseTimeCost;
  }
  if (!problem.sourceFile.empty()) meta["problem"]["file"] = problem.sourceFile.string();
  meta["problem"]["document"] = problemToJson(problem, true);
  for (std::size_t i = 0; i < problem.world.size() && i < problem.mapPaths.size(); ++i) {
    meta["maps"][i]["file"] = mapFile(problem, i).string();
  }
  return meta;
}

}  // namespace hyposcope
