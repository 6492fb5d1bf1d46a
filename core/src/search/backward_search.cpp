#include "backward_search.hpp"

#include <algorithm>
#include <cmath>

namespace hyposcope::search {

BackwardSearch::BackwardSearch(const SearchSpace& space, std::size_t hypothesis, const LatticeState& anchor)
    : space_(space),
      h_(hypothesis),
      secondsPerCell_(space.lattice().spacing / space.vehicle().maxSpeed),
      anchorX_(anchor.x),
      anchorY_(anchor.y) {
  // Every goal state whose footprint is free in this hypothesis is a source, at time 0 (edges
  // into the others all collide, their swaths holding the end footprint).
  for (const LatticeState& s : space_.goalStates()) {
    if (((space_.stateValidityMask(s) >> h_) & 1u) == 0) continue;
    const NodeId n = nodeFor(s);
    nodes_[n].g = 0.0;
    nodes_[n].exact = true;
    open_.push(n, keyOf(nodes_[n]));
  }
}

NodeId BackwardSearch::nodeFor(const LatticeState& s) {
  auto [it, inserted] = index_.try_emplace(s, static_cast<NodeId>(nodes_.size()));
  if (inserted) nodes_.push_back(Node{s});
  return it->second;
}

// Straight-line time from the anchor to s: a lower bound on any trajectory between them (an
// edge never takes less than its length over the top speed), and consistent (a metric). Lattice
// positions are integers, so this is a square root of an integer.
double BackwardSearch::toAnchor(const LatticeState& s) const {
  const double dx = static_cast<double>(s.x - anchorX_);
  const double dy = static_cast<double>(s.y - anchorY_);
  return secondsPerCell_ * std::sqrt(dx * dx + dy * dy);
}

OpenKey BackwardSearch::keyOf(const Node& n) const {
  const double h = toAnchor(n.state);
  return {n.g + epsilon_ * h, h};
}

// ARA*'s step between iterations: states improved after their expansion (INCONS) join OPEN,
// OPEN is keyed for the new epsilon, and nothing counts as expanded in the new round.
void BackwardSearch::setEpsilon(double epsilon) {
  if (epsilon == epsilon_) return;
  epsilon_ = epsilon;
  ++round_;
  std::vector<NodeId> all = incons_;
  incons_.clear();
  for (NodeId n : all) nodes_[n].incons = false;
  open_.forEach([&](NodeId n, const OpenKey&) { all.push_back(n); });
  open_.clear();
  for (NodeId n : all) open_.push(n, keyOf(nodes_[n]));
}

bool BackwardSearch::spent(const Budget& budget, std::uint64_t done) const {
  if (budget.maxExpansions > 0 && done >= budget.maxExpansions) return true;
  if ((done & 63u) != 0) return false;
  if (budget.cancel && budget.cancel->load(std::memory_order_relaxed)) return true;
  return std::chrono::steady_clock::now() >= budget.deadline;
}

void BackwardSearch::expand(NodeId n) {
  nodes_[n].closedIn = round_;
  if (epsilon_ == 1.0) nodes_[n].exact = true;  // consistent keys: it leaves OPEN with its least time
  ++expansions_;
  const LatticeState state = nodes_[n].state;
  const double g = nodes_[n].g;
  space_.predecessorsIn(state, h_, edges_);
  for (const LatticeEdge& e : edges_) {
    const NodeId m = nodeFor(e.from);
    Node& pred = nodes_[m];
    if (pred.exact) continue;
    const double cost = g + e.duration;
    if (!(cost < pred.g)) continue;
    pred.g = cost;
    pred.next = n;
    pred.primitive = e.primitive;
    pred.step = e.duration;
    if (pred.closedIn != round_) {
      open_.push(m, keyOf(pred));
    } else if (!pred.incons) {  // expanded in this round already: its turn comes next round
      pred.incons = true;
      incons_.push_back(m);
    }
  }
}

BackwardSearch::Answer BackwardSearch::reached(NodeId n, Answer a) {
  Node& node = nodes_[n];
  if (node.closedIn != round_) node.answeredIn = round_;
  if (epsilon_ == 1.0) node.exact = true;
  a.outcome = Outcome::Reached;
  // The time of the path the tree gives (at most g: a state down the path may have improved since).
  a.cost = 0.0;
  for (NodeId c = n; nodes_[c].next != kNoNode; c = nodes_[c].next) a.cost += nodes_[c].step;
  return a;
}

void BackwardSearch::backwardStep() {
  const NodeId n = open_.pop();
  expand(n);
}

BackwardSearch::Answer BackwardSearch::costToGo(const LatticeState& s, double epsilon, const Budget& budget) {
  setEpsilon(std::max(1.0, epsilon));
  Answer a;
  if (const auto it = index_.find(s); it != index_.end() && settled(nodes_[it->second])) return reached(it->second, a);
  const NodeId target = nodeFor(s);
  startForward(s);
  for (;;) {
    if (settled(nodes_[target])) return reached(target, a);  // the backward side expanded it
    // Nothing left to expand backwards in this round: every state that reaches the goal region
    // has its time within the bound.
    if (open_.empty() && std::isfinite(nodes_[target].g)) return reached(target, a);
    if (spent(budget, a.expansions)) {
      a.outcome = Outcome::BudgetSpent;
      return a;
    }
    switch (forwardStep()) {
      case Step::Answered: return reached(target, a);
      case Step::DeadEnd: a.outcome = Outcome::NoPath; return a;
      case Step::Expanded: ++a.expansions; break;
    }
    if (!open_.empty()) {
      backwardStep();
      ++a.expansions;
    }
  }
}

void BackwardSearch::pathFrom(const LatticeState& s, std::vector<LatticeState>& states,
                              std::vector<std::uint16_t>& primitives) const {
  states.clear();
  primitives.clear();
  const auto it = index_.find(s);
  if (it == index_.end()) return;
  NodeId n = it->second;
  states.push_back(nodes_[n].state);
  primitives.push_back(0);
  while (nodes_[n].next != kNoNode && states.size() <= nodes_.size()) {
    primitives.push_back(nodes_[n].primitive);
    n = nodes_[n].next;
    states.push_back(nodes_[n].state);
  }
}

// Puts the forward side's path (from the asked state to forward node `last`, a settled state,
// `total` seconds to the goal region along it) on the tree: each state's time is the rest of the
// path. They join OPEN, so they are expanded in their turn and their predecessors relaxed.
void BackwardSearch::graft(std::int32_t last, double total) {
  std::vector<LatticeEdge> path;
  for (std::int32_t c = last; fwd_[static_cast<std::size_t>(c)].parent >= 0; c = fwd_[static_cast<std::size_t>(c)].parent) {
    path.push_back(fwd_[static_cast<std::size_t>(c)].in);
  }
  double rest = total;
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    const LatticeEdge& e = *it;
    const NodeId m = nodeFor(e.from);
    const NodeId next = nodeFor(e.to);
    Node& b = nodes_[m];
    if (!settled(b)) {
      if (rest < b.g) {
        b.g = rest;
        b.next = next;
        b.primitive = e.primitive;
        b.step = e.duration;
        if (b.closedIn != round_) open_.push(m, keyOf(b));
      }
      // At epsilon 1 the path is optimal, and so is its every suffix: no state on it can have a
      // lower time than the rest of the path, so its time is settled whichever way it was found.
      if (epsilon_ == 1.0) b.exact = true;
    }
    rest -= e.duration;
  }
}

