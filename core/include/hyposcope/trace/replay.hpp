// Replay: the search state at any step of a trace, and the navigation a debugger needs.
//
// A Replay is built once per Trace (one pass over the events). It turns the event stream into
// per-context node tables: each node's immutable part (lattice state, the event that created it)
// and a log of its mutations (status, g, h, parent, primitive). Every K events of the main
// search it stores a keyframe: for each node, which mutation was its latest. stateAt(k) copies
// the nearest keyframe at or before k and applies the few mutations after it, so seeking never
// replays from the start. Reroute sub-searches are short; their tables are rebuilt from their
// own first event when a state inside one is asked for.
//
// The replay rules follow the engine (core/src/search/engine.cpp, goal_eval.cpp, rerouter.cpp)
// exactly; docs/trace_format.md lists them. A TraceState reads node values lazily through the
// Replay's tables, so the Replay (and the Trace it was built from) must outlive every TraceState.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "hyposcope/trace/events.hpp"
#include "hyposcope/lattice/lattice_state.hpp"
#include "hyposcope/base/result.hpp"
#include "hyposcope/trace/trace.hpp"

namespace hyposcope {

// A node's status as the search sees it after some event. New: known (generated) but on no list;
// Closed: expanded (or popped) in the current ARA* iteration; Incons: improved after being closed,
// waiting for the next iteration; Removed: dropped by graph revision; Invalid: marked invalid by
// graph revision (never entered again).
enum class ReplayStatus : std::uint8_t { New, Open, Closed, Incons, Removed, Invalid };
inline constexpr std::size_t kReplayStatusCount = 6;
[[nodiscard]] std::string_view replayStatusName(ReplayStatus s);

struct ReplayNode {
  NodeId id = kNoNode;
  LatticeState state;
  bool stateKnown = true;  // false only in damaged traces (a node referenced before it was created)
  ReplayStatus status = ReplayStatus::New;
  double g = std::numeric_limits<double>::infinity();
  double h = std::numeric_limits<double>::quiet_NaN();  // NaN until an event carries it
  double f = std::numeric_limits<double>::quiet_NaN();  // g + epsilon * h, the OPEN key
  NodeId parent = kNoNode;
  std::uint16_t primitive = 0;  // the primitive of the edge from parent (when parent is set)
  bool candidate = false;       // an evaluated goal candidate (GoalEdgeCostUpdated::candidate)
  bool expanded = false;        // expanded at least once up to this step
  std::uint64_t createdAt = 0;  // index of the event that created it
};

// One hypothesis as the latest goal evaluation up to this step left it.
struct HypothesisState {
  std::uint32_t hypothesis = 0;
  bool evaluated = false;             // some goal evaluation reached this hypothesis
  NodeId goalNode = kNoNode;          // the goal node evaluated (main context)
  NodeId divergenceNode = kNoNode;    // kNoNode: the path was valid in this hypothesis
  std::optional<std::uint64_t> divergenceEvent;   // its DivergenceFound
  std::optional<std::uint64_t> rerouteStarted;    // the last RerouteStarted of that evaluation
  std::optional<std::uint64_t> rerouteFinished;   // and its RerouteFinished (trajectory, success)
  NodeId rerouteFrom = kNoNode;       // where the reroute left the path (after any back-off)
  bool rerouteSucceeded = false;
  std::optional<double> cost;         // the goal-edge cost in this hypothesis (GoalEdgeCostUpdated)
};

// Hypothesis h's own path as the latest evaluation left it: the main search's back-pointer path
// from the start to where the path stops being valid in h (the node the reroute left from, after
// any back-off), then the reroute trajectory to the goal region. A path valid in h is the path to
// the evaluated goal with no reroute; a failed reroute leaves the path to the goal and `failed`.
struct HypothesisPath {
  std::uint32_t hypothesis = 0;
  std::vector<NodeId> prefix;             // main-context nodes, start first
  std::vector<TrajectoryPose> reroute;    // world poses from prefix.back() into the goal region
  bool rerouted = false;
  bool failed = false;
};

class Replay;
class ReplayBuilder;
struct ReplayData;

// The search state after event `step` (that event applied). Cheap to copy only by moving.
class TraceState {
 public:
  [[nodiscard]] std::uint64_t step() const { return step_; }
  [[nodiscard]] const Event& event() const;
  [[nodiscard]] double epsilon() const { return epsilon_; }
  [[nodiscard]] std::uint32_t iteration() const { return iteration_; }  // ARA* iteration (1-based), 0 before the first
  // Active search contexts: the main search first, the innermost reroute last.
  [[nodiscard]] const std::vector<ContextId>& contextStack() const { return stack_; }
  [[nodiscard]] ContextId activeContext() const { return stack_.back(); }
  [[nodiscard]] bool hasContext(ContextId c) const;

