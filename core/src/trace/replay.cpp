// Replay: builds the per-context node tables and keyframes from a trace in one pass, and answers
// stateAt(k) from the nearest keyframe. The rules mirror the engine; docs/trace_format.md,
// "Replay", lists them next to the engine code they follow.
#include <algorithm>
#include <cmath>

#include "hyposcope/base/overloaded.hpp"
#include "hyposcope/world/world_stack.hpp"
#include "replay_data.hpp"

namespace hyposcope {

std::string_view replayStatusName(ReplayStatus s) {
  switch (s) {
    case ReplayStatus::New: return "new";
    case ReplayStatus::Open: return "open";
    case ReplayStatus::Closed: return "closed";
    case ReplayStatus::Incons: return "incons";
    case ReplayStatus::Removed: return "removed";
    case ReplayStatus::Invalid: return "invalid";
  }
  return "?";
}

namespace {

// A damaged trace may name a node far beyond the ones created so far; growing a table by more
// than this for one event is refused (with a warning) rather than allocating without bound.
constexpr std::size_t kMaxNodeJump = 1u << 20;

}  // namespace

// The fold from events to tables. Its state outlives each call of extend(), so a growing trace
// is replayed event by event exactly as a finished one is in one pass.
class ReplayBuilder {
 public:
  explicit ReplayBuilder(ReplayData& d) : d_(d) {
    d_.contexts.emplace_back();
    d_.contexts[0].begin = 0;
    d_.slotOf[0] = 0;
    current_.emplace_back();
    d_.byKind.assign(kEventKindCount, {});
  }

  // Applies the trace's events not applied yet.
  void extend() {
    const auto& events = d_.trace->events();
    const std::uint64_t interval = std::max<std::uint64_t>(1, d_.options.keyframeInterval);
    if (d_.applied >= events.size()) return;
    for (std::uint64_t i = d_.applied; i < events.size(); ++i) {
      const Event& e = events[i];
      d_.byKind[e.payload.index()].push_back(i);
      apply(i, e);
      if ((i + 1) % interval == 0) d_.keyframes.push_back(Keyframe{i, d_.contexts[0].mutations.size(), current_[0]});
    }
    d_.applied = events.size();
    if (!d_.iterations.empty()) {
      std::uint64_t last = events.empty() ? 0 : events.size() - 1;
      // The last main-search event of the final iteration.
      while (last > d_.iterations.back().first && events[last].context != 0) --last;
      d_.iterations.back().last = last;
    }
  }

 private:
  std::size_t slotFor(ContextId id, std::uint64_t event) {
    auto it = d_.slotOf.find(id);
    if (it != d_.slotOf.end()) return it->second;
    warn("event " + std::to_string(event) + " belongs to context " + std::to_string(id) +
         ", which no reroute_started opened");
    return newContext(id, event);
  }

  std::size_t newContext(ContextId id, std::uint64_t event) {
    const std::size_t slot = d_.contexts.size();
    ContextData c;
    c.id = id;
    c.begin = event;
    c.epsilon = eps_;
    d_.contexts.push_back(std::move(c));
    d_.slotOf[id] = slot;
    current_.emplace_back();
    return slot;
  }

  void warn(std::string message) {
    if (d_.warnings.size() < 100) d_.warnings.push_back(std::move(message));
  }

