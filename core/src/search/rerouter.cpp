#include "rerouter.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "open_list.hpp"

namespace hyposcope::search {

namespace {

struct SubNode {
  LatticeState state;
  double g = kInf;
  double h = 0.0;
  NodeId parent = kNoNode;
  std::uint16_t primitive = 0;
  bool closed = false;
};

}  // namespace

RerouteResult Rerouter::run(const RerouteRequest& req) {
  RerouteResult result;
  result.context = emitter_.newContext();
  const ContextId ctx = result.context;
  const auto h = req.hypothesis;
  const double vmax = space_.vehicle().maxSpeed;

  if (emitter_.on()) {
    const double budget =
        req.deadline == std::chrono::steady_clock::time_point::max()
            ? 0.0
            : std::chrono::duration<double>(req.deadline - std::chrono::steady_clock::now()).count();
    emitter_.emit(req.parentContext, RerouteStarted{ctx, static_cast<std::uint32_t>(h), req.fromNode,
                                                    req.targetNode, req.maxExpansions, budget});
  }

  auto heuristic = [&](const LatticeState& s) {
    if (req.target) {
      const Pose2 a = space_.pose(s);
      const Pose2 b = space_.pose(*req.target);
      return std::hypot(a.x - b.x, a.y - b.y) / vmax;
    }
    return space_.heuristicIn(s, h);
  };
  // In a secondary hypothesis a target is reached at its position and heading, at any speed:
  // its history there is a cost estimate, and demanding the exact speed makes most reroutes fail
  // on the acceleration limits alone. In the primary hypothesis, whose history is the trajectory
  // the robot drives, the speed must match too, or the trajectory would jump in speed.
  auto reached = [&](const LatticeState& s) {
    if (!req.target) return space_.isGoal(s);
    if (h == 0) return s == *req.target;
    return s.x == req.target->x && s.y == req.target->y && s.heading == req.target->heading;
  };

  std::vector<SubNode> nodes;
  std::unordered_map<LatticeState, NodeId, LatticeStateHash> index;
  OpenList open;
  auto nodeFor = [&](const LatticeState& s) -> NodeId {
    auto [it, inserted] = index.try_emplace(s, static_cast<NodeId>(nodes.size()));
    if (inserted) nodes.push_back(SubNode{s, kInf, heuristic(s)});
    return it->second;
  };

  const NodeId start = nodeFor(req.from);
  nodes[start].g = 0.0;
  open.push(start, {req.epsilon * nodes[start].h, nodes[start].h});

  NodeId found = kNoNode;
  bool outOfBudget = false;
  while (!open.empty()) {
    // Budget: expansions, the reroute's deadline, and the caller's cancel flag.
    if (req.maxExpansions > 0 && result.expansions >= static_cast<std::uint64_t>(req.maxExpansions)) {
      outOfBudget = true;
      break;
    }
    if ((result.expansions & 63u) == 0) {
      if (std::chrono::steady_clock::now() >= req.deadline ||
          (stop_.cancel && stop_.cancel->load(std::memory_order_relaxed))) {
        outOfBudget = true;
        break;
      }
    }
    const NodeId n = open.pop();
    SubNode& sn = nodes[n];
    if (!std::isfinite(sn.h)) break;  // only dead ends left
    sn.closed = true;
    if (reached(sn.state)) {
      found = n;
      break;
    }
    ++result.expansions;
    if (emitter_.on()) emitter_.emit(ctx, NodeExpanded{n, sn.g, sn.h});
    space_.successors(sn.state, successors_);
    const double gN = nodes[n].g;
    for (const EdgeEval& e : successors_) {
      const double c = e.duration[h];
      if (!e.usableIn(h)) {  // collides in h, or its speed change is infeasible there
        if (emitter_.on()) {
          emitter_.emit(ctx, EdgeGenerated{n, kNoNode, e.to, e.primitive, e.validityMask,
                                           e.verdict == EdgeVerdict::Kept ? EdgeVerdict::InvalidInMode : e.verdict,
                                           c});
        }
        continue;
      }
      const NodeId m = nodeFor(e.to);
      SubNode& sm = nodes[m];
      const bool improves = gN + c < sm.g && !sm.closed;
      if (emitter_.on()) {
        emitter_.emit(ctx, EdgeGenerated{n, m, e.to, e.primitive, e.validityMask,
                                         improves ? EdgeVerdict::Kept : EdgeVerdict::NotImproving, c});
      }
      if (!improves) continue;
      sm.g = gN + c;
      sm.parent = n;
      sm.primitive = e.primitive;
      open.push(m, {sm.g + req.epsilon * sm.h, sm.h});
      if (emitter_.on()) {
        emitter_.emitInPlace<NodeCostImproved>(ctx, [&](NodeCostImproved& ev) {
          ev.node = m;
          ev.parent = n;
          ev.primitive = e.primitive;
          ev.g = sm.g;
          ev.h = sm.h;
          ev.inOpen = true;
          ev.perHypothesis.clear();  // keeps the storage the main search's events refill
        });
      }
    }
  }

  result.exhausted = found == kNoNode && !outOfBudget;
  if (found != kNoNode) {
    result.success = true;
    result.cost = nodes[found].g;
    for (NodeId n = found; n != kNoNode; n = nodes[n].parent) {
      result.states.push_back(nodes[n].state);
      result.primitives.push_back(nodes[n].primitive);
    }
    std::reverse(result.states.begin(), result.states.end());
    std::reverse(result.primitives.begin(), result.primitives.end());
    for (std::size_t i = 1; i < result.states.size(); ++i) {
      appendEdgeTrajectory(space_, result.states[i - 1], result.primitives[i], result.states[i].speed, h,
                            result.trajectory);
    }
  }
  if (emitter_.on()) {
    emitter_.emit(req.parentContext, RerouteFinished{ctx, result.success, result.success ? result.cost : 0.0,
                                       result.expansions, result.trajectory});
  }
  return result;
}

}  // namespace hyposcope::search
