// What happens when a goal node is popped: SH and VEH accept it (Algorithm VEH, line 7); GEH,
// GEGRH and PEH first evaluate it in every hypothesis (reroute from the divergence point to the
// goal, update the goal-edge cost, reinsert), and accept it when it is popped again evaluated.
// GEGRH then revises the graph (Algorithm Graph Revision).
#include <algorithm>
#include <cmath>

#include "engine.hpp"

namespace hyposcope::search {

std::vector<NodeId> Engine::pathTo(NodeId n) const {
  std::vector<NodeId> path;
  for (NodeId c = n; c != kNoNode; c = nodes_[c].parent) {
    path.push_back(c);
    if (path.size() > nodes_.size()) break;  // defensive: a cycle would be a bug
  }
  std::reverse(path.begin(), path.end());
  return path;
}

void Engine::primaryTrajectoryOf(const std::vector<NodeId>& path, GoalRecord& record) const {
  record.primaryStates.clear();
  record.primaryTrajectory.clear();
  for (std::size_t i = 0; i < path.size(); ++i) {
    record.primaryStates.push_back(nodes_[path[i]].state);
    if (i > 0) {
      appendEdgeTrajectory(space_, nodes_[path[i - 1]].state, nodes_[path[i]].primitive, nodes_[path[i]].state.speed, 0,
                            record.primaryTrajectory);
    }
  }
}

void Engine::acceptSolution(NodeId n) {
  const Node& node = nodes_[n];
  if (!haveSolution_) {
    stats_.timeToFirstSolution = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }
  // The popped goal has the least key, so the best solution so far is epsilon-suboptimal for
  // the current epsilon whether or not this one improves on it.
  const bool better = !haveSolution_ || node.g < bestCost_;
  haveSolution_ = true;
  bestEpsilon_ = epsilon_;
  if (better) {
    if (node.goalRecord >= 0) {
      best_ = goalRecords_[static_cast<std::size_t>(node.goalRecord)];
    } else {  // SH, VEH: the back-pointer path is the primary trajectory
      best_ = GoalRecord{};
      primaryTrajectoryOf(pathTo(n), best_);
      best_.primaryDuration = node.g;
      best_.primaryValid = true;
    }
    bestCost_ = node.g;
    // The path through back-pointers (in GEGRH through the composite edge of a revised goal).
    if (emitter_.on()) emitter_.emit(0, SolutionImproved{bestCost_, best_.primaryDuration, epsilon_, pathTo(n)});
  }
  insertOpen(n);  // stays a candidate for the next, lower epsilon
}

bool Engine::onGoalPopped(NodeId n) {
  if (!multiHypothesis() || nodes_[n].evaluated) {
    acceptSolution(n);
    return true;
  }
  // An unevaluated goal: evaluate it. The evaluated candidate goes back on OPEN as its own node
  // (evaluateGoal); this lattice node stays closed and may still be reached by other paths.
  evaluateGoal(n);
  return false;
}


// GEH Algorithm lines 7-11 (and the goal step of PEH and GEGRH): for all hypotheses, if the path
// is invalid there, reroute from its divergence point to the goal and update the goal-edge cost.
void Engine::evaluateGoal(NodeId n) {
  const std::vector<NodeId> path = pathTo(n);
  GoalRecord rec;
  std::size_t firstDivergence = path.size();  // index along path of the earliest divergence
  for (std::size_t h = 0; h < hyps_; ++h) {
    if ((lostAtStart_ >> h) & 1u) {  // failed from the start: the penalty is already in gh[h]
      rec.cost[h] = nodes_[n].gh[h];
      rec.failed[h] = true;
      continue;
    }
    // The divergence point: the last node up to which the path is valid in h.
    std::size_t i = 1;
    if (mode_ == Mode::PEH) {
      i = ((nodes_[n].consistentMask >> h) & 1u) ? path.size() : 0;
    } else {
      while (i < path.size() && ((nodes_[path[i]].edgeMask >> h) & 1u)) ++i;
    }
    if (i >= path.size()) {  // valid in h: the goal-edge cost in h is the path's own
      rec.cost[h] = nodes_[n].gh[h];
      if (h == 0) {
        if (mode_ == Mode::PEH) {
          historyOf(0, n, rec);
        } else {
          primaryTrajectoryOf(path, rec);
          rec.primaryDuration = rec.cost[0];
        }
        rec.primaryValid = true;
      }
      continue;
    }
    const NodeId d = mode_ == Mode::PEH ? nodes_[n].hDivergence[h] : path[i - 1];
    if (mode_ != Mode::PEH) firstDivergence = std::min(firstDivergence, i - 1);
    if (avoidsDisputes()) markDisputed(h, path[i - 1], path[i]);  // GEGRH: what h disputes
    if (emitter_.on()) emitter_.emit(0, DivergenceFound{n, static_cast<std::uint32_t>(h), d});
    // Reroute from divergence point to goal (backing off along the history if it cannot).
    std::vector<NodeId> chain;
    for (NodeId c = d; c != kNoNode; c = mode_ == Mode::PEH ? nodes_[c].hParent[h] : nodes_[c].parent) {
      chain.push_back(c);
      if (chain.size() > nodes_.size()) break;
    }
    NodeId from = d;
    RerouteResult r = rerouteWithBackoff(h, chain, std::nullopt, kNoNode, from);
    if (r.success) {
      rec.cost[h] = nodes_[from].gh[h] + r.cost;
      rec.rerouted[h] = true;
      if (h == 0) {
        if (mode_ == Mode::PEH) {
          historyOf(0, from, rec);
        } else {
          primaryTrajectoryOf(pathTo(from), rec);
        }
        for (std::size_t k = 1; k < r.states.size(); ++k) rec.primaryStates.push_back(r.states[k]);
        rec.primaryTrajectory.insert(rec.primaryTrajectory.end(), r.trajectory.begin(), r.trajectory.end());
        rec.primaryDuration = rec.cost[0];
        rec.primaryValid = true;
      }
    } else {
      if (h == 0 && mode_ != Mode::PEH && from == startNode_ && r.exhausted) primaryUnreachable_ = true;
      // Failed reroute: the hypothesis is charged the path's own (colliding) cost plus a penalty.
      rec.cost[h] = nodes_[n].gh[h] + params_.failedReroutePenalty;
      rec.failed[h] = true;
    }
  }
  // Update goal-edge cost: the mean over hypotheses.
  double sum = 0.0;
  for (std::size_t h = 0; h < hyps_; ++h) sum += rec.cost[h];
  const double cost = sum / static_cast<double>(hyps_);
  const bool primaryValid = rec.primaryValid;
  std::vector<double> costs(rec.cost.begin(), rec.cost.begin() + static_cast<std::ptrdiff_t>(hyps_));
  NodeId candidate = kNoNode;
  if (primaryValid) {
    // The evaluated candidate becomes a node of its own: the goal state reached along this path,
    // with the goal-edge cost. The lattice node can then be reached by other paths independently.
    Node c = nodes_[n];
    c.g = cost;
    c.h = 0.0;
    for (std::size_t h = 0; h < hyps_; ++h) c.gh[h] = rec.cost[h];
    c.evaluated = true;
    c.goalRecord = static_cast<std::int32_t>(goalRecords_.size());
    c.status = NodeStatus::New;
    candidate = static_cast<NodeId>(nodes_.size());
    nodes_.push_back(c);
    children_.emplace_back();
    children_[c.parent].push_back(candidate);
    goalRecords_.push_back(std::move(rec));
  }
  // Update goal-edge cost: the lattice goal node now carries the evaluated cost, so a different
  // path into the same goal state competes with it and is evaluated when its nominal cost is
  // lower (without this, only paths nominally cheaper than the first one could ever reach this
  // goal state again, and GEH kept SH's path: docs/algorithms.md, "The goal node's cost").
  if (primaryValid) nodes_[n].g = cost;
  // Otherwise no trajectory valid in the primary hypothesis ends here along this path and the
  // candidate is dropped; the goal state stays open to other paths (Node::dropped).
  nodes_[n].dropped = !primaryValid;
  if (emitter_.on()) emitter_.emit(0, GoalEdgeCostUpdated{n, std::move(costs), cost, candidate});
  if (!primaryValid) return;
  // GEGRH: perform the graph revision step from the first divergence point of all hypotheses.
  // A divergence at the start node (index 0) cannot be revised: there is no parent to jump to.
  if (mode_ == Mode::GEGRH && firstDivergence < path.size() && firstDivergence > 0) {
    reviseGraph(candidate, path[firstDivergence]);
  } else {
    insertOpen(candidate);  // Reinsert goal node into OPEN
  }
}

// Algorithm Graph Revision.
void Engine::reviseGraph(NodeId goal, NodeId divergence) {
  ++stats_.revisions;
  const NodeId newParent = nodes_[divergence].parent;
  // 3: n_e.backPointer = n_d.backPointer (the candidate becomes one composite edge)
  nodes_[goal].parent = newParent;
  children_[newParent].push_back(goal);
  // 4: n_d.RemoveNodeDescendents(OPEN, CLOSED)
  std::vector<NodeId> removed;
  auto remove = [&](NodeId c) {
    Node& child = nodes_[c];
    open_.remove(c);
    child.status = NodeStatus::Removed;
    child.g = kInf;
    child.gh.fill(kInf);  // the parent pointer is kept: earlier candidates' paths run through it
    child.evaluated = false;
    child.goalRecord = -1;
    removed.push_back(c);
  };
  auto removable = [&](NodeId c) {
    const Node& child = nodes_[c];
    // Marked invalid by an earlier revision: stays so. An earlier candidate keeps its own
    // composite edge.
    return c != goal && child.status != NodeStatus::Removed && child.status != NodeStatus::Invalid && !child.evaluated;
  };
  std::vector<NodeId> stack{divergence};
  // GEGRH with disputed ground: every other path that breaks a hypothesis on marked ground from a
  // node still valid there was generated before the mark; it leaves the graph too (disputes.cpp).
  const std::vector<NodeId> stale = avoidsDisputes() ? staleDivergences() : std::vector<NodeId>{};
  for (NodeId c : stale) {
    if (!removable(c)) continue;
    remove(c);
    stack.push_back(c);
  }
  while (!stack.empty()) {
    const NodeId p = stack.back();
    stack.pop_back();
    for (NodeId c : children_[p]) {
      if (nodes_[c].parent != p || !removable(c)) continue;
      remove(c);
      stack.push_back(c);
    }
    children_[p].clear();
  }
  // 5: OPEN <- n_e
  insertOpen(goal);
  // 6: n_d.MarkInvalid()
  open_.remove(divergence);
  nodes_[divergence].status = NodeStatus::Invalid;
  if (emitter_.on()) emitter_.emit(0, GraphRevised{goal, divergence, newParent, std::move(removed)});
}

}  // namespace hyposcope::search
