// The main search: ARA* (Likhachev et al. 2003) over the multi-world-hypothesis lattice, with the
// five modes of the paper as the only differences:
//   SH    edges valid in the primary map                 (KEASL)
//   VEH   edges valid in every map                       (Algorithm VEH)
//   PEH   edges valid in any map; reroute per edge        (Algorithm PEH)
//   GEH   edges valid in any map; reroute at the goal     (Algorithm GEH)
//   GEGRH GEH plus graph revision                         (Algorithms Graph Revision, GEGRH)
// docs/algorithms.md maps the paper's pseudocode line by line onto this file and goal_eval.cpp.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "backward_search.hpp"
#include "emitter.hpp"
#include "hyposcope/search/planner.hpp"
#include "hyposcope/lattice/search_space.hpp"
#include "node.hpp"
#include "trajectory.hpp"
#include "open_list.hpp"
#include "rerouter.hpp"

namespace hyposcope::search {

class Engine {
 public:
  Engine(SearchSpace& space, Mode mode, const PlannerParams& params, const StopCondition& stop,
         Emitter& emitter, std::chrono::steady_clock::time_point t0);

  SolveResult run();

  // For tests and the trace cross-check: the graph after run().
  [[nodiscard]] const std::vector<Node>& nodes() const { return nodes_; }
  [[nodiscard]] std::vector<NodeId> openOrdered() const { return open_.ordered(); }

 private:
  // ARA* pieces.
  bool improvePath();  // false when stopped by the deadline/budget/cancel
  void expand(NodeId n);
  void updateCost(NodeId from, const EdgeEval& e, NodeId to, const std::array<double, kMaxHypotheses>& gh,
                  double g, double h);
  void insertOpen(NodeId n);
  [[nodiscard]] OpenKey key(const Node& n) const { return {n.g + epsilon_ * n.h, n.h}; }
  NodeId nodeFor(const LatticeState& s);
  bool timeUp();

  // Mode rules.
  [[nodiscard]] bool multiHypothesis() const { return isMultiHypothesis(mode_); }
  [[nodiscard]] bool edgeAllowed(const EdgeEval& e) const;
  [[nodiscard]] std::string boxedInMessage() const;
  // Per-hypothesis g of `to` reached from `from` along e (no reroutes): GEH/GEGRH and the base of PEH.
  [[nodiscard]] std::array<double, kMaxHypotheses> plainCosts(const Node& from, const EdgeEval& e) const;
  [[nodiscard]] double meanCost(const std::array<double, kMaxHypotheses>& gh) const;

  // Goal handling (goal_eval.cpp).
  // Returns true when n is a solution for the current epsilon.
  bool onGoalPopped(NodeId n);
  void evaluateGoal(NodeId n);
  void reviseGraph(NodeId goal, NodeId divergence);
  void acceptSolution(NodeId n);
  [[nodiscard]] std::vector<NodeId> pathTo(NodeId n) const;
  void primaryTrajectoryOf(const std::vector<NodeId>& path, GoalRecord& record) const;
  // PEH: the primary-hypothesis history of node n (hParent chain, with reroute segments).
  void historyOf(std::size_t h, NodeId n, GoalRecord& record) const;
  RerouteResult reroute(std::size_t h, NodeId fromNode, const LatticeState& from,
                        std::optional<LatticeState> target, NodeId targetNode);
  // A reroute to the goal region answered by hypothesis h's backward search (goal_reroute.cpp).
  RerouteResult backwardReroute(std::size_t h, NodeId fromNode);
  // When one reroute must stop: its share (reroute_time_share) of the time left.
  [[nodiscard]] std::chrono::steady_clock::time_point rerouteDeadline() const;
  // Reroutes from the divergence point `chain[0]`; when the vehicle cannot get around from there
  // (typically: too fast, too close to the obstacle, and the lattice has no reverse), retries from
  // ancestors chain[k] at least one and two stopping-plus-turning distances further back.
  // `chain` is the divergence node followed by its ancestors. Sets `usedFrom`.
  RerouteResult rerouteWithBackoff(std::size_t h, const std::vector<NodeId>& chain, std::optional<LatticeState> target,
                                   NodeId targetNode, NodeId& usedFrom);

