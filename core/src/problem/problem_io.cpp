// Problem files: versioned JSON read with nlohmann-json. Field ranges come
// from parameterSpecs() in params.cpp. Every error names the file and the field; no exception
// leaves this file. Schema in docs/formats.md, "Problem files".
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <sstream>
#include <string>

#include "hyposcope/world/map_io.hpp"
#include "hyposcope/problem/problem.hpp"
#include "base/json_io.hpp"

namespace hyposcope {
namespace {

using nlohmann::json;
using namespace jsonio;  // NOLINT(google-build-using-namespace): file-local helpers

constexpr const char* kProblemFormat = "hyposcope-problem";

// A finite number; `field` is the dotted name used in messages.
Result<double> getNumber(const json& v, const std::string& source, const std::string& field) {
  if (!v.is_number())
    return fieldError(ErrorKind::Invalid, source, field, "expected a number, got " + v.dump());
  const double d = v.get<double>();
  if (!std::isfinite(d))
    return fieldError(ErrorKind::Invalid, source, field, "expected a finite number");
  return d;
}

Result<void> readOptional(const json& obj, const char* key, const std::string& source,
                          const std::string& where, double& out) {
  const auto it = obj.find(key);
  if (it == obj.end()) return {};
  auto d = getNumber(*it, source, where + "." + key);
  if (!d.ok()) return d.error();
  out = *d;
  return {};
}

Result<void> readRequired(const json& obj, const char* key, const std::string& source,
                          const std::string& where, double& out) {
  if (!obj.contains(key))
    return fieldError(ErrorKind::Invalid, source, where + "." + key, "missing (required)");
  return readOptional(obj, key, source, where, out);
}

const ParamSpec* findSpec(std::string_view group, std::string_view name) {
  for (const auto& s : parameterSpecs()) {
    if (s.group == group && s.name == name) return &s;
  }
  return nullptr;
}

bool isIntegerParam(std::string_view name) {
  return name == "clock_check_interval" || name == "unknown_cost" ||
         name == "reroute_max_expansions";
}

// Reads one declared numeric parameter, checking its declared range before storing it, so no
// value is ever narrowed or clamped silently.
Result<double> readParam(const json& v, const std::string& source, std::string_view group,
                         const std::string& name) {
  const std::string field = std::string(group) + "." + name;
  const ParamSpec* spec = findSpec(group, name);
  if (spec == nullptr) return fieldError(ErrorKind::Invalid, source, field, "unknown key");
  if (isIntegerParam(name) && !v.is_number_integer()) {
    return fieldError(ErrorKind::Invalid, source, field, "expected an integer, got " + v.dump());
  }
  auto d = getNumber(v, source, field);
  if (!d.ok()) return d;
  if (*d < spec->min || *d > spec->max) {
    std::ostringstream os;
    os << "value " << *d << " outside the declared range [" << spec->min << ", " << spec->max
       << "]";
    return fieldError(ErrorKind::Invalid, source, field, os.str());
  }
  return d;
}

using Setter = std::function<void(Problem&, double)>;

const std::map<std::string, Setter>& vehicleSetters() {
  static const std::map<std::string, Setter> m = {
      {"length", [](Problem& p, double v) { p.vehicle.length = v; }},
      {"width", [](Problem& p, double v) { p.vehicle.width = v; }},
      {"max_speed", [](Problem& p, double v) { p.vehicle.maxSpeed = v; }},
      {"max_acceleration", [](Problem& p, double v) { p.vehicle.maxAcceleration = v; }},
      {"max_deceleration", [](Problem& p, double v) { p.vehicle.maxDeceleration = v; }},
      {"max_lateral_acceleration",
       [](Problem& p, double v) { p.vehicle.maxLateralAcceleration = v; }},
      {"min_turning_radius", [](Problem& p, double v) { p.vehicle.minTurningRadius = v; }},
      {"terrain_speed_floor", [](Problem& p, double v) { p.vehicle.terrainSpeedFloor = v; }},
      {"max_reverse_speed", [](Problem& p, double v) { p.vehicle.maxReverseSpeed = v; }},
  };
  return m;
}

const std::map<std::string, Setter>& plannerSetters() {
  static const std::map<std::string, Setter> m = {
      {"time_limit", [](Problem& p, double v) { p.planner.timeLimit = v; }},
      {"initial_epsilon", [](Problem& p, double v) { p.planner.initialEpsilon = v; }},
      {"epsilon_step", [](Problem& p, double v) { p.planner.epsilonStep = v; }},
      {"clock_check_interval",
       [](Problem& p, double v) { p.planner.clockCheckInterval = static_cast<int>(v); }},
      {"unknown_cost",
       [](Problem& p, double v) { p.planner.unknownCost = static_cast<std::uint8_t>(v); }},
      {"reroute_time_share", [](Problem& p, double v) { p.planner.rerouteTimeShare = v; }},
      {"reroute_max_expansions",
       [](Problem& p, double v) { p.planner.rerouteMaxExpansions = static_cast<std::int64_t>(v); }},
      {"failed_reroute_penalty", [](Problem& p, double v) { p.planner.failedReroutePenalty = v; }},
  };
  return m;
}

std::set<std::string> keysOf(const std::map<std::string, Setter>& m, std::set<std::string> extra) {
  for (const auto& [k, v] : m) extra.insert(k);
  return extra;
}

Result<void> readGroup(const json& j, const char* group,
                       const std::map<std::string, Setter>& setters,
                       const std::set<std::string>& otherKeys, const std::string& source,
                       Problem& p) {
  const auto it = j.find(group);
  if (it == j.end()) return {};
  if (!it->is_object()) return fieldError(ErrorKind::Invalid, source, group, "expected an object");
  if (auto r = checkKeys(*it, keysOf(setters, otherKeys), source, group); !r.ok()) return r;
  for (const auto& [name, set] : setters) {
    const auto v = it->find(name);
    if (v == it->end()) continue;
    auto d = readParam(*v, source, group, name);
    if (!d.ok()) return d.error();
    set(p, *d);
  }
  return {};
}

Result<void> readStartGoal(const json& j, const std::string& source, Problem& p) {
  const auto s = j.find("start");
  if (s == j.end() || !s->is_object())
    return fieldError(ErrorKind::Invalid, source, "start", "expected an object");
  if (auto r = checkKeys(*s, {"x", "y", "heading", "speed"}, source, "start"); !r.ok()) return r;
  for (const auto& r : {readRequired(*s, "x", source, "start", p.start.x),
                        readRequired(*s, "y", source, "start", p.start.y),
                        readOptional(*s, "heading", source, "start", p.start.heading),
                        readOptional(*s, "speed", source, "start", p.start.speed)}) {
    if (!r.ok()) return r;
  }
  if (p.start.speed < 0.0)
    return fieldError(ErrorKind::Invalid, source, "start.speed", "expected a speed >= 0");
  const auto g = j.find("goal");
  if (g == j.end() || !g->is_object())
    return fieldError(ErrorKind::Invalid, source, "goal", "expected an object");
  if (auto r = checkKeys(*g, {"x", "y", "heading", "position_tolerance", "heading_tolerance"},
                         source, "goal");
      !r.ok()) {
    return r;
  }
  for (const auto& r :
       {readRequired(*g, "x", source, "goal", p.goal.x),
        readRequired(*g, "y", source, "goal", p.goal.y),
        readOptional(*g, "position_tolerance", source, "goal", p.goal.positionTolerance),
        readOptional(*g, "heading_tolerance", source, "goal", p.goal.headingTolerance)}) {
    if (!r.ok()) return r;
  }
  if (const auto h = g->find("heading"); h != g->end() && !h->is_null()) {
    auto d = getNumber(*h, source, "goal.heading");
    if (!d.ok()) return d.error();
    p.goal.heading = *d;
  }
  return {};
}

// A list of speeds (lattice.speed_levels, lattice.reverse_speed_levels); absent keeps `out`.
Result<void> readSpeedList(const json& lattice, const char* key, const std::string& source, std::vector<double>& out) {
  const auto s = lattice.find(key);
  if (s == lattice.end()) return {};
  const std::string field = std::string("lattice.") + key;
  if (!s->is_array()) return fieldError(ErrorKind::Invalid, source, field, "expected an array");
  out.clear();
  for (std::size_t i = 0; i < s->size(); ++i) {
    auto d = getNumber((*s)[i], source, field + "[" + std::to_string(i) + "]");
    if (!d.ok()) return d.error();
    out.push_back(*d);
  }
  return {};
}

// An option named by a string (planner.goal_reroutes, ...); absent keeps `out`.
template <typename T, typename Parse>
Result<void> readNamedOption(const json& planner, const char* key, Parse parse, const std::string& source, T& out) {
  const auto it = planner.find(key);
  if (it == planner.end()) return {};
  const std::string field = std::string("planner.") + key;
  if (!it->is_string()) return fieldError(ErrorKind::Invalid, source, field, "expected a string");
  auto value = parse(it->get<std::string>());
  if (!value.ok()) return fieldError(ErrorKind::Invalid, source, field, value.error().message);
  out = *value;
  return {};
}

Result<void> readLatticeAndPlanner(const json& j, const std::string& source, Problem& p) {
  if (auto r = readGroup(j, "vehicle", vehicleSetters(), {}, source, p); !r.ok()) return r;
  if (auto r = readGroup(j, "lattice",
                         {{"spacing", [](Problem& q, double v) { q.lattice.spacing = v; }},
                          {"direction_change_cost", [](Problem& q, double v) { q.lattice.directionChangeCost = v; }},
                          {"reverse_time_cost", [](Problem& q, double v) { q.lattice.reverseTimeCost = v; }}},
                         {"speed_levels", "reverse", "reverse_speed_levels"}, source, p);
      !r.ok()) {
    return r;
  }
  if (const auto l = j.find("lattice"); l != j.end()) {
    if (auto r = readSpeedList(*l, "speed_levels", source, p.lattice.speedLevels); !r.ok()) return r;
    if (auto r = readSpeedList(*l, "reverse_speed_levels", source, p.lattice.reverseSpeedLevels); !r.ok()) return r;
    if (const auto rv = l->find("reverse"); rv != l->end()) {
      if (!rv->is_boolean()) return fieldError(ErrorKind::Invalid, source, "lattice.reverse", "expected true or false");
      p.lattice.reverse = rv->get<bool>();
    }
  }
  if (auto r = readGroup(j, "planner", plannerSetters(),
                         {"mode", "unknown_policy", "goal_reroutes", "revision_scope", "hypothesis_heuristic"}, source, p);
      !r.ok())
    return r;
  if (const auto pl = j.find("planner"); pl != j.end()) {
    if (const auto m = pl->find("mode"); m != pl->end()) {
      if (!m->is_string())
        return fieldError(ErrorKind::Invalid, source, "planner.mode", "expected a string");
      auto mode = parseMode(m->get<std::string>());
      if (!mode.ok())
        return fieldError(ErrorKind::Invalid, source, "planner.mode", mode.error().message);
      p.planner.mode = *mode;
    }
    if (const auto u = pl->find("unknown_policy"); u != pl->end()) {
      if (!u->is_string())
        return fieldError(ErrorKind::Invalid, source, "planner.unknown_policy",
                          "expected a string");
      auto policy = parseUnknownPolicy(u->get<std::string>());
      if (!policy.ok())
        return fieldError(ErrorKind::Invalid, source, "planner.unknown_policy",
                          policy.error().message);
      p.planner.unknownPolicy = *policy;
    }
    if (auto r = readNamedOption(*pl, "goal_reroutes", parseRerouteSearch, source, p.planner.goalReroutes); !r.ok())
      return r;
    if (auto r = readNamedOption(*pl, "revision_scope", parseRevisionScope, source, p.planner.revisionScope); !r.ok())
      return r;
    if (auto r = readNamedOption(*pl, "hypothesis_heuristic", parseHypothesisHeuristic, source,
                                 p.planner.hypothesisHeuristic);
        !r.ok())
      return r;
  }
  for (const auto& r : {validate(p.vehicle), validate(p.lattice), validate(p.planner)}) {
    if (!r.ok()) return makeError(r.error().kind, source + ": " + r.error().message);
  }
  return {};
}

Result<void> checkFinite(const Problem& p, const std::string& source) {
  const std::pair<const char*, double> values[] = {
      {"start.x", p.start.x},
      {"start.y", p.start.y},
      {"start.heading", p.start.heading},
      {"start.speed", p.start.speed},
      {"goal.x", p.goal.x},
      {"goal.y", p.goal.y},
      {"goal.position_tolerance", p.goal.positionTolerance},
      {"goal.heading_tolerance", p.goal.headingTolerance},
      {"goal.heading", p.goal.heading.value_or(0.0)}};
  for (const auto& [name, v] : values) {
    if (!std::isfinite(v))
      return fieldError(ErrorKind::Invalid, source, name, "expected a finite number");
  }
  return {};
}

}  // namespace

Result<Problem> parseProblem(const std::string& text, const std::filesystem::path& baseDir,
                             const std::string& sourceName) {
  try {
    auto parsed = parseJson(text, sourceName);
    if (!parsed.ok()) return parsed.error();
    const json& j = *parsed;
    if (auto r = checkHeader(j, kProblemFormat, kProblemFormatVersion, sourceName); !r.ok())
      return r.error();
    if (auto r = checkKeys(
            j,
            {"format", "version", "name", "maps", "start", "goal", "vehicle", "lattice", "planner"},
            sourceName, "");
        !r.ok()) {
      return r.error();
    }
    Problem p;
    if (const auto n = j.find("name"); n != j.end()) {
      if (!n->is_string())
        return fieldError(ErrorKind::Invalid, sourceName, "name", "expected a string");
      p.name = n->get<std::string>();
    }
    const auto maps = j.find("maps");
    if (maps == j.end() || !maps->is_array() || maps->empty()) {
      return fieldError(ErrorKind::Invalid, sourceName, "maps",
                        "expected a non-empty array of map paths, newest first");
    }
    for (std::size_t i = 0; i < maps->size(); ++i) {
      if (!(*maps)[i].is_string() || (*maps)[i].get<std::string>().empty()) {
        return fieldError(ErrorKind::Invalid, sourceName, "maps[" + std::to_string(i) + "]",
                          "expected a path string");
      }
      p.mapPaths.push_back((*maps)[i].get<std::string>());
    }
    if (auto r = readStartGoal(j, sourceName, p); !r.ok()) return r.error();
    if (auto r = readLatticeAndPlanner(j, sourceName, p); !r.ok()) return r.error();
    if (p.mapPaths.size() > kMaxHypotheses) {
      return fieldError(
          ErrorKind::TooLarge, sourceName, "maps",
          std::to_string(p.mapPaths.size()) + " maps, at most " + std::to_string(kMaxHypotheses));
    }
    std::vector<CostMap> costMaps;
    for (std::size_t i = 0; i < p.mapPaths.size(); ++i) {
      std::filesystem::path path = p.mapPaths[i];
      if (path.is_relative()) path = baseDir / path;
      auto m = loadCostMap(path);
      if (!m.ok()) {
        return fieldError(m.error().kind, sourceName, "maps[" + std::to_string(i) + "]",
                          m.error().message);
      }
      costMaps.push_back(std::move(m).value());
    }
    auto world = WorldStack::create(std::move(costMaps));
    if (!world.ok())
      return makeError(world.error().kind, sourceName + ": " + world.error().message);
    p.world = std::move(world).value();
    std::error_code ec;
    p.mapDir = std::filesystem::absolute(baseDir, ec).lexically_normal();
    if (auto r = validateProblem(p, sourceName); !r.ok()) return r.error();
    return p;
  } catch (const json::exception& e) {
    return makeError(ErrorKind::Parse, sourceName + ": " + e.what());
  }
}

Result<Problem> readProblem(const std::filesystem::path& file) {
  auto text = readText(file, "problem file");
  if (!text.ok()) return text.error();
  auto p = parseProblem(*text, file.parent_path(), file.string());
  if (!p) return p;
  std::error_code ec;
  p->sourceFile = std::filesystem::absolute(file, ec).lexically_normal();
  return p;
}

std::filesystem::path mapFile(const Problem& p, std::size_t i) {
  const std::filesystem::path path = i < p.mapPaths.size() ? p.mapPaths[i] : std::string();
  return path.is_relative() && !p.mapDir.empty() && !path.empty() ? (p.mapDir / path).lexically_normal() : path;
}

Result<void> validateProblem(const Problem& p, const std::string& sourceName) {
  if (auto r = checkFinite(p, sourceName); !r.ok()) return r;
  if (p.world.size() == 0)
    return makeError(ErrorKind::Invalid, sourceName + ": the problem has no maps");
  if (!p.world.insideAny(p.start.x, p.start.y)) {
    const Bounds2 b = p.world.worldBounds();
    std::ostringstream os;
    os << "(" << p.start.x << ", " << p.start.y << ") lies outside every map (union of bounds x "
       << b.minX << ".." << b.maxX << ", y " << b.minY << ".." << b.maxY << ")";
    return fieldError(ErrorKind::Invalid, sourceName, "start", os.str());
  }
  if (!p.world.insideAny(p.goal.x, p.goal.y)) {
    std::ostringstream os;
    os << "(" << p.goal.x << ", " << p.goal.y << ") lies outside every map";
    return fieldError(ErrorKind::Invalid, sourceName, "goal", os.str());
  }
  if (p.goal.positionTolerance <= 0.0) {
    return fieldError(ErrorKind::Invalid, sourceName, "goal.position_tolerance",
                      "expected a value > 0 (m)");
  }
  if (p.goal.headingTolerance <= 0.0 || p.goal.headingTolerance > std::numbers::pi) {
    return fieldError(ErrorKind::Invalid, sourceName, "goal.heading_tolerance",
                      "expected a value in (0, pi] (rad)");
  }
  if (p.start.speed < 0.0 || p.start.speed > p.vehicle.maxSpeed) {
    return fieldError(ErrorKind::Invalid, sourceName, "start.speed",
                      "expected 0 <= speed <= vehicle.max_speed");
  }
  for (const auto& r : {validate(p.vehicle), validate(p.lattice), validate(p.planner)}) {
    if (!r.ok()) return makeError(r.error().kind, sourceName + ": " + r.error().message);
  }
  return {};
}

Result<void> writeProblem(const Problem& p, const std::filesystem::path& file) {
  const std::string source = file.string();
  if (auto r = checkFinite(p, source); !r.ok()) return r;
  for (const auto& r : {validate(p.vehicle), validate(p.lattice), validate(p.planner)}) {
    if (!r.ok()) return makeError(r.error().kind, source + ": " + r.error().message);
  }
  if (p.mapPaths.empty())
    return fieldError(ErrorKind::Invalid, source, "maps", "expected at least one map path");
  return writeText(problemToJson(p).dump(2) + "\n", file);
}

json problemToJson(const Problem& p, bool absoluteMaps) {
  json j;
  j["format"] = kProblemFormat;
  j["version"] = kProblemFormatVersion;
  j["name"] = p.name;
  j["maps"] = p.mapPaths;
  if (absoluteMaps) {
    for (std::size_t i = 0; i < p.mapPaths.size(); ++i) j["maps"][i] = mapFile(p, i).string();
  }
  j["start"] = {
      {"x", p.start.x}, {"y", p.start.y}, {"heading", p.start.heading}, {"speed", p.start.speed}};
  j["goal"] = {{"x", p.goal.x},
               {"y", p.goal.y},
               {"heading", p.goal.heading ? json(*p.goal.heading) : json(nullptr)},
               {"position_tolerance", p.goal.positionTolerance},
               {"heading_tolerance", p.goal.headingTolerance}};
  const VehicleParams& v = p.vehicle;
  j["vehicle"] = {{"length", v.length},
                  {"width", v.width},
                  {"max_speed", v.maxSpeed},
                  {"max_acceleration", v.maxAcceleration},
                  {"max_deceleration", v.maxDeceleration},
                  {"max_lateral_acceleration", v.maxLateralAcceleration},
                  {"min_turning_radius", v.minTurningRadius},
                  {"terrain_speed_floor", v.terrainSpeedFloor}};
  j["lattice"] = {{"spacing", p.lattice.spacing}, {"speed_levels", p.lattice.speedLevels}};
  if (p.lattice.reverse) {  // written only when on, so files without reverse driving stay as they were
    j["vehicle"]["max_reverse_speed"] = v.maxReverseSpeed;
    j["lattice"]["reverse"] = true;
    j["lattice"]["reverse_speed_levels"] = p.lattice.reverseSpeedLevels;
    j["lattice"]["direction_change_cost"] = p.lattice.directionChangeCost;
    j["lattice"]["reverse_time_cost"] = p.lattice.reverseTimeCost;
  }
  const PlannerParams& pl = p.planner;
  j["planner"] = {{"mode", std::string(modeName(pl.mode))},
                  {"time_limit", pl.timeLimit},
                  {"initial_epsilon", pl.initialEpsilon},
                  {"epsilon_step", pl.epsilonStep},
                  {"clock_check_interval", pl.clockCheckInterval},
                  {"unknown_policy", std::string(unknownPolicyName(pl.unknownPolicy))},
                  {"unknown_cost", int{pl.unknownCost}},
                  {"reroute_time_share", pl.rerouteTimeShare},
                  {"reroute_max_expansions", pl.rerouteMaxExpansions},
                  {"failed_reroute_penalty", pl.failedReroutePenalty}};
  // GEGRH's options are written only when they differ from the defaults, so that problem files
  // written before they existed (the shipped datasets) are written again byte for byte.
  const PlannerParams defaults;
  if (pl.goalReroutes != defaults.goalReroutes) j["planner"]["goal_reroutes"] = std::string(rerouteSearchName(pl.goalReroutes));
  if (pl.revisionScope != defaults.revisionScope) j["planner"]["revision_scope"] = std::string(revisionScopeName(pl.revisionScope));
  if (pl.hypothesisHeuristic != defaults.hypothesisHeuristic) {
    j["planner"]["hypothesis_heuristic"] = std::string(hypothesisHeuristicName(pl.hypothesisHeuristic));
  }
  return j;
}

}  // namespace hyposcope
