// Replay navigation: next/previous event of a kind, touching a node or a lattice cell, step over
// and step out of reroutes.
#include <algorithm>

#include "hyposcope/base/overloaded.hpp"
#include "replay_data.hpp"

namespace hyposcope {

namespace {

// Calls f(context, node) for every node an event names. The context is the one the node lives
// in: a reroute's start node lives in the reroute's context, its `from` in the parent's.
template <class F>
void forEachNodeNamed(const Event& e, F&& f) {
  const ContextId c = e.context;
  std::visit(Overloaded{
                 [&](const SearchStarted& x) { f(c, x.startNode); },
                 [&](const IterationStarted&) {},
                 [&](const NodeExpanded& x) { f(c, x.node); },
                 [&](const EdgeGenerated& x) {
                   f(c, x.from);
                   if (x.to != kNoNode) f(c, x.to);
                 },
                 [&](const NodeCostImproved& x) {
                   f(c, x.node);
                   if (x.parent != kNoNode) f(c, x.parent);
                 },
                 [&](const GoalReached& x) { f(c, x.node); },
                 [&](const DivergenceFound& x) {
                   f(c, x.goalNode);
                   if (x.divergenceNode != kNoNode) f(c, x.divergenceNode);
                 },
                 [&](const RerouteStarted& x) {
                   f(c, x.from);
                   if (x.target != kNoNode) f(c, x.target);
                   f(x.rerouteContext, 0);
                 },
                 [&](const RerouteFinished&) {},
                 [&](const GoalEdgeCostUpdated& x) {
                   f(c, x.goalNode);
                   if (x.candidate != kNoNode) f(c, x.candidate);
                 },
                 [&](const GraphRevised& x) {
                   f(c, x.goalNode);
                   f(c, x.divergenceNode);
                   if (x.newParent != kNoNode) f(c, x.newParent);
                   for (NodeId r : x.removed) f(c, r);
                 },
                 [&](const SolutionImproved&) {},
                 [&](const SearchFinished&) {},
             },
             e.payload);
}

bool touchesNode(const Event& e, ContextId context, NodeId node) {
  bool hit = false;
  forEachNodeNamed(e, [&](ContextId c, NodeId n) { hit = hit || (c == context && n == node); });
  return hit;
}

bool touchesCell(const ReplayData& d, const Event& e, LatticeCell cell) {
  if (const auto* g = std::get_if<EdgeGenerated>(&e.payload)) {
    if (g->toState.x == cell.x && g->toState.y == cell.y) return true;
  }
  bool hit = false;
  forEachNodeNamed(e, [&](ContextId c, NodeId n) {
    if (hit) return;
    const ContextData* cd = d.contextData(c);
    if (!cd || n >= cd->states.size() || !(cd->flags[n] & kFlagStateKnown)) return;
    hit = cd->states[n].x == cell.x && cd->states[n].y == cell.y;
  });
  return hit;
}

}  // namespace

std::optional<std::uint64_t> Replay::nextOfKind(std::uint64_t from, std::size_t kind) const {
  if (kind >= data_->byKind.size()) return std::nullopt;
  const auto& v = data_->byKind[kind];
  auto it = std::upper_bound(v.begin(), v.end(), from);
  if (it == v.end()) return std::nullopt;
  return *it;
}

std::optional<std::uint64_t> Replay::previousOfKind(std::uint64_t from, std::size_t kind) const {
  if (kind >= data_->byKind.size()) return std::nullopt;
  const auto& v = data_->byKind[kind];
  auto it = std::lower_bound(v.begin(), v.end(), from);
  if (it == v.begin()) return std::nullopt;
  return *std::prev(it);
}

std::optional<std::uint64_t> Replay::nextTouchingNode(std::uint64_t from, NodeId node, ContextId c) const {
  const auto& ev = data_->events();
  for (std::uint64_t i = from + 1; i < ev.size(); ++i) {
    if (touchesNode(ev[i], c, node)) return i;
  }
  return std::nullopt;
}

std::optional<std::uint64_t> Replay::previousTouchingNode(std::uint64_t from, NodeId node, ContextId c) const {
  const auto& ev = data_->events();
  for (std::uint64_t i = std::min<std::uint64_t>(from, ev.size()); i-- > 0;) {
    if (touchesNode(ev[i], c, node)) return i;
  }
  return std::nullopt;
}

std::optional<std::uint64_t> Replay::nextTouchingCell(std::uint64_t from, LatticeCell cell) const {
  const auto& ev = data_->events();
  for (std::uint64_t i = from + 1; i < ev.size(); ++i) {
    if (touchesCell(*data_, ev[i], cell)) return i;
  }
  return std::nullopt;
}

std::optional<std::uint64_t> Replay::previousTouchingCell(std::uint64_t from, LatticeCell cell) const {
  const auto& ev = data_->events();
  for (std::uint64_t i = std::min<std::uint64_t>(from, ev.size()); i-- > 0;) {
    if (touchesCell(*data_, ev[i], cell)) return i;
  }
  return std::nullopt;
}

std::optional<std::uint64_t> Replay::stepOver(std::uint64_t k) const {
  const auto& ev = data_->events();
  if (k >= ev.size()) return std::nullopt;
  if (const auto* s = std::get_if<RerouteStarted>(&ev[k].payload)) {
    const ContextData* c = data_->contextData(s->rerouteContext);
    if (c && c->end != std::numeric_limits<std::uint64_t>::max()) {
      return c->end + 1 < ev.size() ? std::optional<std::uint64_t>(c->end + 1) : std::nullopt;
    }
    return std::nullopt;  // the reroute never finished (a trace cut short): nothing after it
  }
  const ContextId own = ev[k].context;
  for (std::uint64_t i = k + 1; i < ev.size(); ++i) {
    if (ev[i].context == own) return i;
  }
  return std::nullopt;
}

std::optional<std::uint64_t> Replay::stepOut(std::uint64_t k) const {
  const auto& ev = data_->events();
  if (k >= ev.size()) return std::nullopt;
  const auto stack = contextStackAt(k);
  if (stack.size() < 2) return std::nullopt;  // in the main search: nothing to step out of
  const ContextData* c = data_->contextData(stack.back());
  if (!c || c->end == std::numeric_limits<std::uint64_t>::max()) return std::nullopt;
  return c->end + 1 < ev.size() ? std::optional<std::uint64_t>(c->end + 1) : std::nullopt;
}

}  // namespace hyposcope
