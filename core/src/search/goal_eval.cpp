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

RerouteResult Engine::reroute(std::size_t h, NodeId fromNode, const LatticeState& from,
                              std::optional<LatticeState> target, NodeId targetNode) {
  RerouteRequest req;
  req.hypothesis = h;
  req.fromNode = fromNode;
  req.from = from;
  req.target = target;
  req.targetNode = targetNode;
  req.epsilon = epsilon_;
  req.maxExpansions = params_.rerouteMaxExpansions;
  const auto now = std::chrono::steady_clock::now();
  if (stop_.deadline == std::chrono::steady_clock::time_point::max()) {
    req.deadline = stop_.deadline;
  } else {
    const auto remaining = stop_.deadline > now ? stop_.deadline - now : std::chrono::steady_clock::duration::zero();
    req.deadline = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(remaining * params_.rerouteTimeShare);
  }
  RerouteResult r = rerouter_.run(req);
  ++stats_.reroutes;
  stats_.rerouteExpansions += r.expansions;
  if (!r.success) ++stats_.failedReroutes;
  return r;
}

void Engine::acceptSolution(NodeId n) {
  Node& node = nodes_[n];
  GoalRecord record;
  if (node.goalRecord >= 0) {
    record = goalRecords_[static_cast<std::size_t>(node.goalRecord)];
  } else {  // SH, VEH: the back-pointer path is the primary trajectory
    primaryTrajectoryOf(pathTo(n), record);
    record.primaryDuration = mode_ == Mode::SH || mode_ == Mode::VEH ? node.g : node.gh[0];
    record.primaryValid = true;
  }
  if (!haveSolution_ && stats_.timeToFirstSolution < 0) {
    stats_.timeToFirstSolution = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }
  // The popped goal has the least key, so the best solution so far is epsilon-suboptimal for
  // the current epsilon whether or not this one improves on it.
  const bool better = !haveSolution_ || node.g < bestCost_;
  haveSolution_ = true;
  bestEpsilon_ = epsilon_;
  if (better) {
    best_ = std::move(record);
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
  evaluateGoal(n);
  const Node& node = nodes_[n];
  const GoalRecord& rec = goalRecords_[static_cast<std::size_t>(node.goalRecord)];
  if (!rec.primaryValid) {
    // No trajectory valid in the primary hypothesis ends here: the candidate is dropped. The node
    // may be reached again through another parent, and is evaluated afresh then.
    Node& dropped = nodes_[n];
    dropped.g = kInf;
    dropped.status = NodeStatus::New;
    dropped.evaluated = false;
    dropped.goalRecord = -1;
    return false;
  }
  if (mode_ != Mode::GEGRH || nodes_[n].status != NodeStatus::Open) insertOpen(n);  // Reinsert goal node into OPEN
  return false;
}

}  // namespace hyposcope::search

namespace hyposcope::search {

// GEH Algorithm lines 7-11 (and the goal step of PEH and GEGRH): for all hypotheses, if the path
// is invalid there, reroute from its divergence point to the goal and update the goal-edge cost.
void Engine::evaluateGoal(NodeId n) {
  const std::vector<NodeId> path = pathTo(n);
  GoalRecord rec;
  std::size_t firstDivergence = path.size();  // index along path of the earliest divergence
  for (std::size_t h = 0; h < hyps_; ++h) {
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
    if (emitter_.on()) emitter_.emit(0, DivergenceFound{n, static_cast<std::uint32_t>(h), d});
    // Reroute from divergence point to goal.
    RerouteResult r = reroute(h, d, nodes_[d].state, std::nullopt, kNoNode);
    if (r.success) {
      rec.cost[h] = nodes_[d].gh[h] + r.cost;
      rec.rerouted[h] = true;
      if (h == 0) {
        if (mode_ == Mode::PEH) {
          historyOf(0, d, rec);
        } else {
          primaryTrajectoryOf(pathTo(d), rec);
        }
        for (std::size_t k = 1; k < r.states.size(); ++k) rec.primaryStates.push_back(r.states[k]);
        rec.primaryTrajectory.insert(rec.primaryTrajectory.end(), r.trajectory.begin(), r.trajectory.end());
        rec.primaryDuration = rec.cost[0];
        rec.primaryValid = true;
      }
    } else {
      // Failed reroute: the hypothesis is charged the path's own (colliding) cost plus a penalty.
      rec.cost[h] = nodes_[n].gh[h] + params_.failedReroutePenalty;
      rec.failed[h] = true;
    }
  }
  // Update goal-edge cost: the mean over hypotheses.
  double sum = 0.0;
  for (std::size_t h = 0; h < hyps_; ++h) sum += rec.cost[h];
  Node& goal = nodes_[n];
  goal.g = sum / static_cast<double>(hyps_);
  for (std::size_t h = 0; h < hyps_; ++h) goal.gh[h] = rec.cost[h];
  goal.evaluated = true;
  goal.goalRecord = static_cast<std::int32_t>(goalRecords_.size());
  if (emitter_.on()) {
    emitter_.emit(0, GoalEdgeCostUpdated{n, std::vector<double>(rec.cost.begin(), rec.cost.begin() + hyps_), goal.g});
  }
  const bool primaryValid = rec.primaryValid;
  goalRecords_.push_back(std::move(rec));
  // GEGRH: perform the graph revision step from the first divergence point of all hypotheses.
  // A divergence at the start node (index 0) cannot be revised: there is no parent to jump to.
  if (mode_ == Mode::GEGRH && primaryValid && firstDivergence < path.size() && firstDivergence > 0) {
    reviseGraph(n, path[firstDivergence]);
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
  std::vector<NodeId> stack{divergence};
  while (!stack.empty()) {
    const NodeId p = stack.back();
    stack.pop_back();
    for (NodeId c : children_[p]) {
      Node& child = nodes_[c];
      if (child.parent != p || c == goal || child.status == NodeStatus::Removed) continue;
      open_.remove(c);
      child.status = NodeStatus::Removed;
      child.g = kInf;
      child.gh.fill(kInf);
      child.parent = kNoNode;
      child.evaluated = false;
      child.goalRecord = -1;
      removed.push_back(c);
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
