// GEGRH's disputed ground: what a goal evaluation learns about a hypothesis's inconsistency is kept
// for the rest of the search (docs/algorithms.md, "GEGRH", why revisions looped). Marking the
// divergence state invalid alone let the next candidate meet the same obstacle, or the same slow
// ground, one lattice state further on, be evaluated, revised and found as dear, dozens of times.
// Also the heuristic of GEH and GEGRH nodes.
#include <algorithm>
#include <cmath>

#include "engine.hpp"

namespace hyposcope::search {

bool Engine::markDisputed(std::size_t h, NodeId from, NodeId to) {
  // What makes the edge unusable in h: blocked cells (an obstacle), or else the costliest cells
  // under it, whose terrain speed cap the edge's speeds break (slow ground, unknown ground).
  const LatticeState& s = nodes_[from].state;
  const std::uint16_t primitive = nodes_[to].primitive;
  const std::uint8_t worst = space_.swathMaxCost(s, primitive, h);
  if (worst == 0) return false;  // infeasible on free ground too: nothing in the map to mark
  std::vector<std::size_t> cells;
  space_.swathCellsAtLeast(s, primitive, h, worst, cells);
  if (disputed_.size() < hyps_) disputed_.resize(hyps_);
  auto& marks = disputed_[h];
  const bool fresh = marks.empty() || std::any_of(cells.begin(), cells.end(), [&](std::size_t i) { return marks[i] == 0; });
  if (!fresh) return false;
  space_.markComponent(h, cells, worst, marks);
  disputeCacheNode_ = kNoNode;  // what an edge touches has changed
  return true;
}

std::vector<NodeId> Engine::staleDivergences() const {
  std::vector<NodeId> out;
  if (disputed_.empty()) return out;
  for (NodeId c = 0; c < nodes_.size(); ++c) {
    const Node& n = nodes_[c];
    if (n.parent == kNoNode || n.evaluated || n.status == NodeStatus::Removed || n.status == NodeStatus::Invalid) {
      continue;
    }
    const Node& p = nodes_[n.parent];
    for (std::size_t h = 0; h < hyps_ && h < disputed_.size(); ++h) {
      if (disputed_[h].empty() || ((p.consistentMask >> h) & 1u) == 0) continue;
      if ((n.edgeMask >> h) & 1u) continue;
      if (space_.swathTouchesMarked(p.state, n.primitive, disputed_[h])) {
        out.push_back(c);
        break;
      }
    }
  }
  return out;
}

std::uint32_t Engine::disputesMet(NodeId n, const EdgeEval& e) {
  if (disputed_.empty()) return 0;
  if (disputeCacheNode_ != n) {
    disputeCacheNode_ = n;
    disputePrimitive_.fill(-1);
  }
  std::uint32_t met = 0;
  for (std::size_t h = 0; h < hyps_ && h < disputed_.size(); ++h) {
    if (disputed_[h].empty()) continue;
    if (((nodes_[n].consistentMask >> h) & 1u) == 0 || ((e.feasibleMask >> h) & 1u)) continue;
    if (disputePrimitive_[h] != e.primitive) {  // the swath, so its cells, is the same for every end speed
      disputePrimitive_[h] = e.primitive;
      disputeTouches_[h] = space_.swathTouchesMarked(nodes_[n].state, e.primitive, disputed_[h]);
    }
    if (disputeTouches_[h]) met |= 1u << h;
  }
  return met;
}

double Engine::heuristicOf(const Node& n) const {
  const double any = space_.heuristic(n.state, freeSpace_);
  if (mode_ != Mode::GEGRH || params_.hypothesisHeuristic != HypothesisHeuristic::Mean) return any;
  // Where the path is still valid in h, its evaluated cost in h is either a trajectory inside h
  // (at least h's own bound) or, when the reroute fails, nominal times through cells free in some
  // hypothesis plus the penalty; elsewhere the union's bound. docs/algorithms.md, "Heuristic".
  const double failed = any + params_.failedReroutePenalty;
  double sum = 0.0;
  for (std::size_t h = 0; h < hyps_; ++h) {
    sum += ((n.consistentMask >> h) & 1u) ? std::min(space_.heuristicIn(n.state, h), failed) : any;
  }
  return sum / static_cast<double>(hyps_);
}

}  // namespace hyposcope::search