  // Makes node n of context `slot` exist. A node is created by the first event that names it;
  // `state` is its lattice state when that event carries one.
  bool ensureNode(std::size_t slot, NodeId n, std::uint64_t event, const LatticeState* state) {
    if (n == kNoNode) return false;
    ContextData& c = d_.contexts[slot];
    if (n < c.states.size()) {
      // A finished reroute's table was released; a damaged trace may name its nodes again
      // (or reuse its context id), so the table is restored before anyone indexes it.
      auto& cur = current_[slot];
      if (cur.size() < c.states.size()) cur.resize(c.states.size(), kNoMutation);
      return true;
    }
    if (n - c.states.size() > kMaxNodeJump) {
      warn("event " + std::to_string(event) + " names node " + std::to_string(n) + " of context " +
           std::to_string(c.id) + ", far beyond the " + std::to_string(c.states.size()) + " created");
      return false;
    }
    if (n > c.states.size()) {
      warn("event " + std::to_string(event) + " names node " + std::to_string(n) + " of context " +
           std::to_string(c.id) + " before it was created");
    }
    while (c.states.size() <= n) {
      const bool known = state != nullptr && c.states.size() == n;
      c.states.push_back(known ? *state : LatticeState{});
      c.createdAt.push_back(event);
      c.flags.push_back(known ? kFlagStateKnown : 0);
    }
    auto& cur = current_[slot];
    if (cur.size() < c.states.size()) cur.resize(c.states.size(), kNoMutation);
    // The creation itself is a mutation (status New, g infinite), so the node is in the tables.
    NodeMutation m;
    m.event = event;
    m.node = n;
    m.iteration = iteration_;
    cur[n] = static_cast<std::uint32_t>(c.mutations.size());
    c.mutations.push_back(m);
    return true;
  }

  // The node's record for a change made by `event`: a copy of its latest record appended to the
  // log, or that record itself when this event already changed it.
  NodeMutation* mutate(std::size_t slot, NodeId n, std::uint64_t event) {
    if (!ensureNode(slot, n, event, nullptr)) return nullptr;
    ContextData& c = d_.contexts[slot];
    std::uint32_t& latest = current_[slot][n];
    if (latest != kNoMutation && c.mutations[latest].event == event) return &c.mutations[latest];
    NodeMutation m = latest != kNoMutation ? c.mutations[latest] : NodeMutation{};
    m.event = event;
    m.node = n;
    m.iteration = iteration_;
    latest = static_cast<std::uint32_t>(c.mutations.size());
    c.mutations.push_back(m);
    return &c.mutations.back();
  }

  const NodeMutation* latest(std::size_t slot, NodeId n) const {
    const auto& cur = current_[slot];
    if (n >= cur.size() || cur[n] == kNoMutation) return nullptr;
    return &d_.contexts[slot].mutations[cur[n]];
  }

  void recordHypothesis(std::uint32_t h, std::uint64_t event) {
    if (h >= d_.hypothesisHistory.size()) return;
    d_.hypothesisHistory[h].push_back(HypothesisRecord{event, eval_[h]});
  }

