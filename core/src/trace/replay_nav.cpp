// Replay navigation: next/previous event of a kind, touching a node or a lattice cell (through an
// index of the events that name each node and cell), step over and step out of reroutes.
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

std::uint64_t nodeKey(ContextId c, NodeId n) { return (static_cast<std::uint64_t>(c) << 32) | n; }
std::uint64_t cellKey(std::int32_t x, std::int32_t y) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) << 32) | static_cast<std::uint32_t>(y);
}

void addOnce(std::vector<std::uint32_t>& v, std::uint32_t event) {
  if (v.empty() || v.back() != event) v.push_back(event);
}

// Indexes the events folded since the last call.
const TouchIndex& touchIndex(const ReplayData& d) {
  TouchIndex& t = d.touches;
  const auto events = d.events();
  for (; t.indexed < events.size(); ++t.indexed) {
    const Event& e = events[t.indexed];
    const auto i = static_cast<std::uint32_t>(t.indexed);
    if (const auto* g = std::get_if<EdgeGenerated>(&e.payload)) addOnce(t.byCell[cellKey(g->toState.x, g->toState.y)], i);
    forEachNodeNamed(e, [&](ContextId c, NodeId n) {
      addOnce(t.byNode[nodeKey(c, n)], i);
      const ContextData* cd = d.contextData(c);
      if (!cd || n >= cd->states.size() || !(cd->flags[n] & kFlagStateKnown)) return;
      addOnce(t.byCell[cellKey(cd->states[n].x, cd->states[n].y)], i);
    });
  }
  return t;
}

// The first entry of `v` after `from` (forward) or before it.
std::optional<std::uint64_t> neighbour(const std::vector<std::uint32_t>* v, std::uint64_t from, bool forward) {
  if (!v) return std::nullopt;
  if (forward) {
    auto it = std::upper_bound(v->begin(), v->end(), from);
    return it == v->end() ? std::nullopt : std::optional<std::uint64_t>(*it);
  }
  auto it = std::lower_bound(v->begin(), v->end(), from);
  return it == v->begin() ? std::nullopt : std::optional<std::uint64_t>(*std::prev(it));
}

const std::vector<std::uint32_t>* find(const std::unordered_map<std::uint64_t, std::vector<std::uint32_t>>& m,
                                       std::uint64_t key) {
  auto it = m.find(key);
  return it == m.end() ? nullptr : &it->second;
}

}  // namespace

std::optional<std::uint64_t> Replay::nextOfKind(std::uint64_t from, EventKind kind) const {
  if (kindIndex(kind) >= data_->byKind.size()) return std::nullopt;
  const auto& v = data_->byKind[kindIndex(kind)];
  auto it = std::upper_bound(v.begin(), v.end(), from);
  if (it == v.end()) return std::nullopt;
  return *it;
}

std::optional<std::uint64_t> Replay::previousOfKind(std::uint64_t from, EventKind kind) const {
  if (kindIndex(kind) >= data_->byKind.size()) return std::nullopt;
  const auto& v = data_->byKind[kindIndex(kind)];
  auto it = std::lower_bound(v.begin(), v.end(), from);
  if (it == v.begin()) return std::nullopt;
  return *std::prev(it);
}

std::optional<std::uint64_t> Replay::nextTouchingNode(std::uint64_t from, NodeId node, ContextId c) const {
  return neighbour(find(touchIndex(*data_).byNode, nodeKey(c, node)), from, true);
}

std::optional<std::uint64_t> Replay::previousTouchingNode(std::uint64_t from, NodeId node, ContextId c) const {
  return neighbour(find(touchIndex(*data_).byNode, nodeKey(c, node)), from, false);
}

std::optional<std::uint64_t> Replay::nextTouchingCell(std::uint64_t from, LatticeCell cell) const {
  return neighbour(find(touchIndex(*data_).byCell, cellKey(cell.x, cell.y)), from, true);
}

std::optional<std::uint64_t> Replay::previousTouchingCell(std::uint64_t from, LatticeCell cell) const {
  return neighbour(find(touchIndex(*data_).byCell, cellKey(cell.x, cell.y)), from, false);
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
