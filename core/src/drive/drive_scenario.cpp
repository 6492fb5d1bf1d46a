#include "hyposcope/drive/drive_scenario.hpp"

#include <cmath>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "gen/drive.hpp"
#include "hyposcope/base/rng.hpp"
#include "hyposcope/world/map_io.hpp"

namespace hyposcope {

namespace {

using nlohmann::json;

Result<double> number(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key)) return makeError(ErrorKind::Invalid, where + ": missing '" + key + "'");
  if (!j[key].is_number()) return makeError(ErrorKind::Invalid, where + ": '" + key + "' must be a number");
  const double v = j[key].get<double>();
  if (!std::isfinite(v)) return makeError(ErrorKind::Invalid, where + ": '" + key + "' must be finite");
  return v;
}

Result<void> onlyKeys(const json& j, std::initializer_list<const char*> keys, const std::string& where) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool known = false;
    for (const char* k : keys) known = known || it.key() == k;
    if (!known) return makeError(ErrorKind::Invalid, where + ": unknown key '" + it.key() + "'");
  }
  return {};
}

Result<void> readDriveBlock(const json& d, DriveConfig& c, const std::string& src) {
  const std::string where = src + ": drive";
  if (!d.is_object()) return makeError(ErrorKind::Invalid, where + " must be an object");
  if (auto k = onlyKeys(d, {"cycle_hz", "time_cap", "stuck_cycles", "expansions_per_cycle", "seconds_per_cycle"}, where); !k) return k;
  auto get = [&](const char* key, double lo, double hi, auto& out) -> Result<void> {
    if (!d.contains(key)) return {};
    auto v = number(d, key, where);
    if (!v) return v.error();
    if (*v < lo || *v > hi) {
      return makeError(ErrorKind::Invalid, where + ": '" + key + "' must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    out = static_cast<std::remove_reference_t<decltype(out)>>(*v);
    return {};
  };
  if (auto r = get("cycle_hz", 0.1, 50.0, c.cycleHz); !r) return r;
  if (auto r = get("time_cap", 1.0, 86400.0, c.timeCap); !r) return r;
  if (auto r = get("stuck_cycles", 1.0, 10000.0, c.stuckCycles); !r) return r;
  if (auto r = get("expansions_per_cycle", 0.0, 1e9, c.expansionsPerCycle); !r) return r;
  if (auto r = get("seconds_per_cycle", 0.0, 3600.0, c.secondsPerCycle); !r) return r;
  return {};
}

Result<void> readStartGoal(const json& j, DriveScenario& s, const std::string& src) {
  if (j.contains("start")) {
    const json& st = j["start"];
    if (!st.is_object()) return makeError(ErrorKind::Invalid, src + ": start must be an object");
    if (auto k = onlyKeys(st, {"x", "y", "heading", "speed"}, src + ": start"); !k) return k;
    StartState v;
    auto x = number(st, "x", src + ": start"), y = number(st, "y", src + ": start");
    if (!x) return x.error();
    if (!y) return y.error();
    v.x = *x, v.y = *y;
    for (auto [key, out] : {std::pair{"heading", &v.heading}, std::pair{"speed", &v.speed}}) {
      if (!st.contains(key)) continue;
      auto n = number(st, key, src + ": start");
      if (!n) return n.error();
      *out = *n;
    }
    if (v.speed < 0.0) return makeError(ErrorKind::Invalid, src + ": start: 'speed' must be >= 0");
    s.start = v;
  }
  if (j.contains("goal")) {
    const json& g = j["goal"];
    if (!g.is_object()) return makeError(ErrorKind::Invalid, src + ": goal must be an object");
    if (auto k = onlyKeys(g, {"x", "y", "tolerance"}, src + ": goal"); !k) return k;
    GoalRegion v;
    auto x = number(g, "x", src + ": goal"), y = number(g, "y", src + ": goal");
    if (!x) return x.error();
    if (!y) return y.error();
    v.x = *x, v.y = *y;
    v.positionTolerance = s.params.drive.goalTolerance;
    if (g.contains("tolerance")) {
      auto t = number(g, "tolerance", src + ": goal");
      if (!t || *t <= 0.0) return makeError(ErrorKind::Invalid, src + ": goal: 'tolerance' must be a number > 0");
      v.positionTolerance = *t;
    }
    s.goal = v;
  }
  return {};
}

StartState routeStart(const gen::Route& route) {
  const Pose2 p = gen::alongRoute(route, 0.0);
  return {p.x, p.y, p.yaw, 0.5};
}

}  // namespace

Result<DriveScenario> parseDriveScenario(const std::string& text, const std::filesystem::path& baseDir,
                                         const std::string& src) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    return makeError(ErrorKind::Parse, src + ": not JSON: " + e.what());
  }
  if (!j.is_object() || j.value("format", "") != kDriveScenarioFormat) {
    return makeError(ErrorKind::Invalid, src + ": expected \"format\": \"" + kDriveScenarioFormat + "\"");
  }
  if (j.value("version", 0) != kDriveScenarioVersion) {
    return makeError(ErrorKind::Version, src + ": version must be " + std::to_string(kDriveScenarioVersion));
  }
  if (auto k = onlyKeys(j, {"format", "version", "name", "preset", "seed", "set", "truth_map", "resolution", "start", "goal", "drive"}, src); !k) {
    return k.error();
  }
  DriveScenario s;
  const std::string preset = j.value("preset", std::string("demo"));
  if (preset == "demo") s.params = demoParams();
  else if (preset == "field221") s.params = field221Params();
  else if (preset == "import") s.params = importParams();
  else return makeError(ErrorKind::Invalid, src + ": preset must be demo, field221 or import, got '" + preset + "'");
  s.name = j.value("name", std::filesystem::path(src).stem().string());
  if (j.contains("seed")) {
    if (!j["seed"].is_number_unsigned()) return makeError(ErrorKind::Invalid, src + ": seed must be an unsigned integer");
    s.params.seed = j["seed"].get<std::uint64_t>();
  }
  if (j.contains("set")) {
    if (!j["set"].is_object()) return makeError(ErrorKind::Invalid, src + ": set must be an object of generator parameters");
    for (auto it = j["set"].begin(); it != j["set"].end(); ++it) {
      if (!it->is_number()) return makeError(ErrorKind::Invalid, src + ": set." + it.key() + " must be a number");
      if (auto r = setGeneratorParam(s.params, it.key(), it->get<double>()); !r) {
        return makeError(ErrorKind::Invalid, src + ": set: " + r.error().message);
      }
    }
  }
  if (j.contains("truth_map")) {
    if (!j["truth_map"].is_string()) return makeError(ErrorKind::Invalid, src + ": truth_map must be a path");
    std::filesystem::path m = j["truth_map"].get<std::string>();
    s.truthMap = m.is_absolute() ? m : baseDir / m;
    if (j.contains("resolution")) {
      auto r = number(j, "resolution", src);
      if (!r || *r <= 0.0) return makeError(ErrorKind::Invalid, src + ": resolution must be a number > 0");
      s.mapResolution = *r;
    }
  }
  if (auto r = readStartGoal(j, s, src); !r) return r.error();
  if (s.truthMap && (!s.start || !s.goal)) {
    return makeError(ErrorKind::Invalid, src + ": a scenario on a truth_map needs its start and goal");
  }
  if (j.contains("drive")) {
    if (auto r = readDriveBlock(j["drive"], s.config, src); !r) return r.error();
  }
  s.planner.timeLimit = 0.0;  // the per-cycle budget decides (DriveConfig)
  return s;
}

