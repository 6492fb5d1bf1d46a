#include "event_list.hpp"

#include <algorithm>
#include <cstdio>

#include "hyposcope/base/overloaded.hpp"

namespace hyposcope::viewer {

bool EventFilter::passesEverything() const {
  return contexts == Contexts::All && std::all_of(kinds.begin(), kinds.end(), [](bool b) { return b; });
}

bool EventFilter::passes(const Event& e) const {
  if (!kinds[e.payload.index()]) return false;
  switch (contexts) {
    case Contexts::All: return true;
    case Contexts::Main: return e.context == 0;
    case Contexts::Reroutes: return e.context != 0;
    case Contexts::One: return e.context == context;
  }
  return true;
}

void EventListModel::setFilter(const EventFilter& filter) {
  if (filter == filter_) return;
  filter_ = filter;
  rows_.clear();
  scanned_ = 0;
  if (trace_ != nullptr) update(*trace_);
}

void EventListModel::update(const Trace& trace) {
  if (&trace != trace_ || trace.size() < scanned_) {
    trace_ = &trace;
    rows_.clear();
    scanned_ = 0;
  }
  total_ = trace.size();
  if (filter_.passesEverything()) {
    scanned_ = total_;
    return;
  }
  const auto& ev = trace.events();
  for (std::uint64_t i = scanned_; i < ev.size(); ++i) {
    if (filter_.passes(ev[i])) rows_.push_back(i);
  }
  scanned_ = ev.size();
}

std::size_t EventListModel::rowCount() const {
  return filter_.passesEverything() ? static_cast<std::size_t>(total_) : rows_.size();
}

std::uint64_t EventListModel::eventAt(std::size_t row) const {
  return filter_.passesEverything() ? row : rows_.at(row);
}

std::optional<std::size_t> EventListModel::rowOf(std::uint64_t k) const {
  if (filter_.passesEverything()) {
    if (total_ == 0) return std::nullopt;
    return static_cast<std::size_t>(std::min(k, total_ - 1));
  }
  const auto it = std::upper_bound(rows_.begin(), rows_.end(), k);
  if (it == rows_.begin()) return std::nullopt;
  return static_cast<std::size_t>(it - rows_.begin() - 1);
}

std::string contextLabel(const Trace& trace, ContextId c) {
  if (c == 0) return "main";
  const TraceContext* ctx = trace.context(c);
  std::string s = "reroute " + std::to_string(c);
  if (ctx != nullptr && ctx->hypothesis) s += " (h" + std::to_string(*ctx->hypothesis) + ")";
  return s;
}

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

std::string node(NodeId n) { return n == kNoNode ? std::string("-") : std::to_string(n); }

}  // namespace

std::string eventFields(const Event& e) {
  return std::visit(
      Overloaded{
          [](const SearchStarted& x) {
            return std::string(modeName(x.mode)) + "  " + std::to_string(x.hypotheses) + " hypotheses  eps " + num(x.epsilon);
          },
          [](const IterationStarted& x) { return "iteration " + std::to_string(x.iteration) + "  eps " + num(x.epsilon); },
          [](const NodeExpanded& x) { return "node " + std::to_string(x.node) + "  g " + num(x.g) + "  h " + num(x.h); },
          [](const EdgeGenerated& x) {
            return node(x.from) + " -> " + node(x.to) + "  " + std::string(edgeVerdictName(x.verdict)) + "  cost " +
                   num(x.cost) + "  mask " + std::to_string(x.validityMask);
          },
          [](const NodeCostImproved& x) {
            return "node " + std::to_string(x.node) + "  parent " + node(x.parent) + "  g " + num(x.g) + "  h " + num(x.h) +
                   (x.inOpen ? "" : "  (incons)");
          },
          [](const GoalReached& x) {
            return "node " + std::to_string(x.node) + "  g " + num(x.g) + "  " + std::string(goalOutcomeName(x.outcome));
          },
          [](const DivergenceFound& x) {
            return "goal " + std::to_string(x.goalNode) + "  h" + std::to_string(x.hypothesis) + "  diverges at " +
                   node(x.divergenceNode);
          },
          [](const RerouteStarted& x) {
            return "context " + std::to_string(x.rerouteContext) + "  h" + std::to_string(x.hypothesis) + "  from " +
                   node(x.from) + "  to " + (x.target == kNoNode ? std::string("goal") : std::to_string(x.target));
          },
          [](const RerouteFinished& x) {
            return "context " + std::to_string(x.rerouteContext) + (x.success ? "  ok" : "  FAILED") + "  cost " +
                   num(x.cost) + "  " + std::to_string(x.expansions) + " expansions";
          },
          [](const GoalEdgeCostUpdated& x) {
            std::string s = "goal " + std::to_string(x.goalNode) + "  cost " + num(x.cost) + "  [";
            for (std::size_t i = 0; i < x.perHypothesisCost.size(); ++i) s += (i ? " " : "") + num(x.perHypothesisCost[i]);
            return s + "]  candidate " + node(x.candidate);
          },
          [](const GraphRevised& x) {
            return "goal " + std::to_string(x.goalNode) + "  divergence " + node(x.divergenceNode) + "  removed " +
                   std::to_string(x.removed.size());
          },
          [](const SolutionImproved& x) {
            return "cost " + num(x.cost) + "  eps " + num(x.epsilon) + "  " + std::to_string(x.path.size()) + " nodes";
          },
          [](const SearchFinished& x) {
            return std::string(finishReasonName(x.reason)) + (x.solved ? "  solved" : "  unsolved") + "  " +
                   std::to_string(x.expansions) + " expansions";
          },
      },
      e.payload);
}

EventRow formatEventRow(const Trace& trace, std::uint64_t k) {
  const Event& e = trace.at(k);
  return {std::to_string(k), std::string(eventKindName(e.payload)), contextLabel(trace, e.context), eventFields(e)};
}

}  // namespace hyposcope::viewer
