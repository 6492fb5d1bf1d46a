// The closed set of search events (docs/trace_format.md). Events are a std::variant: visit them
// with a visitor that handles every alternative and has no catch-all, so adding a kind fails to
// compile wherever it is not handled. Adding a kind also bumps kTraceFormatVersion.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <type_traits>
#include <string_view>
#include <variant>
#include <vector>

#include "hyposcope/lattice/lattice_state.hpp"
#include "hyposcope/problem/params.hpp"

namespace hyposcope {

using NodeId = std::uint32_t;     // index of a node within its search context
using ContextId = std::uint32_t;  // 0 = main search; each reroute sub-search gets a new id
inline constexpr NodeId kNoNode = 0xFFFFFFFFu;
// Version 3 (goal_reached says what became of the goal, node_cost_improved carries its
// primitive) is written; versions 1 and 2 are still read and upgraded on load
// (docs/trace_format.md, "Versioning").
inline constexpr std::uint32_t kTraceFormatVersion = 3;
inline constexpr std::uint32_t kTraceOldestReadVersion = 1;

// Why an edge was kept or dropped when it was generated.
enum class EdgeVerdict : std::uint8_t {
  Kept,              // inserted or improved a node
  NotImproving,      // valid, but the target already has an equal or lower cost
  InvalidInMode,     // collides in the hypotheses this mode requires
  Kinodynamic,       // speed change not reachable under the acceleration/curvature/terrain limits
  OutsideMap,        // leaves the lattice bounds
  TargetInvalid,     // the target node was marked invalid by graph revision
};
std::string_view edgeVerdictName(EdgeVerdict v);

enum class FinishReason : std::uint8_t {
  Optimal,    // epsilon reached 1 and the solution is optimal for it
  TimeLimit,  // the deadline (or the expansion budget) stopped the search
  Exhausted,  // OPEN became empty
  Cancelled,  // the caller's stop flag
  Invalid,    // the problem was rejected before search (invalid start or goal)
};
std::string_view finishReasonName(FinishReason r);

struct SearchStarted {
  Mode mode = Mode::SH;
  std::uint32_t hypotheses = 1;
  NodeId startNode = 0;
  LatticeState start;
  double epsilon = 1.0;
  double timeLimit = 0.0;
};
struct IterationStarted {
  std::uint32_t iteration = 0;
  double epsilon = 1.0;
};
struct NodeExpanded {
  NodeId node = 0;
  double g = 0.0;  // the search key's cost (mean over hypotheses in multi-hypothesis modes)
  double h = 0.0;
};
struct EdgeGenerated {
  NodeId from = 0;
  NodeId to = kNoNode;  // kNoNode when the edge was dropped before a node existed
  LatticeState toState;
  std::uint16_t primitive = 0;
  std::uint32_t validityMask = 0;  // bit h set: collision-free in hypothesis h
  EdgeVerdict verdict = EdgeVerdict::Kept;
  double cost = 0.0;  // seconds (mean over hypotheses where applicable)
};
struct NodeCostImproved {
  NodeId node = 0;
  NodeId parent = kNoNode;
  std::uint16_t primitive = 0;  // the control-set primitive of the edge parent -> node
  double g = 0.0;
  double h = 0.0;
  bool inOpen = true;  // false: the node was closed and went to INCONS
  std::vector<double> perHypothesis;  // multi-hypothesis modes: g in each hypothesis; empty otherwise
};
// What the search did with a goal node it popped.
enum class GoalOutcome : std::uint8_t {
  Accepted,  // a solution for the current epsilon (SH, VEH, or an evaluated candidate): back on OPEN
  Evaluate,  // an unevaluated goal of PEH/GEH/GEGRH: closed, and its goal edge is evaluated next
};
std::string_view goalOutcomeName(GoalOutcome o);

struct GoalReached {
  NodeId node = 0;
  double g = 0.0;
  GoalOutcome outcome = GoalOutcome::Accepted;
};
struct DivergenceFound {
  NodeId goalNode = 0;
  std::uint32_t hypothesis = 0;
  NodeId divergenceNode = kNoNode;  // last node up to which the path is valid in the hypothesis
};
struct TrajectoryPose {
  float x = 0.f, y = 0.f, heading = 0.f, speed = 0.f;
  bool operator==(const TrajectoryPose&) const = default;
};
struct RerouteStarted {
  ContextId rerouteContext = 0;
  std::uint32_t hypothesis = 0;
  NodeId from = 0;             // node in the parent context
  NodeId target = kNoNode;     // node in the parent context; kNoNode means the goal region
  std::int64_t maxExpansions = 0;
  double timeBudget = 0.0;
};
struct RerouteFinished {
  ContextId rerouteContext = 0;
  bool success = false;
  double cost = 0.0;  // seconds in the rerouted hypothesis, or the failure penalty
  std::uint64_t expansions = 0;
  std::vector<TrajectoryPose> trajectory;
};
struct GoalEdgeCostUpdated {
  NodeId goalNode = 0;
  std::vector<double> perHypothesisCost;  // g of the goal in each hypothesis after rerouting
  double cost = 0.0;                      // their mean: the goal's new search cost
  // The evaluated candidate: a new node (same state as goalNode, the goal-edge cost as g) put on
  // OPEN; kNoNode when no trajectory valid in the primary ends here and the candidate is dropped.
  NodeId candidate = kNoNode;
};
struct GraphRevised {
  NodeId goalNode = 0;
  NodeId divergenceNode = 0;
  NodeId newParent = kNoNode;
  std::vector<NodeId> removed;  // the divergence node's descendants, dropped from OPEN and CLOSED
};
struct SolutionImproved {
  double cost = 0.0;             // the search's cost (mean over hypotheses in multi modes)
  double primaryDuration = 0.0;  // seconds the robot drives along the primary trajectory
  double epsilon = 1.0;
  std::vector<NodeId> path;      // start .. goal in the main context
};
struct SearchFinished {
  FinishReason reason = FinishReason::Exhausted;
  std::uint64_t expansions = 0;
  double planningTime = 0.0;
  double epsilon = 1.0;
  bool solved = false;
};

using EventPayload = std::variant<SearchStarted, IterationStarted, NodeExpanded, EdgeGenerated,
                                  NodeCostImproved, GoalReached, DivergenceFound, RerouteStarted,
                                  RerouteFinished, GoalEdgeCostUpdated, GraphRevised,
                                  SolutionImproved, SearchFinished>;
inline constexpr std::size_t kEventKindCount = std::variant_size_v<EventPayload>;

// The kind of an event: its alternative's index in EventPayload, as a type (navigation, filters).
enum class EventKind : std::uint8_t {
  SearchStarted, IterationStarted, NodeExpanded, EdgeGenerated, NodeCostImproved, GoalReached,
  DivergenceFound, RerouteStarted, RerouteFinished, GoalEdgeCostUpdated, GraphRevised,
  SolutionImproved, SearchFinished,
};
[[nodiscard]] constexpr EventKind eventKind(const EventPayload& p) { return static_cast<EventKind>(p.index()); }
[[nodiscard]] constexpr std::size_t kindIndex(EventKind k) { return static_cast<std::size_t>(k); }
namespace detail {
template <EventKind K, class T>
constexpr bool kindIs = std::is_same_v<std::variant_alternative_t<kindIndex(K), EventPayload>, T>;
}
static_assert(kEventKindCount == 13 && detail::kindIs<EventKind::SearchStarted, SearchStarted> &&
              detail::kindIs<EventKind::IterationStarted, IterationStarted> &&
              detail::kindIs<EventKind::NodeExpanded, NodeExpanded> &&
              detail::kindIs<EventKind::EdgeGenerated, EdgeGenerated> &&
              detail::kindIs<EventKind::NodeCostImproved, NodeCostImproved> &&
              detail::kindIs<EventKind::GoalReached, GoalReached> &&
              detail::kindIs<EventKind::DivergenceFound, DivergenceFound> &&
              detail::kindIs<EventKind::RerouteStarted, RerouteStarted> &&
              detail::kindIs<EventKind::RerouteFinished, RerouteFinished> &&
              detail::kindIs<EventKind::GoalEdgeCostUpdated, GoalEdgeCostUpdated> &&
              detail::kindIs<EventKind::GraphRevised, GraphRevised> &&
              detail::kindIs<EventKind::SolutionImproved, SolutionImproved> &&
              detail::kindIs<EventKind::SearchFinished, SearchFinished>,
              "EventKind must list EventPayload's alternatives in order");

// Stable names, one per alternative in variant order (used by files, JSON and the CLI).
inline constexpr std::array<std::string_view, kEventKindCount> kEventKindNames{
    "search_started",  "iteration_started", "node_expanded",   "edge_generated", "node_cost_improved",
    "goal_reached",    "divergence_found",  "reroute_started", "reroute_finished",
    "goal_edge_cost_updated", "graph_revised", "solution_improved", "search_finished"};

struct Event {
  std::uint64_t seq = 0;      // 0, 1, 2, ... in emission order
  ContextId context = 0;      // the search context the event belongs to
  double time = 0.0;          // seconds since the search started
  EventPayload payload;
};

[[nodiscard]] inline std::string_view eventKindName(const EventPayload& p) {
  return kEventKindNames[p.index()];
}
[[nodiscard]] inline std::string_view eventKindName(EventKind k) { return kEventKindNames[kindIndex(k)]; }
// The kind named `name` (kEventKindNames), or nullopt.
[[nodiscard]] std::optional<EventKind> parseEventKind(std::string_view name);

}  // namespace hyposcope