Result<DriveScenario> readDriveScenario(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return makeError(ErrorKind::Io, file.string() + ": cannot open the scenario");
  std::ostringstream text;
  text << in.rdbuf();
  return parseDriveScenario(text.str(), std::filesystem::absolute(file).parent_path(), file.string());
}

Result<DriveWorld> makeDriveWorld(const DriveScenario& s, int index) {
  const std::uint64_t seed = s.params.seed + static_cast<std::uint64_t>(index) * 0x9E3779B97F4A7C15ull;
  DriveWorld w;
  w.vehicle = s.params.vehicle;
  w.lattice = s.params.lattice;
  w.planner = s.planner;
  auto drift = std::make_shared<std::vector<Pose2>>(1, Pose2{});  // per cycle, a random walk from zero
  auto walk = std::make_shared<Rng>(Rng::derive(seed, 0xD21F7));
  const gen::DriftBias bias = gen::drawDriftBias(seed);
  const PerceptionParams perception = s.params.perception;
  // Cycle 0 starts the walk again, so the same world drives the same way every time.
  auto driftAt = [drift, walk, bias, perception, seed](int cycle, double heading) {
    if (cycle == 0) {
      drift->assign(1, Pose2{});
      *walk = Rng::derive(seed, 0xD21F7);
    }
    while (static_cast<int>(drift->size()) <= cycle) {
      Pose2 d = drift->back();
      gen::stepDrift(perception, *walk, bias, heading, d);
      drift->push_back(d);
    }
    return (*drift)[static_cast<std::size_t>(cycle)];
  };
  w.drift = [driftAt](int cycle, const Pose2& robot) { return driftAt(cycle, robot.yaw); };
  if (s.truthMap) {
    Result<CostMap> truth = s.truthMap->extension() == ".map" ? readMovingAiMap(*s.truthMap, s.mapResolution)
                                                             : readRosMap(*s.truthMap);
    if (!truth) return truth.error();
    auto grid = std::make_shared<GridTruth>(GridTruth::build(*truth, perception.pieceSize));
    w.truth = std::move(truth).value();
    w.perceive = [grid, perception, seed](const Pose2& robot, int cycle) {
      return perceiveGrid(*grid, perception, robot, Pose2{}, seed, cycle);
    };
  } else {
    auto field = std::make_shared<Field>(generateField(s.params.field, seed));
    w.truth = field->truth;
    w.perceive = [field, perception, seed](const Pose2& robot, int cycle) {
      return perceive(*field, perception, robot, Pose2{}, seed, cycle);
    };
    if (!s.start) w.start = routeStart(field->route);
    if (!s.goal) {
      w.goal.x = field->route.back()[0];
      w.goal.y = field->route.back()[1];
      w.goal.positionTolerance = s.params.drive.goalTolerance;
    }
  }
  if (s.start) w.start = *s.start;
  if (s.goal) w.goal = *s.goal;
  if (!w.truth.worldToCell(w.start.x, w.start.y)) return makeError(ErrorKind::Invalid, s.name + ": the start lies outside the ground truth");
  if (!w.truth.worldToCell(w.goal.x, w.goal.y)) return makeError(ErrorKind::Invalid, s.name + ": the goal lies outside the ground truth");
  return w;
}

}  // namespace hyposcope