  // Nodes of an active context (main or a reroute on the stack); 0 for any other.
  [[nodiscard]] std::size_t nodeCount(ContextId c = 0) const;
  [[nodiscard]] ReplayNode node(NodeId id, ContextId c = 0) const;  // id < nodeCount(c)
  [[nodiscard]] std::array<std::size_t, kReplayStatusCount> statusCounts(ContextId c = 0) const;
  // OPEN in pop order: key (f, h) ascending, then node id (the engine's OpenList::ordered()).
  // limit 0 = all. Nodes whose h no event has carried yet (a start node before it is expanded)
  // sort as if h were 0.
  [[nodiscard]] std::vector<NodeId> openList(ContextId c = 0, std::size_t limit = 0) const;
  // Back-pointer path start .. n in context c as it stands at this step.
  [[nodiscard]] std::vector<NodeId> pathTo(NodeId n, ContextId c = 0) const;

  [[nodiscard]] std::optional<std::uint64_t> bestSolutionEvent() const { return bestSolution_; }
  [[nodiscard]] const SolutionImproved* bestSolution() const;
  [[nodiscard]] const std::vector<HypothesisState>& hypotheses() const { return hypotheses_; }
  // Hypothesis h as it stood after an earlier event (e.g. when a candidate was created); an
  // unevaluated state when h is out of range or nothing had happened yet.
  [[nodiscard]] HypothesisState hypothesisAt(std::uint32_t h, std::uint64_t event) const;
  // Hypothesis h's path at this step (nullopt before its first evaluation); from `hs` when given.
  [[nodiscard]] std::optional<HypothesisPath> hypothesisPath(std::uint32_t h) const;
  [[nodiscard]] std::optional<HypothesisPath> hypothesisPath(const HypothesisState& hs) const;
  // Nodes of context c whose record differs between this step and step `other` (created, or
  // changed by an event between the two), each at least once. With different ARA* iterations
  // every node's derived status may differ too: check iteration() before relying on this alone.
  void nodesChangedBetween(std::uint64_t other, ContextId c, std::vector<NodeId>& out) const;
  // The trace's event at index i (for trajectories a hypothesis state points to); nullptr beyond it.
  [[nodiscard]] const Event* eventAt(std::uint64_t i) const;
  [[nodiscard]] Mode mode() const;
  [[nodiscard]] std::uint32_t hypothesisCount() const;

 private:
  friend class Replay;
  struct ContextTable {
    ContextId id = 0;
    std::size_t slot = 0;                // index into ReplayData::contexts
    std::vector<std::uint32_t> latest;   // per node: index of its latest mutation
  };
  [[nodiscard]] const ContextTable* table(ContextId c) const;

  const ReplayData* data_ = nullptr;
  std::uint64_t step_ = 0;
  double epsilon_ = 1.0;
  std::uint32_t iteration_ = 0;
  std::vector<ContextId> stack_{0};
  std::vector<ContextTable> tables_;  // one per context on the stack
  std::optional<std::uint64_t> bestSolution_;
  std::vector<HypothesisState> hypotheses_;
};

struct ReplayOptions {
  // Events of the main search between keyframes. Chosen by bench_replay: see docs/trace_format.md.
  std::uint64_t keyframeInterval = 1u << 17;
};

// A lattice cell (the x, y of LatticeState) for "next event touching this cell".
struct LatticeCell {
  std::int32_t x = 0;
  std::int32_t y = 0;
};

struct IterationSpan {
  std::uint32_t iteration = 0;
  double epsilon = 1.0;
  std::uint64_t first = 0;  // its IterationStarted
  std::uint64_t last = 0;   // the last main-search event before the next IterationStarted
};

class Replay {
 public:
  explicit Replay(const Trace& trace, ReplayOptions options = {});
  ~Replay();
  Replay(Replay&&) noexcept;
  Replay& operator=(Replay&&) noexcept;
  Replay(const Replay&) = delete;
  Replay& operator=(const Replay&) = delete;

  [[nodiscard]] const Trace& trace() const;
  [[nodiscard]] std::uint64_t size() const;  // events replayed (the trace may hold more until extend())
  // Folds the events the trace gained since the last call (a live trace grows by Trace::append);
  // returns how many. States made earlier stay valid and keep answering for their own step.
  std::uint64_t extend();

