// Reroutes of the goal evaluation and of PEH: the sub-search in one hypothesis (forward, the
// paper's Rerouter; or, to the goal region, an answer from that hypothesis's backward search),
// with the back-off along the history when the vehicle cannot get round from the divergence point.
#include <cmath>

#include "engine.hpp"

namespace hyposcope::search {

std::chrono::steady_clock::time_point Engine::rerouteDeadline() const {
  if (stop_.deadline == std::chrono::steady_clock::time_point::max()) return stop_.deadline;
  const auto now = std::chrono::steady_clock::now();
  const auto remaining = stop_.deadline > now ? stop_.deadline - now : std::chrono::steady_clock::duration::zero();
  return now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(remaining * params_.rerouteTimeShare);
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
  if (!target) space_.prepareHeuristicFor(h);  // once per hypothesis, outside the reroute's budget
  req.deadline = rerouteDeadline();
  RerouteResult r = rerouter_.run(req);
  ++stats_.reroutes;
  stats_.rerouteExpansions += r.expansions;
  if (!r.success) ++stats_.failedReroutes;
  return r;
}

RerouteResult Engine::rerouteWithBackoff(std::size_t h, const std::vector<NodeId>& chain,
                                         std::optional<LatticeState> target, NodeId targetNode, NodeId& usedFrom) {
  const VehicleParams& v = space_.vehicle();
  const double speed = space_.speed(nodes_[chain.front()].state);
  const double backoff = speed * speed / (2.0 * v.maxDeceleration) + v.minTurningRadius;
  // Distance travelled back along the history to each element of the chain.
  std::vector<double> back(chain.size(), 0.0);
  for (std::size_t k = 1; k < chain.size(); ++k) {
    const Pose2 a = space_.pose(nodes_[chain[k - 1]].state);
    const Pose2 b = space_.pose(nodes_[chain[k]].state);
    back[k] = back[k - 1] + std::hypot(a.x - b.x, a.y - b.y);
  }
  RerouteResult r;
  std::size_t k = 0;
  for (int attempt = 0; attempt < 3; ++attempt) {
    if (attempt > 0) {
      const double wanted = attempt * backoff;
      const std::size_t prev = k;
      while (k + 1 < chain.size() && back[k] < wanted) ++k;
      if (k == prev) break;  // reached the start: nowhere further back to try
    }
    const NodeId from = chain[k];
    usedFrom = from;
    if (!target) {
      const std::uint64_t key = (static_cast<std::uint64_t>(from) << 4) | h;
      if (auto it = goalRerouteCache_.find(key); it != goalRerouteCache_.end()) {
        r = it->second;
      } else {
        r = params_.goalReroutes == RerouteSearch::Backward
                ? backwardReroute(h, from)
                : reroute(h, from, nodes_[from].state, std::nullopt, kNoNode);
        goalRerouteCache_.emplace(key, r);
      }
    } else {
      r = reroute(h, from, nodes_[from].state, target, targetNode);
    }
    r.fromNode = from;
    if (r.success) break;
  }
  return r;
}

// The reroute from `fromNode` to the goal region in h, read off h's backward search. In the trace
// it is a reroute context of its own, like a forward one, holding only its start and result: the
// backward search's expansions are not events (the schema has no backward context yet).
RerouteResult Engine::backwardReroute(std::size_t h, NodeId fromNode) {
  if (backward_.size() < hyps_) backward_.resize(hyps_);
  if (!backward_[h]) {
    space_.prepareHeuristicFor(h);  // the forward probe's heuristic, as for a forward reroute
    backward_[h] = std::make_unique<BackwardSearch>(space_, h, space_.startState());
  }
  BackwardSearch& search = *backward_[h];
  BackwardSearch::Budget budget;
  budget.maxExpansions = static_cast<std::uint64_t>(std::max<std::int64_t>(0, params_.rerouteMaxExpansions));
  budget.deadline = rerouteDeadline();
  budget.cancel = stop_.cancel;
  RerouteResult r;
  r.context = emitter_.newContext();
  r.fromNode = fromNode;
  if (emitter_.on()) {
    const double seconds = budget.deadline == std::chrono::steady_clock::time_point::max()
                               ? 0.0
                               : std::chrono::duration<double>(budget.deadline - std::chrono::steady_clock::now()).count();
    emitter_.emit(0, RerouteStarted{r.context, static_cast<std::uint32_t>(h), fromNode, kNoNode,
                                    params_.rerouteMaxExpansions, seconds});
  }
  const LatticeState& from = nodes_[fromNode].state;
  const BackwardSearch::Answer a = search.costToGo(from, epsilon_, budget);
  r.expansions = a.expansions;
  if (a.outcome == BackwardSearch::Outcome::Reached) {
    r.success = true;
    r.cost = a.cost;
    search.pathFrom(from, r.states, r.primitives);
    // Dense poses only where they are used: the primary's trajectory is the one the robot drives,
    // and the trace shows every reroute's. Other hypotheses' reroutes are costs only.
    if (h == 0 || emitter_.on()) {
      for (std::size_t i = 1; i < r.states.size(); ++i) {
        appendEdgeTrajectory(space_, r.states[i - 1], r.primitives[i], r.states[i].speed, h, r.trajectory);
      }
    }
  }
  ++stats_.reroutes;
  stats_.rerouteExpansions += r.expansions;
  if (!r.success) ++stats_.failedReroutes;
  if (emitter_.on()) {
    emitter_.emit(0, RerouteFinished{r.context, r.success, r.success ? r.cost : 0.0, r.expansions, r.trajectory});
  }
  return r;
}

}  // namespace hyposcope::search