  void apply(std::uint64_t i, const Event& e) {
    const std::size_t slot = slotFor(e.context, i);
    std::visit(
        Overloaded{
            [&](const SearchStarted& s) {
              if (e.context == 0) {
                d_.mode = s.mode;
                d_.hypotheses = std::clamp<std::uint32_t>(s.hypotheses, 1, kMaxHypotheses);
                d_.startEpsilon = s.epsilon;
                eps_ = s.epsilon;
                d_.hypothesisHistory.assign(d_.hypotheses, {});
                eval_.assign(d_.hypotheses, HypothesisState{});
                for (std::uint32_t h = 0; h < d_.hypotheses; ++h) eval_[h].hypothesis = h;
              }
              if (!ensureNode(slot, s.startNode, i, &s.start)) return;
              NodeMutation* m = mutate(slot, s.startNode, i);
              m->g = 0.0;
              m->status = ReplayStatus::Open;  // insertOpen(start): no NodeCostImproved for it
            },
            [&](const IterationStarted& it) {
              if (e.context != 0) return;
              iteration_ = it.iteration;
              eps_ = it.epsilon;
              if (!d_.iterations.empty()) {
                std::uint64_t last = i - 1;
                while (last > d_.iterations.back().first && d_.trace->events()[last].context != 0) --last;
                d_.iterations.back().last = last;
              }
              d_.iterations.push_back(IterationSpan{it.iteration, it.epsilon, i, i});
            },
            [&](const NodeExpanded& x) {
              NodeMutation* m = mutate(slot, x.node, i);
              if (!m) return;
              m->status = ReplayStatus::Closed;
              m->g = x.g;
              m->h = x.h;
              m->expanded = true;
            },
            [&](const EdgeGenerated& x) {
              if (x.to != kNoNode) ensureNode(slot, x.to, i, &x.toState);
            },
            [&](const NodeCostImproved& x) {
              NodeMutation* m = mutate(slot, x.node, i);
              if (!m) return;
              m->g = x.g;
              m->h = x.h;
              m->parent = x.parent;
              m->status = x.inOpen ? ReplayStatus::Open : ReplayStatus::Incons;
              m->primitive = x.primitive;
            },
            [&](const GoalReached& x) {
              NodeMutation* m = mutate(slot, x.node, i);
              if (!m) return;
              // Popped: an accepted goal goes straight back on OPEN (acceptSolution); one sent to
              // evaluation stays closed.
              const bool accepted = x.outcome == GoalOutcome::Accepted;
              m->status = accepted ? ReplayStatus::Open : ReplayStatus::Closed;
              if (!accepted && e.context == 0) {
                evaluating_ = true;
                evalTouched_.assign(d_.hypotheses, false);
              }
            },
            [&](const DivergenceFound& x) {
              if (e.context != 0 || x.hypothesis >= eval_.size()) return;
              HypothesisState& s = eval_[x.hypothesis];
              s = HypothesisState{};
              s.hypothesis = x.hypothesis;
              s.evaluated = true;
              s.goalNode = x.goalNode;
              s.divergenceNode = x.divergenceNode;
              s.divergenceEvent = i;
              s.rerouteFrom = x.divergenceNode;
              if (x.hypothesis < evalTouched_.size()) evalTouched_[x.hypothesis] = true;
              recordHypothesis(x.hypothesis, i);
            },
            [&](const RerouteStarted& x) {
              const std::size_t child = d_.slotOf.count(x.rerouteContext) ? d_.slotOf[x.rerouteContext]
                                                                          : newContext(x.rerouteContext, i);
              ContextData& c = d_.contexts[child];
              c.begin = i;
              c.hypothesis = x.hypothesis;
              c.parent = e.context;
              c.epsilon = eps_;
              // The sub-search starts from the parent's node `from` (rerouter.cpp: node 0).
              const ContextData& parent = d_.contexts[slot];
              const bool known = x.from < parent.states.size() && (parent.flags[x.from] & kFlagStateKnown);
              if (known) {
                const LatticeState s = parent.states[x.from];
                ensureNode(child, 0, i, &s);
              } else {
                ensureNode(child, 0, i, nullptr);
              }
              if (NodeMutation* m = mutate(child, 0, i)) {
                m->g = 0.0;
                m->status = ReplayStatus::Open;
              }
              if (evaluating_ && e.context == 0 && x.hypothesis < eval_.size() && x.target == kNoNode) {
                HypothesisState& s = eval_[x.hypothesis];
                s.rerouteStarted = i;
                s.rerouteFinished.reset();
                s.rerouteFrom = x.from;
                s.rerouteSucceeded = false;
                recordHypothesis(x.hypothesis, i);
              }
            },
            [&](const RerouteFinished& x) {
              auto it = d_.slotOf.find(x.rerouteContext);
              if (it == d_.slotOf.end()) {
                warn("event " + std::to_string(i) + " finishes context " + std::to_string(x.rerouteContext) +
                     ", which never started");
                return;
              }
              ContextData& c = d_.contexts[it->second];
              c.end = i;
              current_[it->second].clear();
              current_[it->second].shrink_to_fit();
              if (evaluating_ && e.context == 0 && c.hypothesis && *c.hypothesis < eval_.size()) {
                HypothesisState& s = eval_[*c.hypothesis];
                if (s.rerouteStarted && *s.rerouteStarted == c.begin) {
                  s.rerouteFinished = i;
                  s.rerouteSucceeded = x.success;
                  recordHypothesis(*c.hypothesis, i);
                }
              }
            },
            [&](const GoalEdgeCostUpdated& x) {
              if (x.candidate != kNoNode) {
                const ContextData& c = d_.contexts[slot];
                const bool known = x.goalNode < c.states.size() && (c.flags[x.goalNode] & kFlagStateKnown);
                const LatticeState s = known ? c.states[x.goalNode] : LatticeState{};
                const NodeMutation* goal = latest(slot, x.goalNode);
                const NodeId parent = goal ? goal->parent : kNoNode;
                const std::uint16_t primitive = goal ? goal->primitive : 0;
                if (ensureNode(slot, x.candidate, i, known ? &s : nullptr)) {
                  d_.contexts[slot].flags[x.candidate] |= kFlagCandidate;
                  NodeMutation* m = mutate(slot, x.candidate, i);
                  m->g = x.cost;
                  m->h = 0.0;
                  m->parent = parent;
                  m->primitive = primitive;
                  m->status = ReplayStatus::Open;  // reinserted (GEGRH: GraphRevised follows)
                }
                // The lattice goal node carries the evaluated cost (Engine::evaluateGoal).
                if (NodeMutation* g = mutate(slot, x.goalNode, i)) g->g = x.cost;
              }
              if (e.context == 0 && evaluating_) {
                for (std::uint32_t h = 0; h < eval_.size(); ++h) {
                  HypothesisState& s = eval_[h];
                  if (!evalTouched_[h]) {  // valid in h: no divergence, no reroute
                    s = HypothesisState{};
                    s.hypothesis = h;
                    s.evaluated = true;
                    s.goalNode = x.goalNode;
                  }
                  if (h < x.perHypothesisCost.size()) s.cost = x.perHypothesisCost[h];
                  recordHypothesis(h, i);
                }
                evaluating_ = false;
              }
            },
            [&](const GraphRevised& x) {
              if (NodeMutation* m = mutate(slot, x.goalNode, i)) {
                m->parent = x.newParent;
                m->status = ReplayStatus::Open;
              }
              for (NodeId r : x.removed) {
                if (NodeMutation* m = mutate(slot, r, i)) {
                  m->status = ReplayStatus::Removed;
                  m->g = std::numeric_limits<double>::infinity();  // the parent pointer is kept
                }
              }
              if (NodeMutation* m = mutate(slot, x.divergenceNode, i)) m->status = ReplayStatus::Invalid;
            },
            [&](const SolutionImproved&) {
              if (e.context == 0) d_.solutions.push_back(i);
            },
            [&](const SearchFinished&) {},
        },
        e.payload);
  }