double BackwardSearch::forwardRest(const LatticeState& x, bool& settledThere) const {
  const auto it = index_.find(x);
  settledThere = it != index_.end() && settled(nodes_[it->second]);
  return settledThere ? nodes_[it->second].g : epsilon_ * space_.heuristicIn(x, h_);
}

void BackwardSearch::startForward(const LatticeState& s) {
  fwd_.clear();
  fwdTerminal_.clear();
  // clear() visits every bucket: after one large call, the small ones after it would pay for it.
  if (fwdIndex_.bucket_count() > 1024) {
    std::unordered_map<LatticeState, NodeId, LatticeStateHash>().swap(fwdIndex_);
  } else {
    fwdIndex_.clear();
  }
  fwdOpen_.clear();
  bool settledThere = false;
  const double r = forwardRest(s, settledThere);
  fwd_.push_back({LatticeEdge{s, s, 0, 0.0}, 0.0, -1});
  fwdTerminal_.push_back(false);
  fwdIndex_.emplace(s, 0);
  if (std::isfinite(r)) fwdOpen_.push(0, {r, r});  // else the goal is walled off in this map
}

// One expansion of the forward side: a search from the asked state inside the hypothesis that
// stops at the first settled state to leave OPEN, with keys g + (settled time, else epsilon times
// the goal heuristic). A state that the backward side settled after it was put on OPEN is keyed
// again with its settled time when it comes up. At epsilon 1 the answer is the least time (every
// path ends in a goal state, which is settled; closed states are reopened when improved, since the
// goal heuristic is admissible but not consistent).
BackwardSearch::Step BackwardSearch::forwardStep() {
  for (;;) {
    if (fwdOpen_.empty()) return Step::DeadEnd;
    const OpenKey key = fwdOpen_.topKey();
    const NodeId x = fwdOpen_.top();
    const double g = fwd_[x].g;
    if (!fwdTerminal_[x]) {
      bool settledThere = false;
      const double r = forwardRest(fwd_[x].in.to, settledThere);
      if (settledThere) {
        fwdTerminal_[x] = true;
        fwdOpen_.update(x, {g + r, 0.0});
        continue;
      }
    }
    fwdOpen_.pop();
    if (fwdTerminal_[x]) {
      graft(static_cast<std::int32_t>(x), key.f);
      return Step::Answered;
    }
    space_.successorsIn(fwd_[x].in.to, h_, edges_);
    for (const LatticeEdge& e : edges_) {
      const double cost = g + e.duration;
      auto [it, inserted] = fwdIndex_.try_emplace(e.to, static_cast<NodeId>(fwd_.size()));
      if (inserted) {
        fwd_.push_back({e, cost, static_cast<std::int32_t>(x)});
        fwdTerminal_.push_back(false);
      } else if (cost < fwd_[it->second].g) {
        fwd_[it->second] = {e, cost, static_cast<std::int32_t>(x)};
      } else {
        continue;
      }
      bool settledThere = false;
      const double r = forwardRest(e.to, settledThere);
      if (!std::isfinite(r)) continue;
      fwdTerminal_[it->second] = settledThere;
      fwdOpen_.push(it->second, {cost + r, settledThere ? 0.0 : r});
    }
    return Step::Expanded;
  }
}

}  // namespace hyposcope::search