  // The state after event k. Errors (typed, naming k) for an empty trace or k beyond the last event.
  [[nodiscard]] Result<TraceState> stateAt(std::uint64_t k) const;

  // Navigation. Each returns an event index, or nullopt when there is none.
  [[nodiscard]] std::optional<std::uint64_t> nextOfKind(std::uint64_t from, EventKind kind) const;      // > from
  [[nodiscard]] std::optional<std::uint64_t> previousOfKind(std::uint64_t from, EventKind kind) const;  // < from
  [[nodiscard]] std::optional<std::uint64_t> nextTouchingNode(std::uint64_t from, NodeId node, ContextId c = 0) const;
  [[nodiscard]] std::optional<std::uint64_t> previousTouchingNode(std::uint64_t from, NodeId node,
                                                                  ContextId c = 0) const;
  [[nodiscard]] std::optional<std::uint64_t> nextTouchingCell(std::uint64_t from, LatticeCell cell) const;
  [[nodiscard]] std::optional<std::uint64_t> previousTouchingCell(std::uint64_t from, LatticeCell cell) const;
  // Step over: the next event of the same context as event k; from a RerouteStarted, the event
  // after that reroute's RerouteFinished (the whole sub-search is skipped).
  [[nodiscard]] std::optional<std::uint64_t> stepOver(std::uint64_t k) const;
  // Step out: the event after the RerouteFinished of the innermost reroute active at k.
  [[nodiscard]] std::optional<std::uint64_t> stepOut(std::uint64_t k) const;
  // ARA* iterations of the main search with their first and last event.
  [[nodiscard]] const std::vector<IterationSpan>& iterations() const;
  // The context stack after event k (main first).
  [[nodiscard]] std::vector<ContextId> contextStackAt(std::uint64_t k) const;

  // The nodes of context c that the replayed events created, ids 0 .. createdNodes(c) - 1 in the
  // order of creation (so the nodes existing at step k are a prefix of them), and each one's
  // lattice state (nullopt in a damaged trace that named a node before creating it).
  [[nodiscard]] std::size_t createdNodes(ContextId c = 0) const;
  [[nodiscard]] std::optional<LatticeState> createdNodeState(NodeId n, ContextId c = 0) const;

  // For benchmarks and docs: keyframes stored and the bytes they hold.
  [[nodiscard]] std::size_t keyframeCount() const;
  [[nodiscard]] std::size_t memoryBytes() const;
  // Warnings about inconsistent events (damaged or foreign traces); empty for the planner's own.
  [[nodiscard]] const std::vector<std::string>& warnings() const;

 private:
  std::unique_ptr<ReplayData> data_;
  std::unique_ptr<ReplayBuilder> builder_;
};

// What two traces of the same problem did differently (e.g. SH against GEGRH).
struct TraceDiffSide {
  std::string mode;
  std::uint64_t expansions = 0;           // main-search NodeExpanded events
  std::uint64_t distinctExpanded = 0;     // distinct lattice states expanded
  std::uint64_t onlyHere = 0;             // states expanded here and not in the other trace
  std::vector<LatticeState> onlyHereSample;  // the first few of them, in expansion order
  std::optional<SolutionImproved> solution;  // the final one
  std::vector<LatticeState> solutionStates;  // its path as lattice states
  std::optional<FinishReason> finish;
  double planningTime = 0.0;
};

struct TraceDiff {
  TraceDiffSide a;
  TraceDiffSide b;
  std::uint64_t commonExpanded = 0;
  // The first main-search expansion (by ordinal) whose state differs; nullopt when one
  // sequence is a prefix of the other.
  std::optional<std::uint64_t> firstDivergingExpansion;
  std::optional<std::uint64_t> firstDivergingEventA;  // its event index in each trace
  std::optional<std::uint64_t> firstDivergingEventB;
  bool sameSolutionPath = false;
};

// Errors when the traces are not of the same problem (start, goal and map hashes differ).
[[nodiscard]] Result<TraceDiff> diffTraces(const Trace& a, const Trace& b, std::size_t sampleLimit = 20);

// JSON views for the CLI and the server.
struct StateJsonOptions {
  std::size_t openLimit = 50;   // entries of each open list (0 = all)
  bool allNodes = false;        // every node of every active context
};
[[nodiscard]] nlohmann::json stateToJson(const TraceState& state, const StateJsonOptions& options = {});
[[nodiscard]] nlohmann::json replayNodeToJson(const ReplayNode& node);
[[nodiscard]] nlohmann::json diffToJson(const TraceDiff& diff);

}  // namespace hyposcope
