// ARA* main loop and the expansion step shared by every mode. The step comments number the
// lines of the paper's algorithms (VEH, PEH, GEH, GEGRH share lines 1-5 and the expansion loop).
#include "engine.hpp"

#include <algorithm>
#include <cmath>

namespace hyposcope::search {

namespace {

// Bit h: collision-free and kinodynamically feasible in hypothesis h.
std::uint32_t usableMask(const EdgeEval& e, std::size_t hyps) { return e.feasibleMask & ((1u << hyps) - 1u); }

}  // namespace

Engine::Engine(SearchSpace& space, Mode mode, const PlannerParams& params, const StopCondition& stop,
               Emitter& emitter, std::chrono::steady_clock::time_point t0)
    : space_(space),
      mode_(mode),
      params_(params),
      stop_(stop),
      emitter_(emitter),
      t0_(t0),
      hyps_(space.numHypotheses()),
      rerouter_(space, stop, emitter) {
  switch (mode_) {
    case Mode::SH: freeSpace_ = FreeSpace::Primary; break;
    case Mode::VEH: freeSpace_ = FreeSpace::Every; break;
    case Mode::PEH:
    case Mode::GEH:
    case Mode::GEGRH: freeSpace_ = FreeSpace::Any; break;
  }
}

NodeId Engine::nodeFor(const LatticeState& s) {
  auto [it, inserted] = index_.try_emplace(s, static_cast<NodeId>(nodes_.size()));
  if (inserted) {
    Node n;
    n.state = s;
    n.h = space_.heuristic(s, freeSpace_);
    n.isGoal = space_.isGoal(s);
    n.gh.fill(kInf);
    nodes_.push_back(n);
    children_.emplace_back();
  }
  return it->second;
}

bool Engine::timeUp() {
  if (stopped_) return true;
  if (stop_.maxExpansions > 0 && stats_.expansions >= stop_.maxExpansions) {
    stopped_ = true;
    stopReason_ = FinishReason::TimeLimit;
    return true;
  }
  const auto interval = static_cast<std::uint64_t>(std::max(1, params_.clockCheckInterval));
  if (stats_.expansions % interval != 0) return false;
  if (stop_.cancel && stop_.cancel->load(std::memory_order_relaxed)) {
    stopped_ = true;
    stopReason_ = FinishReason::Cancelled;
  } else if (std::chrono::steady_clock::now() >= stop_.deadline) {
    stopped_ = true;
    stopReason_ = FinishReason::TimeLimit;
  }
  return stopped_;
}

bool Engine::edgeAllowed(const EdgeEval& e) const {
  const std::uint32_t usable = usableMask(e, hyps_);
  switch (mode_) {
    case Mode::SH: return usable & 1u;                                   // valid in the primary
    case Mode::VEH: return (e.validityMask & ((1u << hyps_) - 1)) == ((1u << hyps_) - 1) && (usable & 1u);
    case Mode::PEH:
    case Mode::GEH:
    case Mode::GEGRH: return usable != 0;                                // valid in any hypothesis
  }
  return false;
}

double Engine::meanCost(const std::array<double, kMaxHypotheses>& gh) const {
  double sum = 0.0;
  for (std::size_t h = 0; h < hyps_; ++h) sum += gh[h];
  return sum / static_cast<double>(hyps_);
}

std::array<double, kMaxHypotheses> Engine::plainCosts(const Node& from, const EdgeEval& e) const {
  std::array<double, kMaxHypotheses> gh{};
  gh.fill(kInf);
  const std::uint32_t usable = usableMask(e, hyps_);
  // The nominal time of an edge in a hypothesis where it collides: the mean of its times where it
  // does not. GEH and GEGRH charge nothing more until the goal is reached (docs/algorithms.md).
  double nominal = 0.0;
  int count = 0;
  for (std::size_t h = 0; h < hyps_; ++h) {
    if ((usable >> h) & 1u) {
      nominal += e.duration[h];
      ++count;
    }
  }
  nominal = count > 0 ? nominal / count : kInf;
  for (std::size_t h = 0; h < hyps_; ++h) gh[h] = from.gh[h] + (((usable >> h) & 1u) ? e.duration[h] : nominal);
  return gh;
}

void Engine::insertOpen(NodeId n) {
  nodes_[n].status = NodeStatus::Open;
  open_.push(n, key(nodes_[n]));
}

void Engine::updateCost(NodeId from, const EdgeEval& e, NodeId to, const std::array<double, kMaxHypotheses>& gh,
                        double g, double h) {
  Node& m = nodes_[to];
  m.g = g;
  m.h = h;
  m.gh = gh;
  m.parent = from;
  m.primitive = e.primitive;
  m.edgeMask = usableMask(e, hyps_);
  m.evaluated = false;  // a new path into a goal node must be evaluated afresh
  m.dropped = false;
  m.goalRecord = -1;
  children_[from].push_back(to);
  if (m.status == NodeStatus::Closed && !m.isGoal) {
    // ARA*: a closed node that improves waits in INCONS until the next iteration. Goal nodes are
    // terminal (never expanded), so reopening one costs no re-expansion: it goes back on OPEN.
    m.status = NodeStatus::Incons;
    incons_.push_back(to);
  } else if (m.status != NodeStatus::Incons) {
    insertOpen(to);
  }
  if (emitter_.on()) {
    emitter_.emitInPlace<NodeCostImproved>(0, [&](NodeCostImproved& ev) {
      ev.node = to;
      ev.parent = from;
      ev.primitive = e.primitive;
      ev.g = m.g;
      ev.h = m.h;
      ev.inOpen = m.status == NodeStatus::Open;
      if (multiHypothesis()) {
        ev.perHypothesis.assign(m.gh.begin(), m.gh.begin() + static_cast<std::ptrdiff_t>(hyps_));
      } else {
        ev.perHypothesis.clear();
      }
    });
  }
}

void Engine::expand(NodeId n) {
  ++stats_.expansions;
  disputeCacheNode_ = kNoNode;  // disputesMet's answers hold for one expanded node
  if (emitter_.on()) emitter_.emit(0, NodeExpanded{n, nodes_[n].g, nodes_[n].h});
  space_.successors(nodes_[n].state, successors_);
  // for all n' in Expand(n):
  for (const EdgeEval& e : successors_) {
    ++stats_.generated;
    auto drop = [&](EdgeVerdict why, NodeId to) {
      if (emitter_.on()) {
        emitter_.emit(0, EdgeGenerated{n, to, e.to, e.primitive, e.validityMask, why, e.duration[0]});
      }
    };
    if (e.verdict != EdgeVerdict::Kept) {
      drop(e.verdict, kNoNode);
      continue;
    }
    // if n' is valid in the primary (SH) / every (VEH) / any (PEH, GEH, GEGRH) hypothesis:
    if (!edgeAllowed(e)) {
      drop(EdgeVerdict::InvalidInMode, kNoNode);
      continue;
    }
    if (n == startNode_) startHasExit_ = true;
    // GEGRH: a path still valid in a hypothesis does not break it again where it was disputed.
    if (avoidsDisputes() && disputesMet(n, e) != 0) {
      drop(EdgeVerdict::InvalidInMode, kNoNode);
      continue;
    }
    const NodeId m = nodeFor(e.to);
    if (nodes_[m].status == NodeStatus::Invalid) {  // GEGRH: marked invalid by graph revision
      drop(EdgeVerdict::TargetInvalid, m);
      continue;
    }
    if (!std::isfinite(nodes_[m].h)) {  // the goal is unreachable from n' through this free space
      drop(EdgeVerdict::NotImproving, m);
      continue;
    }
    // UpdateCost(n, n'):
    std::array<double, kMaxHypotheses> gh{};
    Node& scratch = pehScratch_;
    if (mode_ == Mode::PEH) {
      gh = perEdgeCosts(n, e, m, scratch);
    } else if (multiHypothesis()) {
      gh = plainCosts(nodes_[n], e);
    } else {
      gh.fill(kInf);
      gh[0] = nodes_[n].g + e.duration[0];
    }
    const double g = multiHypothesis() ? meanCost(gh) : gh[0];
    const bool improves = g < nodes_[m].g || (nodes_[m].dropped && nodes_[m].parent != n);
    if (emitter_.on()) {
      emitter_.emit(0, EdgeGenerated{n, m, e.to, e.primitive, e.validityMask,
                                     improves ? EdgeVerdict::Kept : EdgeVerdict::NotImproving, g - nodes_[n].g});
    }
    if (!improves) continue;
    if (mode_ == Mode::PEH) {
      Node& mm = nodes_[m];
      mm.hParent = scratch.hParent;
      mm.hSegment = scratch.hSegment;
      mm.hDivergence = scratch.hDivergence;
      mm.consistentMask = scratch.consistentMask;
    } else {
      nodes_[m].consistentMask = nodes_[n].consistentMask & usableMask(e, hyps_);
    }
    // OPEN.insert(n')
    const double h = multiHypothesis() && mode_ != Mode::PEH ? heuristicOf(nodes_[m]) : nodes_[m].h;
    updateCost(n, e, m, gh, g, h);
  }
}

std::string Engine::boxedInMessage() const {
  const bool reverse = space_.lattice().reverse;
  return std::string("the start is boxed in: no ") + (reverse ? "forward or reverse" : "forward") +
         " motion from the start pose is collision-free and within the speed limits" +
         (mode_ == Mode::SH ? "" : multiHypothesis() ? " in the primary (newest) map" : " in this mode") +
         (reverse ? "" : " (reverse driving is off: lattice.reverse in the problem file)");
}

// ARA*'s ImprovePath with the paper's loop body: pop, close, goal test, expand.
// Returns true when a solution for the current epsilon was accepted.
bool Engine::improvePath() {
  // while OPEN not empty:
  while (!open_.empty()) {
    if (timeUp() || primaryUnreachable_) return false;
    const NodeId n = open_.pop();        // n <- OPEN.pop()
    nodes_[n].status = NodeStatus::Closed;  // CLOSED <- n
    if (nodes_[n].isGoal) {              // if n is goal:
      if (emitter_.on()) {
        const bool accepted = !multiHypothesis() || nodes_[n].evaluated;  // as onGoalPopped decides
        emitter_.emit(0, GoalReached{n, nodes_[n].g, accepted ? GoalOutcome::Accepted : GoalOutcome::Evaluate});
      }
      if (onGoalPopped(n)) return true;
      continue;
    }
    expand(n);
  }
  return false;
}

SolveResult Engine::run() {
  SolveResult result;
  space_.prepareHeuristic(freeSpace_);
  if (mode_ == Mode::GEGRH && params_.hypothesisHeuristic == HypothesisHeuristic::Mean) {
    for (std::size_t h = 0; h < hyps_; ++h) space_.prepareHeuristicFor(h);  // heuristicOf's per-hypothesis bounds
  }
  // The per-hypothesis heuristics that goal reroutes use are prepared by the first goal reroute
  // in each hypothesis (Engine::reroute): a 2D search over the map each (about 2 ms on the demo
  // maps), paid only by runs that reroute in that hypothesis.
  const LatticeState startState = space_.startState();
  const NodeId start = nodeFor(startState);
  startNode_ = start;
  Node& s = nodes_[start];
  s.g = 0.0;
  s.gh.fill(0.0);
  s.consistentMask = (1u << hyps_) - 1;
  if (mode_ == Mode::GEGRH) {
    // A secondary hypothesis in which the start cannot move, or the goal is walled off, fails every reroute
    // (its cost is the path's own plus the penalty): charge the penalty once, here, instead of
    // finding it out at every goal (which is all GEGRH did on such problems until the deadline).
    std::vector<LatticeEdge> out;
    for (std::size_t h = 1; h < hyps_; ++h) {
      space_.prepareHeuristicFor(h);
      space_.successorsIn(startState, h, out);  // none: boxed in there (an obstacle within stopping distance)
      if (!out.empty() && std::isfinite(space_.heuristicIn(startState, h))) continue;
      lostAtStart_ |= 1u << h;
      s.consistentMask &= ~(1u << h);
      s.gh[h] = params_.failedReroutePenalty;
    }
    s.g = meanCost(s.gh);
  }
  // Every solution of a multi-hypothesis mode is a trajectory in the primary (newest) map. When
  // none leaves the start there, the older maps' free space still lets the search run, and every
  // goal it reaches is dropped (seen in a closed-loop drive: 800 goal evaluations, no solution, the
  // whole budget spent). Stop at once, as SH does on a boxed-in start.
  bool primaryBoxedIn = false;
  if (multiHypothesis()) {
    std::vector<LatticeEdge> out;
    space_.successorsIn(startState, 0, out);
    primaryBoxedIn = out.empty();
  }
  if (multiHypothesis() && mode_ != Mode::PEH) s.h = heuristicOf(s);
  s.hParent.fill(kNoNode);
  s.hSegment.fill(-1);
  s.hDivergence.fill(start);
  epsilon_ = std::max(1.0, params_.initialEpsilon);
  if (emitter_.on()) {
    emitter_.emit(0, SearchStarted{mode_, static_cast<std::uint32_t>(hyps_), start, startState, epsilon_,
                                   params_.timeLimit});
  }
  insertOpen(start);  // OPEN <- {start node}; CLOSED <- {}

  FinishReason reason = FinishReason::Exhausted;
  for (;;) {
    if (primaryBoxedIn) break;
    ++iteration_;
    ++stats_.iterations;
    if (emitter_.on()) emitter_.emit(0, IterationStarted{iteration_, epsilon_});
    const bool solved = improvePath();
    if (stopped_) {
      reason = stopReason_;
      break;
    }
    if (!solved) {
      reason = FinishReason::Exhausted;
      break;
    }
    if (epsilon_ <= 1.0) {
      reason = FinishReason::Optimal;
      break;
    }
    // Lower epsilon, move INCONS into OPEN, re-key OPEN, empty CLOSED.
    epsilon_ = std::max(1.0, epsilon_ - params_.epsilonStep);
    for (NodeId n : incons_) {
      if (nodes_[n].status == NodeStatus::Incons) insertOpen(n);
    }
    incons_.clear();
    std::vector<NodeId> openNodes;
    open_.forEach([&](NodeId n, const OpenKey&) { openNodes.push_back(n); });
    for (NodeId n : openNodes) open_.update(n, key(nodes_[n]));
    for (Node& n : nodes_) {
      if (n.status == NodeStatus::Closed) n.status = NodeStatus::New;
    }
  }

  stats_.planningTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  if (haveSolution_) {
    result.status = reason == FinishReason::Optimal ? SolveStatus::Optimal : SolveStatus::TimeLimitWithSolution;
    if (reason == FinishReason::Exhausted) {
      // OPEN emptied after a solution (only when a later candidate was discarded): no better
      // solution exists in the space searched at this epsilon.
      result.status = bestEpsilon_ <= 1.0 ? SolveStatus::Optimal : SolveStatus::TimeLimitWithSolution;
      result.message = "the search space was exhausted at epsilon " + std::to_string(epsilon_);
    }
    result.path = best_.primaryStates;
    result.trajectory = best_.primaryTrajectory;
    result.pathDuration = best_.primaryDuration;
    result.searchCost = bestCost_;
    result.epsilon = bestEpsilon_;
  } else {
    result.status = reason == FinishReason::Exhausted ? SolveStatus::NoPath : SolveStatus::TimeLimitNoSolution;
    result.message = reason == FinishReason::Exhausted ? "the search space was exhausted without reaching the goal"
                                                       : "the deadline passed before any solution was found";
    if (reason == FinishReason::Exhausted && !startHasExit_) result.message = boxedInMessage();
    if (primaryUnreachable_) {
      result.message = "no trajectory in the primary (newest) map reaches the goal from the start: the reroute from "
                       "the start searched every one it could reach";
    }
  }
  result.stats = stats_;
  if (emitter_.on()) {
    emitter_.emit(0, SearchFinished{reason, stats_.expansions, stats_.planningTime, epsilon_, haveSolution_});
  }
  return result;
}

}  // namespace hyposcope::search