  // GEGRH's disputed ground (disputes.cpp). A goal evaluation marks, per hypothesis in which the
  // path is invalid, what its divergence edge meets there (the obstacle, or the slow ground). An
  // edge generated later from a node still valid in h that breaks h on marked ground is dropped,
  // and a revision removes the paths that did so before the mark: candidates through the same
  // inconsistency are no longer evaluated, revised and found dear one after the other.
  [[nodiscard]] bool avoidsDisputes() const { return mode_ == Mode::GEGRH && params_.revisionScope == RevisionScope::Avoid; }
  // Marks what the edge into `to` meets in h; true when a cell was not marked before.
  bool markDisputed(std::size_t h, NodeId from, NodeId to);
  // The hypotheses (bits) in which n is valid and e, out of n, is not, over ground h has marked.
  std::uint32_t disputesMet(NodeId n, const EdgeEval& e);
  // The nodes whose edge from their parent, a node still valid in some h, breaks h on ground
  // marked in h: generated before the mark.
  [[nodiscard]] std::vector<NodeId> staleDivergences() const;
  // The key's heuristic of a GEH/GEGRH node: the mean over hypotheses of what remains in each.
  [[nodiscard]] double heuristicOf(const Node& n) const;

  // PEH (peh.cpp): per-hypothesis costs of `to` along e with reroutes where e is invalid.
  std::array<double, kMaxHypotheses> perEdgeCosts(NodeId from, const EdgeEval& e, NodeId to,
                                                  Node& scratch);

  SearchSpace& space_;
  Mode mode_;
  PlannerParams params_;
  const StopCondition& stop_;
  Emitter& emitter_;
  std::chrono::steady_clock::time_point t0_;
  std::size_t hyps_ = 1;
  FreeSpace freeSpace_ = FreeSpace::Primary;
  Rerouter rerouter_;

  std::vector<Node> nodes_;
  std::unordered_map<LatticeState, NodeId, LatticeStateHash> index_;
  std::vector<std::vector<NodeId>> children_;  // may hold stale entries; filtered by parent
  OpenList open_;
  std::vector<NodeId> incons_;
  std::vector<GoalRecord> goalRecords_;
  std::vector<RerouteResult> segments_;  // PEH reroute segments, referenced by Node::hSegment
  std::unordered_map<std::uint64_t, std::int32_t> segmentCache_;  // (h, from, target) -> segment
  std::unordered_map<std::uint64_t, RerouteResult> goalRerouteCache_;  // (h, from) -> reroute to the goal
  std::vector<std::unique_ptr<BackwardSearch>> backward_;  // per hypothesis, made at its first goal reroute
  NodeId startNode_ = kNoNode;
  bool startHasExit_ = false;
  // GEH, GEGRH: the primary reroute from the start searched all it could reach and found no way
  // to the goal, so no candidate can ever be valid in the primary map (every one is dropped).
  bool primaryUnreachable_ = false;  // some edge out of the start is allowed in this mode (boxed-in message)
  std::uint32_t lostAtStart_ = 0;  // GEGRH: hypotheses the start cannot reach the goal in (run())
  std::vector<std::vector<std::uint8_t>> disputed_;  // per hypothesis: marked grid cells (empty: none)
  // disputesMet's per-expansion memo: for node disputeCacheNode_, per hypothesis, the last
  // primitive looked at and whether its swath meets marked ground.
  NodeId disputeCacheNode_ = kNoNode;
  std::array<std::int32_t, kMaxHypotheses> disputePrimitive_{};
  std::array<bool, kMaxHypotheses> disputeTouches_{};
  std::vector<EdgeEval> successors_;
  Node pehScratch_;

  double epsilon_ = 1.0;
  std::uint32_t iteration_ = 0;
  bool stopped_ = false;
  FinishReason stopReason_ = FinishReason::TimeLimit;
  SolveStats stats_;

  // Best solution so far.
  bool haveSolution_ = false;
  double bestCost_ = kInf;
  double bestEpsilon_ = 0.0;
  GoalRecord best_;
};

}  // namespace hyposcope::search
