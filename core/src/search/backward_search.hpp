// Reroutes to the goal region inside one hypothesis, answered with the help of one search that
// runs backwards from the goal region towards the start and is kept for the whole planning call:
// Reverse Resumable A* (Silver 2005), with ARA*'s inflation and its INCONS step when epsilon
// falls, since a reroute is as greedy as the main search around it.
//
// costToGo(s, epsilon) runs two searches in turn, one expansion each: a forward search from s
// that stops at the first state whose time to the goal is settled, and the backward search, until
// the forward side meets it (or it reaches s). The backward work stays, so a later reroute from a
// settled state costs no expansion and one from nearby only the expansions not done yet; the
// forward side is what proves a dead end (a fast vehicle just before an obstacle often cannot get
// round it, which backwards could only be proved by exhausting the whole reachable lattice).
// docs/algorithms.md, "The reroute search", has the argument that the answer at epsilon 1 is the
// least time.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include "hyposcope/lattice/search_space.hpp"
#include "open_list.hpp"

namespace hyposcope::search {

class BackwardSearch {
 public:
  // `anchor` is where the reroutes come from: the main search's start. The backward search is
  // drawn towards it (Silver's RRA* grows towards the agent), so it covers the ground between the
  // goal and the start, where every divergence point lies, and its keys never change with the
  // state asked.
  BackwardSearch(const SearchSpace& space, std::size_t hypothesis, const LatticeState& anchor);

  struct Budget {
    std::uint64_t maxExpansions = 0;  // per call; 0 = none
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
    const std::atomic<bool>* cancel = nullptr;
  };
  enum class Outcome : std::uint8_t { Reached, NoPath, BudgetSpent };
  struct Answer {
    Outcome outcome = Outcome::NoPath;
    double cost = 0.0;             // s from the asked state to the goal region, when Reached
    std::uint64_t expansions = 0;  // done by this call, forward and backward
  };

  // A time from s to the goal region in this hypothesis, at most epsilon times the least one.
  // The search keeps its state whatever the outcome, so a call cut by its budget leaves the work
  // done for the next.
  Answer costToGo(const LatticeState& s, double epsilon, const Budget& budget);
  // After a Reached answer for s: s .. a goal state along the tree, with the primitive into
  // states[i] (primitives[0] is unused).
  void pathFrom(const LatticeState& s, std::vector<LatticeState>& states, std::vector<std::uint16_t>& primitives) const;

  [[nodiscard]] std::size_t hypothesis() const { return h_; }
  [[nodiscard]] std::uint64_t expansions() const { return expansions_; }  // backward, over every call

 private:
  struct Node {
    LatticeState state;
    double g = std::numeric_limits<double>::infinity();  // time to the goal region found so far
    NodeId next = kNoNode;                               // the next state towards the goal
    std::uint16_t primitive = 0;                         // from this state to `next`
    double step = 0.0;                                   // s along that edge
    std::uint32_t closedIn = 0;    // the epsilon round in which it was last expanded (0: never)
    std::uint32_t answeredIn = 0;  // the round in which a call settled it without expanding it
    bool incons = false;         // improved after its expansion in this round (ARA*'s INCONS)
    bool exact = false;          // g is the least time (a source, or settled at epsilon 1)
  };
  // The forward side of one call: a search from the asked state, dropped when the call ends.
  struct ForwardNode {
    LatticeEdge in;        // the edge that reached it (`in.to` is the node's state)
    double g = 0.0;        // s from the asked state
    std::int32_t parent = -1;
  };
  enum class Step : std::uint8_t { Expanded, Answered, DeadEnd };

  NodeId nodeFor(const LatticeState& s);
  [[nodiscard]] bool settled(const Node& n) const {
    return n.exact || n.closedIn == round_ || n.answeredIn == round_;
  }
  Answer reached(NodeId n, Answer a);
  [[nodiscard]] double toAnchor(const LatticeState& s) const;
  [[nodiscard]] OpenKey keyOf(const Node& n) const;
  void setEpsilon(double epsilon);
  bool spent(const Budget& budget, std::uint64_t done) const;
  void expand(NodeId n);
  void backwardStep();
  void startForward(const LatticeState& s);
  Step forwardStep();
  // The forward key's rest: the settled time of a settled state (and `settledThere`), else
  // epsilon times the hypothesis's goal heuristic.
  double forwardRest(const LatticeState& x, bool& settledThere) const;
  void graft(std::int32_t last, double total);

  const SearchSpace& space_;
  std::size_t h_;
  double secondsPerCell_;  // lattice spacing over the top speed
  std::vector<Node> nodes_;
  std::unordered_map<LatticeState, NodeId, LatticeStateHash> index_;
  OpenList open_;
  std::vector<NodeId> incons_;
  double epsilon_ = 1.0;
  std::uint32_t round_ = 1;  // one round per epsilon, as ARA*'s iterations
  std::int32_t anchorX_;  // the anchor's lattice position
  std::int32_t anchorY_;
  std::uint64_t expansions_ = 0;
  std::vector<LatticeEdge> edges_;
  std::vector<ForwardNode> fwd_;
  std::vector<bool> fwdTerminal_;
  std::unordered_map<LatticeState, NodeId, LatticeStateHash> fwdIndex_;
  OpenList fwdOpen_;
};

}  // namespace hyposcope::search