  ReplayData& d_;
  std::vector<std::vector<std::uint32_t>> current_;  // per slot: latest mutation of each node
  std::uint32_t iteration_ = 0;
  double eps_ = 1.0;
  bool evaluating_ = false;
  std::vector<bool> evalTouched_;
  std::vector<HypothesisState> eval_;
};

// ---------------------------------------------------------------------------------------------
// Replay

Replay::Replay(const Trace& trace, ReplayOptions options) : data_(std::make_unique<ReplayData>()) {
  data_->trace = &trace;
  data_->options = options;
  builder_ = std::make_unique<ReplayBuilder>(*data_);
  builder_->extend();
}

std::uint64_t Replay::extend() {
  const std::uint64_t before = data_->applied;
  builder_->extend();
  return data_->applied - before;
}

Replay::~Replay() = default;
Replay::Replay(Replay&&) noexcept = default;
Replay& Replay::operator=(Replay&&) noexcept = default;

const Trace& Replay::trace() const { return *data_->trace; }
std::uint64_t Replay::size() const { return data_->applied; }
const std::vector<IterationSpan>& Replay::iterations() const { return data_->iterations; }
std::size_t Replay::keyframeCount() const { return data_->keyframes.size(); }
const std::vector<std::string>& Replay::warnings() const { return data_->warnings; }

std::size_t Replay::createdNodes(ContextId c) const {
  const ContextData* cd = data_->contextData(c);
  return cd ? cd->states.size() : 0;
}

std::optional<LatticeState> Replay::createdNodeState(NodeId n, ContextId c) const {
  const ContextData* cd = data_->contextData(c);
  if (!cd || n >= cd->states.size() || !(cd->flags[n] & kFlagStateKnown)) return std::nullopt;
  return cd->states[n];
}

std::size_t Replay::memoryBytes() const {
  std::size_t bytes = 0;
  for (const auto& c : data_->contexts) {
    bytes += c.states.capacity() * sizeof(LatticeState) + c.createdAt.capacity() * sizeof(std::uint64_t) +
             c.flags.capacity() + c.mutations.capacity() * sizeof(NodeMutation);
  }
  for (const auto& k : data_->keyframes) bytes += k.latest.capacity() * sizeof(std::uint32_t);
  for (const auto& v : data_->byKind) bytes += v.capacity() * sizeof(std::uint64_t);
  return bytes;
}

std::vector<ContextId> Replay::contextStackAt(std::uint64_t k) const {
  const auto events = data_->events();
  if (k >= events.size()) return {0};
  const Event& e = events[k];
  ContextId inner = e.context;
  if (const auto* s = std::get_if<RerouteStarted>(&e.payload)) inner = s->rerouteContext;
  std::vector<ContextId> stack;
  for (std::size_t guard = 0; guard <= data_->contexts.size(); ++guard) {
    stack.push_back(inner);
    if (inner == 0) break;
    const ContextData* c = data_->contextData(inner);
    if (!c || !c->parent) {
      stack.push_back(0);
      break;
    }
    inner = *c->parent;
  }
  if (stack.back() != 0) stack.push_back(0);
  std::reverse(stack.begin(), stack.end());
  return stack;
}

Result<TraceState> Replay::stateAt(std::uint64_t k) const {
  const auto events = data_->events();
  if (events.empty()) return makeError(ErrorKind::Invalid, "the trace holds no events");
  if (k >= events.size()) {
    return makeError(ErrorKind::Invalid, "step " + std::to_string(k) + " is beyond the trace: its last event is " +
                                             std::to_string(events.size() - 1));
  }
  TraceState s;
  s.data_ = data_.get();
  s.step_ = k;
  s.stack_ = contextStackAt(k);

  // Epsilon and iteration: the last IterationStarted at or before k.
  s.epsilon_ = data_->startEpsilon;
  const auto& its = data_->iterations;
  auto it = std::upper_bound(its.begin(), its.end(), k, [](std::uint64_t v, const IterationSpan& x) { return v < x.first; });
  if (it != its.begin()) {
    s.epsilon_ = std::prev(it)->epsilon;
    s.iteration_ = std::prev(it)->iteration;
  }
  const auto& sols = data_->solutions;
  auto sol = std::upper_bound(sols.begin(), sols.end(), k);
  if (sol != sols.begin()) s.bestSolution_ = *std::prev(sol);

  s.hypotheses_.reserve(data_->hypothesisHistory.size());
  for (std::uint32_t h = 0; h < data_->hypothesisHistory.size(); ++h) {
    const auto& hist = data_->hypothesisHistory[h];
    auto r = std::upper_bound(hist.begin(), hist.end(), k,
                              [](std::uint64_t v, const HypothesisRecord& x) { return v < x.event; });
    HypothesisState hs;
    hs.hypothesis = h;
    if (r != hist.begin()) hs = std::prev(r)->state;
    s.hypotheses_.push_back(hs);
  }

  for (ContextId id : s.stack_) {
    auto slotIt = data_->slotOf.find(id);
    if (slotIt == data_->slotOf.end()) continue;
    const ContextData& c = data_->contexts[slotIt->second];
    TraceState::ContextTable table;
    table.id = id;
    table.slot = slotIt->second;
    std::size_t from = 0;
    if (slotIt->second == 0) {
      const auto& kfs = data_->keyframes;
      auto kf = std::upper_bound(kfs.begin(), kfs.end(), k, [](std::uint64_t v, const Keyframe& x) { return v < x.step; });
      if (kf != kfs.begin()) {
        table.latest = std::prev(kf)->latest;
        from = std::prev(kf)->mutationEnd;
      }
    }
    for (std::size_t m = from; m < c.mutations.size() && c.mutations[m].event <= k; ++m) {
      const NodeMutation& mu = c.mutations[m];
      if (mu.node >= table.latest.size()) table.latest.resize(static_cast<std::size_t>(mu.node) + 1, kNoMutation);
      table.latest[mu.node] = static_cast<std::uint32_t>(m);
    }
    s.tables_.push_back(std::move(table));
  }
  return s;
}

}  // namespace hyposcope
