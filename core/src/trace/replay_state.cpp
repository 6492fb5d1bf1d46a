// TraceState: node values, open lists and paths read lazily through the Replay's tables.
#include <algorithm>
#include <cmath>

#include "replay_data.hpp"

namespace hyposcope {

const Event& TraceState::event() const { return data_->events()[step_]; }
Mode TraceState::mode() const { return data_->mode; }
std::uint32_t TraceState::hypothesisCount() const { return data_->hypotheses; }

bool TraceState::hasContext(ContextId c) const { return table(c) != nullptr; }

const TraceState::ContextTable* TraceState::table(ContextId c) const {
  for (const auto& t : tables_) {
    if (t.id == c) return &t;
  }
  return nullptr;
}

std::size_t TraceState::nodeCount(ContextId c) const {
  const ContextTable* t = table(c);
  return t ? t->latest.size() : 0;
}

ReplayNode TraceState::node(NodeId id, ContextId c) const {
  ReplayNode n;
  n.id = id;
  const ContextTable* t = table(c);
  if (!t || id >= t->latest.size()) return n;
  const ContextData& cd = data_->contexts[t->slot];
  if (id < cd.states.size()) {
    n.state = cd.states[id];
    n.stateKnown = (cd.flags[id] & kFlagStateKnown) != 0;
    n.candidate = (cd.flags[id] & kFlagCandidate) != 0;
    n.createdAt = cd.createdAt[id];
  }
  if (t->latest[id] == kNoMutation) return n;
  const NodeMutation& m = cd.mutations[t->latest[id]];
  n.status = t->slot == 0 ? derivedStatus(m, iteration_) : m.status;
  n.g = m.g;
  n.h = m.h;
  n.parent = m.parent;
  n.primitive = m.primitive;
  n.expanded = m.expanded;
  const double eps = t->slot == 0 ? epsilon_ : cd.epsilon;
  n.f = m.g + eps * m.h;
  return n;
}

std::array<std::size_t, kReplayStatusCount> TraceState::statusCounts(ContextId c) const {
  std::array<std::size_t, kReplayStatusCount> counts{};
  const ContextTable* t = table(c);
  if (!t) return counts;
  const ContextData& cd = data_->contexts[t->slot];
  for (std::uint32_t m : t->latest) {
    if (m == kNoMutation) {
      ++counts[0];
      continue;
    }
    const NodeMutation& mu = cd.mutations[m];
    ++counts[static_cast<std::size_t>(t->slot == 0 ? derivedStatus(mu, iteration_) : mu.status)];
  }
  return counts;
}

std::vector<NodeId> TraceState::openList(ContextId c, std::size_t limit) const {
  const ContextTable* t = table(c);
  if (!t) return {};
  const ContextData& cd = data_->contexts[t->slot];
  const double eps = t->slot == 0 ? epsilon_ : cd.epsilon;
  struct Entry {
    double f, h;
    NodeId id;
  };
  std::vector<Entry> open;
  for (NodeId id = 0; id < t->latest.size(); ++id) {
    const std::uint32_t mi = t->latest[id];
    if (mi == kNoMutation) continue;
    const NodeMutation& m = cd.mutations[mi];
    const ReplayStatus st = t->slot == 0 ? derivedStatus(m, iteration_) : m.status;
    if (st != ReplayStatus::Open) continue;
    const double h = std::isnan(m.h) ? 0.0 : m.h;
    open.push_back({m.g + eps * h, h, id});
  }
  auto less = [](const Entry& a, const Entry& b) {
    if (a.f != b.f) return a.f < b.f;
    if (a.h != b.h) return a.h < b.h;
    return a.id < b.id;
  };
  if (limit > 0 && limit < open.size()) {
    std::partial_sort(open.begin(), open.begin() + static_cast<std::ptrdiff_t>(limit), open.end(), less);
    open.resize(limit);
  } else {
    std::sort(open.begin(), open.end(), less);
  }
  std::vector<NodeId> out;
  out.reserve(open.size());
  for (const Entry& e : open) out.push_back(e.id);
  return out;
}

std::vector<NodeId> TraceState::pathTo(NodeId n, ContextId c) const {
  std::vector<NodeId> path;
  const std::size_t count = nodeCount(c);
  for (NodeId cur = n; cur != kNoNode && cur < count; cur = node(cur, c).parent) {
    path.push_back(cur);
    if (path.size() > count) break;  // a cycle: only in a damaged trace
  }
  std::reverse(path.begin(), path.end());
  return path;
}

HypothesisState TraceState::hypothesisAt(std::uint32_t h, std::uint64_t event) const {
  HypothesisState hs;
  hs.hypothesis = h;
  if (h >= data_->hypothesisHistory.size()) return hs;
  const auto& hist = data_->hypothesisHistory[h];
  const std::uint64_t k = std::min(event, step_);
  auto r = std::upper_bound(hist.begin(), hist.end(), k, [](std::uint64_t v, const HypothesisRecord& x) { return v < x.event; });
  if (r != hist.begin()) hs = std::prev(r)->state;
  return hs;
}

std::optional<HypothesisPath> TraceState::hypothesisPath(std::uint32_t h) const {
  if (h >= hypotheses_.size()) return std::nullopt;
  return hypothesisPath(hypotheses_[h]);
}

std::optional<HypothesisPath> TraceState::hypothesisPath(const HypothesisState& hs) const {
  if (!hs.evaluated) return std::nullopt;
  HypothesisPath p;
  p.hypothesis = hs.hypothesis;
  const Event* finished = hs.rerouteFinished ? eventAt(*hs.rerouteFinished) : nullptr;
  const auto* rf = finished ? std::get_if<RerouteFinished>(&finished->payload) : nullptr;
  if (rf && hs.rerouteSucceeded && hs.rerouteFrom != kNoNode) {
    p.prefix = pathTo(hs.rerouteFrom);
    p.reroute = rf->trajectory;
    p.rerouted = true;
    return p;
  }
  p.failed = hs.rerouteFinished.has_value() && !hs.rerouteSucceeded;
  if (hs.goalNode != kNoNode) p.prefix = pathTo(hs.goalNode);
  return p;
}

void TraceState::nodesChangedBetween(std::uint64_t other, ContextId c, std::vector<NodeId>& out) const {
  const ContextTable* t = table(c);
  if (!t) return;
  const ContextData& cd = data_->contexts[t->slot];
  const std::uint64_t lo = std::min(step_, other), hi = std::max(step_, other);
  // Mutations are logged in event order: those of events lo+1 .. hi form one run.
  auto first = std::upper_bound(cd.mutations.begin(), cd.mutations.end(), lo,
                                [](std::uint64_t v, const NodeMutation& m) { return v < m.event; });
  for (auto it = first; it != cd.mutations.end() && it->event <= hi; ++it) out.push_back(it->node);
}

const Event* TraceState::eventAt(std::uint64_t i) const {
  const auto& ev = data_->events();
  return i < ev.size() ? &ev[i] : nullptr;
}

const SolutionImproved* TraceState::bestSolution() const {
  if (!bestSolution_) return nullptr;
  return std::get_if<SolutionImproved>(&data_->events()[*bestSolution_].payload);
}

}  // namespace hyposcope
