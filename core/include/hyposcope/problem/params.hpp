// Vehicle, lattice and planner parameters, each declared once with its default, unit and range
// (see the `describe*` tables in params.cpp), so the CLI, the problem file reader and any UI
// read the same declarations.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "hyposcope/base/result.hpp"

namespace hyposcope {

// Defaults resemble a Clearpath Warthog UGV.
struct VehicleParams {
  double length = 1.5;              // m, footprint along the heading, centred on the pose
  double width = 1.4;               // m, footprint across the heading
  double maxSpeed = 4.0;            // m/s
  double maxAcceleration = 1.0;     // m/s^2
  double maxDeceleration = 2.0;     // m/s^2
  double maxLateralAcceleration = 2.0;  // m/s^2: v <= sqrt(aLat / |curvature|)
  double minTurningRadius = 2.0;    // m: primitives never curve tighter than this
  double terrainSpeedFloor = 0.25;  // fraction of maxSpeed allowed on the costliest traversable cell
  double maxReverseSpeed = 1.0;     // m/s while reversing (used only when LatticeParams::reverse)
  bool operator==(const VehicleParams&) const = default;
};

struct LatticeParams {
  double spacing = 1.0;                                   // m between lattice positions
  std::vector<double> speedLevels{0.5, 1.0, 2.0, 3.0, 4.0};  // m/s, increasing
  // Reverse driving (docs/search_space.md, "Reverse motion"). Off: the lattice is forward only and
  // every field below is ignored.
  bool reverse = false;
  std::vector<double> reverseSpeedLevels{0.5, 1.0};  // m/s, increasing, magnitudes of reverse speeds
  double directionChangeCost = 2.0;  // s charged for each cusp (a change of direction at standstill)
  double reverseTimeCost = 1.0;      // s charged per second spent reversing, on top of the time itself
  bool operator==(const LatticeParams&) const = default;
};

// How the unknown cost (255) is treated when checking an edge.
enum class UnknownPolicy { Lethal, Free, Costly };
std::string_view unknownPolicyName(UnknownPolicy p);
[[nodiscard]] Result<UnknownPolicy> parseUnknownPolicy(std::string_view name);

enum class Mode { SH, VEH, PEH, GEH, GEGRH };
inline constexpr Mode kAllModes[] = {Mode::SH, Mode::VEH, Mode::PEH, Mode::GEH, Mode::GEGRH};
std::string_view modeName(Mode m);  // "sh", "veh", ...
// PEH, GEH and GEGRH: edges valid in any map, costs kept per hypothesis, goals evaluated.
[[nodiscard]] constexpr bool isMultiHypothesis(Mode m) { return m == Mode::PEH || m == Mode::GEH || m == Mode::GEGRH; }
[[nodiscard]] Result<Mode> parseMode(std::string_view name);

// How GEH, GEGRH and PEH's goal step reroute to the goal region (docs/algorithms.md, "The
// reroute search"): one backward search per hypothesis kept for the whole planning call, or a
// fresh forward sub-search per reroute (the paper's Rerouter, kept to measure against).
enum class RerouteSearch { Backward, Forward };
std::string_view rerouteSearchName(RerouteSearch r);
[[nodiscard]] Result<RerouteSearch> parseRerouteSearch(std::string_view name);

// What GEGRH's graph revision marks (docs/algorithms.md, "GEGRH"): the divergence state only (the
// paper's Algorithm Graph Revision, `state`), or also what the hypothesis disputes there (the
// obstacle, or the slow ground, its map draws under the divergence edge), after which a path still
// valid in that hypothesis does not break it again on marked ground (`avoid`).
enum class RevisionScope { State, Avoid };
std::string_view revisionScopeName(RevisionScope r);
[[nodiscard]] Result<RevisionScope> parseRevisionScope(std::string_view name);

// GEGRH's heuristic (docs/algorithms.md, "Heuristic and why it is admissible"): the paper's one
// bound over the union of the maps' free space, or the mean over hypotheses of each one's own
// bound for the hypotheses in which the path is still valid (the union's elsewhere).
enum class HypothesisHeuristic { Union, Mean };
std::string_view hypothesisHeuristicName(HypothesisHeuristic h);
[[nodiscard]] Result<HypothesisHeuristic> parseHypothesisHeuristic(std::string_view name);

struct PlannerParams {
  Mode mode = Mode::SH;
  double timeLimit = 1.0;         // s of wall-clock (steady clock)
  double initialEpsilon = 2.0;    // ARA* heuristic inflation at the first iteration
  double epsilonStep = 0.25;      // subtracted after each solution, down to 1.0
  int clockCheckInterval = 64;    // expansions between deadline checks
  UnknownPolicy unknownPolicy = UnknownPolicy::Costly;
  std::uint8_t unknownCost = 200;  // cost used for unknown cells under UnknownPolicy::Costly
  double rerouteTimeShare = 0.25;  // fraction of the remaining time one reroute may use
  std::int64_t rerouteMaxExpansions = 20000;
  double failedReroutePenalty = 60.0;  // s: cost charged to a hypothesis whose reroute failed
  // The defaults are the paper's GEGRH; the other values are measured options (docs/algorithms.md).
  RerouteSearch goalReroutes = RerouteSearch::Forward;
  RevisionScope revisionScope = RevisionScope::State;
  HypothesisHeuristic hypothesisHeuristic = HypothesisHeuristic::Union;
  bool operator==(const PlannerParams&) const = default;
};

// A declared numeric parameter: name as in the problem file, unit, default and inclusive range.
struct ParamSpec {
  std::string_view group;  // "vehicle", "lattice" or "planner"
  std::string_view name;
  std::string_view unit;
  double defaultValue;
  double min;
  double max;
  std::string_view help;
  // Reverse driving's parameters: written to problem files only when lattice.reverse is on, so
  // files without reverse driving are written as they were before it existed.
  bool reverseOnly = false;
};
const std::vector<ParamSpec>& parameterSpecs();

// Checks every value against its declared range; the message names the field.
[[nodiscard]] Result<void> validate(const VehicleParams& v);
[[nodiscard]] Result<void> validate(const LatticeParams& l);
[[nodiscard]] Result<void> validate(const PlannerParams& p);

}  // namespace hyposcope
