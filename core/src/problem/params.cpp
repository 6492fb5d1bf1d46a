#include "hyposcope/problem/params.hpp"

#include <cmath>
#include <string>

namespace hyposcope {

std::string_view unknownPolicyName(UnknownPolicy p) {
  switch (p) {
    case UnknownPolicy::Lethal: return "lethal";
    case UnknownPolicy::Free: return "free";
    case UnknownPolicy::Costly: return "costly";
  }
  return "?";
}

Result<UnknownPolicy> parseUnknownPolicy(std::string_view name) {
  for (UnknownPolicy p : {UnknownPolicy::Lethal, UnknownPolicy::Free, UnknownPolicy::Costly}) {
    if (unknownPolicyName(p) == name) return p;
  }
  return makeError(ErrorKind::Invalid, "unknown policy '" + std::string(name) + "': expected lethal, free or costly");
}

std::string_view rerouteSearchName(RerouteSearch r) {
  switch (r) {
    case RerouteSearch::Backward: return "backward";
    case RerouteSearch::Forward: return "forward";
  }
  return "?";
}

Result<RerouteSearch> parseRerouteSearch(std::string_view name) {
  for (RerouteSearch r : {RerouteSearch::Backward, RerouteSearch::Forward}) {
    if (rerouteSearchName(r) == name) return r;
  }
  return makeError(ErrorKind::Invalid, "reroute search '" + std::string(name) + "': expected backward or forward");
}

std::string_view revisionScopeName(RevisionScope r) {
  switch (r) {
    case RevisionScope::State: return "state";
    case RevisionScope::Avoid: return "avoid";
  }
  return "?";
}

Result<RevisionScope> parseRevisionScope(std::string_view name) {
  for (RevisionScope r : {RevisionScope::State, RevisionScope::Avoid}) {
    if (revisionScopeName(r) == name) return r;
  }
  return makeError(ErrorKind::Invalid, "revision scope '" + std::string(name) + "': expected state or avoid");
}

std::string_view hypothesisHeuristicName(HypothesisHeuristic h) {
  switch (h) {
    case HypothesisHeuristic::Union: return "union";
    case HypothesisHeuristic::Mean: return "mean";
  }
  return "?";
}

Result<HypothesisHeuristic> parseHypothesisHeuristic(std::string_view name) {
  for (HypothesisHeuristic h : {HypothesisHeuristic::Union, HypothesisHeuristic::Mean}) {
    if (hypothesisHeuristicName(h) == name) return h;
  }
  return makeError(ErrorKind::Invalid, "hypothesis heuristic '" + std::string(name) + "': expected union or mean");
}

std::string_view modeName(Mode m) {
  switch (m) {
    case Mode::SH: return "sh";
    case Mode::VEH: return "veh";
    case Mode::PEH: return "peh";
    case Mode::GEH: return "geh";
    case Mode::GEGRH: return "gegrh";
  }
  return "?";
}

Result<Mode> parseMode(std::string_view name) {
  std::string lower(name);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (Mode m : kAllModes) {
    if (modeName(m) == lower) return m;
  }
  return makeError(ErrorKind::Invalid, "unknown mode '" + std::string(name) + "': expected sh, veh, peh, geh or gegrh");
}

const std::vector<ParamSpec>& parameterSpecs() {
  static const std::vector<ParamSpec> specs = [] {
    const VehicleParams v;
    const PlannerParams p;
    const LatticeParams l;
    return std::vector<ParamSpec>{
        {"vehicle", "length", "m", v.length, 0.1, 20.0, "footprint length along the heading"},
        {"vehicle", "width", "m", v.width, 0.1, 20.0, "footprint width"},
        {"vehicle", "max_speed", "m/s", v.maxSpeed, 0.01, 50.0, "top speed"},
        {"vehicle", "max_acceleration", "m/s^2", v.maxAcceleration, 0.01, 20.0, "longitudinal acceleration limit"},
        {"vehicle", "max_deceleration", "m/s^2", v.maxDeceleration, 0.01, 20.0, "longitudinal deceleration limit"},
        {"vehicle", "max_lateral_acceleration", "m/s^2", v.maxLateralAcceleration, 0.01, 20.0,
         "lateral acceleration limit: v <= sqrt(a_lat / |curvature|)"},
        {"vehicle", "min_turning_radius", "m", v.minTurningRadius, 0.1, 100.0, "tightest arc of any primitive"},
        {"vehicle", "terrain_speed_floor", "", v.terrainSpeedFloor, 0.01, 1.0,
         "fraction of top speed allowed on the costliest traversable cell (253)"},
        {"vehicle", "max_reverse_speed", "m/s", v.maxReverseSpeed, 0.01, 50.0,
         "top speed while reversing (lattice.reverse only), at most max_speed", true},
        {"lattice", "spacing", "m", l.spacing, 0.05, 20.0, "distance between lattice positions"},
        {"lattice", "direction_change_cost", "s", l.directionChangeCost, 0.0, 1e4,
         "cost of each change of direction (lattice.reverse only)", true},
        {"lattice", "reverse_time_cost", "", l.reverseTimeCost, 0.0, 100.0,
         "extra cost per second spent reversing (lattice.reverse only)", true},
        {"planner", "time_limit", "s", p.timeLimit, 0.0, 3600.0, "wall-clock deadline (0 = no deadline)"},
        {"planner", "initial_epsilon", "", p.initialEpsilon, 1.0, 100.0, "ARA* initial heuristic inflation"},
        {"planner", "epsilon_step", "", p.epsilonStep, 0.01, 99.0, "epsilon decrement after each solution"},
        {"planner", "clock_check_interval", "expansions", double(p.clockCheckInterval), 1, 1e6,
         "expansions between deadline checks"},
        {"planner", "unknown_cost", "", double(p.unknownCost), 0, 253, "cost of unknown cells under policy costly"},
        {"planner", "reroute_time_share", "", p.rerouteTimeShare, 0.01, 1.0,
         "fraction of the remaining time one reroute may use"},
        {"planner", "reroute_max_expansions", "expansions", double(p.rerouteMaxExpansions), 1, 1e9,
         "expansion budget of one reroute"},
        {"planner", "failed_reroute_penalty", "s", p.failedReroutePenalty, 0.0, 1e6,
         "cost charged to a hypothesis whose reroute failed"},
    };
  }();
  return specs;
}

namespace {

Result<void> checkRange(std::string_view group, std::string_view name, double value) {
  for (const auto& s : parameterSpecs()) {
    if (s.group == group && s.name == name) {
      if (!std::isfinite(value) || value < s.min || value > s.max) {
        return makeError(ErrorKind::Invalid, std::string(group) + "." + std::string(name) + " = " +
                                                 std::to_string(value) + ": expected a value in [" +
                                                 std::to_string(s.min) + ", " + std::to_string(s.max) + "]");
      }
      return {};
    }
  }
  return makeError(ErrorKind::Invalid, "no parameter " + std::string(group) + "." + std::string(name));
}

#define HYPOSCOPE_CHECK(group, name, value)                  \
  if (auto r = checkRange(group, name, value); !r.ok()) return r

}  // namespace

Result<void> validate(const VehicleParams& v) {
  HYPOSCOPE_CHECK("vehicle", "length", v.length);
  HYPOSCOPE_CHECK("vehicle", "width", v.width);
  HYPOSCOPE_CHECK("vehicle", "max_speed", v.maxSpeed);
  HYPOSCOPE_CHECK("vehicle", "max_acceleration", v.maxAcceleration);
  HYPOSCOPE_CHECK("vehicle", "max_deceleration", v.maxDeceleration);
  HYPOSCOPE_CHECK("vehicle", "max_lateral_acceleration", v.maxLateralAcceleration);
  HYPOSCOPE_CHECK("vehicle", "min_turning_radius", v.minTurningRadius);
  HYPOSCOPE_CHECK("vehicle", "terrain_speed_floor", v.terrainSpeedFloor);
  HYPOSCOPE_CHECK("vehicle", "max_reverse_speed", v.maxReverseSpeed);
  return {};
}

namespace {

Result<void> checkSpeedList(const std::vector<double>& levels, const std::string& field, std::size_t maxCount) {
  if (levels.empty() || levels.size() > maxCount) {
    return makeError(ErrorKind::Invalid, field + ": expected 1 to " + std::to_string(maxCount) + " speeds");
  }
  double prev = 0.0;
  for (std::size_t i = 0; i < levels.size(); ++i) {
    const double s = levels[i];
    if (!std::isfinite(s) || s <= prev) {
      return makeError(ErrorKind::Invalid,
                       field + "[" + std::to_string(i) + "]: expected finite speeds > 0 in increasing order");
    }
    prev = s;
  }
  return {};
}

}  // namespace

Result<void> validate(const LatticeParams& l) {
  HYPOSCOPE_CHECK("lattice", "spacing", l.spacing);
  if (auto r = checkSpeedList(l.speedLevels, "lattice.speed_levels", 16); !r.ok()) return r;
  if (!l.reverse) return {};
  // Forward levels, reverse levels and the two standstill levels share one 0..31 speed index.
  if (auto r = checkSpeedList(l.reverseSpeedLevels, "lattice.reverse_speed_levels", 8); !r.ok()) return r;
  HYPOSCOPE_CHECK("lattice", "direction_change_cost", l.directionChangeCost);
  HYPOSCOPE_CHECK("lattice", "reverse_time_cost", l.reverseTimeCost);
  return {};
}

Result<void> validate(const PlannerParams& p) {
  HYPOSCOPE_CHECK("planner", "time_limit", p.timeLimit);
  HYPOSCOPE_CHECK("planner", "initial_epsilon", p.initialEpsilon);
  HYPOSCOPE_CHECK("planner", "epsilon_step", p.epsilonStep);
  HYPOSCOPE_CHECK("planner", "clock_check_interval", p.clockCheckInterval);
  HYPOSCOPE_CHECK("planner", "unknown_cost", p.unknownCost);
  HYPOSCOPE_CHECK("planner", "reroute_time_share", p.rerouteTimeShare);
  HYPOSCOPE_CHECK("planner", "reroute_max_expansions", static_cast<double>(p.rerouteMaxExpansions));
  HYPOSCOPE_CHECK("planner", "failed_reroute_penalty", p.failedReroutePenalty);
  return {};
}

}  // namespace hyposcope
