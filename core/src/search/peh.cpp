// Algorithm PEH, lines 10-13: for every hypothesis in which n -> n' is invalid, reroute around
// it; the cost of n' is the average over hypotheses. When the obstacle spans several expansions
// (the paper's Case 2) the node's own history in that hypothesis is already broken, so the
// reroute starts from the last node before the obstacle, found through the history.
#include <cmath>

#include "engine.hpp"

namespace hyposcope::search {

namespace {

// Reroutes in secondary hypotheses reach a target at any speed (rerouter.cpp), so there the
// speed is not part of the key.
std::uint64_t segmentKey(std::size_t h, NodeId from, const LatticeState& target) {
  LatticeState t = target;
  if (h != 0) t.speed = 0;
  std::uint64_t k = packState(t);
  k ^= (static_cast<std::uint64_t>(from) + 0x9e3779b97f4a7c15ULL) * 0xbf58476d1ce4e5b9ULL;
  return (k << 3) ^ (k >> 61) ^ h;
}

}  // namespace

std::array<double, kMaxHypotheses> Engine::perEdgeCosts(NodeId from, const EdgeEval& e, NodeId to, Node& out) {
  std::array<double, kMaxHypotheses> gh = plainCosts(nodes_[from], e);  // nominal where invalid
  const std::uint32_t targetValid = space_.stateValidityMask(e.to);
  out.consistentMask = 0;
  for (std::size_t h = 0; h < hyps_; ++h) {
    const Node& n = nodes_[from];
    const bool nConsistent = (n.consistentMask >> h) & 1u;
    const bool edgeValid = ((e.validityMask >> h) & 1u) && std::isfinite(e.duration[h]);
    out.hParent[h] = from;
    out.hSegment[h] = -1;
    if (nConsistent && edgeValid) {  // the plain edge is this hypothesis's history
      out.consistentMask |= 1u << h;
      out.hDivergence[h] = to;
      continue;
    }
    // Reroute(n, n', hypothesis): from n (Case 1) or from n's divergence point (Case 2).
    const NodeId start = nConsistent ? from : n.hDivergence[h];
    out.hDivergence[h] = start;
    if (!((targetValid >> h) & 1u)) continue;  // n' itself collides in h: nothing to reroute to yet
    const std::uint64_t k = segmentKey(h, start, e.to);
    std::int32_t seg = -1;
    if (auto it = segmentCache_.find(k); it != segmentCache_.end()) {
      seg = it->second;
    } else {
      std::vector<NodeId> chain;
      for (NodeId c = start; c != kNoNode; c = nodes_[c].hParent[h]) {
        chain.push_back(c);
        if (chain.size() > nodes_.size()) break;
      }
      NodeId used = start;
      RerouteResult r = rerouteWithBackoff(h, chain, e.to, to, used);
      seg = static_cast<std::int32_t>(segments_.size());
      segments_.push_back(std::move(r));
      segmentCache_.emplace(k, seg);
    }
    const RerouteResult& r = segments_[static_cast<std::size_t>(seg)];
    if (!r.success) continue;  // stays inconsistent; the goal evaluation settles it
    gh[h] = nodes_[r.fromNode].gh[h] + r.cost;
    out.hParent[h] = r.fromNode;
    out.hSegment[h] = seg;
    out.hDivergence[h] = to;
    out.consistentMask |= 1u << h;
  }
  return gh;
}

void Engine::historyOf(std::size_t h, NodeId n, GoalRecord& record) const {
  // Walk hParent back to the start, collecting plain edges and reroute segments.
  struct Step {
    NodeId node;
    NodeId parent;
    std::int32_t segment;
  };
  std::vector<Step> steps;
  for (NodeId c = n; c != kNoNode && nodes_[c].hParent[h] != kNoNode;) {
    const Node& node = nodes_[c];
    steps.push_back({c, node.hParent[h], node.hSegment[h]});
    c = node.hParent[h];
    if (steps.size() > nodes_.size()) break;  // defensive
  }
  record.primaryStates.clear();
  record.primaryTrajectory.clear();
  NodeId first = steps.empty() ? n : steps.back().parent;
  record.primaryStates.push_back(nodes_[first].state);
  for (auto it = steps.rbegin(); it != steps.rend(); ++it) {
    if (it->segment < 0) {
      appendEdgeTrajectory(space_, nodes_[it->parent].state, nodes_[it->node].primitive, nodes_[it->node].state.speed, h,
                            record.primaryTrajectory);
      record.primaryStates.push_back(nodes_[it->node].state);
    } else {
      const RerouteResult& r = segments_[static_cast<std::size_t>(it->segment)];
      for (std::size_t k = 1; k < r.states.size(); ++k) record.primaryStates.push_back(r.states[k]);
      record.primaryTrajectory.insert(record.primaryTrajectory.end(), r.trajectory.begin(), r.trajectory.end());
    }
  }
  record.primaryDuration = nodes_[n].gh[h];
}

}  // namespace hyposcope::search
