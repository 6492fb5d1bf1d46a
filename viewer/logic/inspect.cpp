#include "inspect.hpp"

#include <algorithm>
#include <cstdio>

#include "event_list.hpp"

namespace hyposcope::viewer {
namespace {

std::string num(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

bool onPrefix(const HypothesisPath& p, NodeId n) { return std::find(p.prefix.begin(), p.prefix.end(), n) != p.prefix.end(); }

}  // namespace

std::optional<std::uint32_t> parentEdgeMask(const DebugSession& session, const TraceState& state, NodeId node,
                                            ContextId c) {
  if (node >= state.nodeCount(c)) return std::nullopt;
  const ReplayNode n = state.node(node, c);
  if (n.parent == kNoNode) return std::nullopt;
  // Walk back through the events naming the node (a cost improvement follows its edge).
  std::uint64_t from = state.step() + 1;
  for (int i = 0; i < 256; ++i) {
    const auto k = session.previousTouchingNode(from, node, c);
    if (!k) break;
    const auto* e = std::get_if<EdgeGenerated>(&session.trace().at(*k).payload);
    if (e != nullptr && e->to == node && e->from == n.parent && e->verdict == EdgeVerdict::Kept) return e->validityMask;
    from = *k;
  }
  return std::nullopt;
}

std::vector<std::string> nodeInfoLines(const DebugSession& session, const TraceState& state, NodeId node, ContextId c) {
  std::vector<std::string> out;
  std::string head = "node " + std::to_string(node);
  if (c != 0) head += " of " + contextLabel(session.trace(), c);
  out.push_back(head);
  if (!state.hasContext(c) || node >= state.nodeCount(c)) {
    out.push_back("does not exist at event " + std::to_string(state.step()));
    return out;
  }
  const ReplayNode n = state.node(node, c);
  if (n.stateKnown) {
    out.push_back("lattice x " + std::to_string(n.state.x) + "  y " + std::to_string(n.state.y) + "  heading " +
                  std::to_string(n.state.heading) + "  speed " + std::to_string(n.state.speed));
  } else {
    out.push_back("lattice state unknown (damaged trace)");
  }
  out.push_back("g " + num(n.g) + "  h " + num(n.h) + "  f " + num(n.f));
  out.push_back("status " + std::string(replayStatusName(n.status)) + (n.expanded ? "  (expanded)" : "") +
                (n.candidate ? "  candidate" : ""));
  out.push_back("parent " + (n.parent == kNoNode ? std::string("none (start)") : std::to_string(n.parent)) +
                "  created at event " + std::to_string(n.createdAt));
  const auto mask = parentEdgeMask(session, state, node, c);
  const std::uint32_t hyps = std::max<std::uint32_t>(1, session.hypothesisCount());
  for (std::uint32_t h = 0; h < hyps; ++h) {
    std::string line = "h" + std::to_string(h) + ": edge ";
    line += mask ? (((*mask >> h) & 1u) ? "valid" : "BLOCKED") : "-";
    if (c == 0) {
      if (const auto p = state.hypothesisPath(h)) line += onPrefix(*p, node) ? "  on its path" : "";
    }
    out.push_back(line);
  }
  return out;
}

SearchSummary summarizeSearch(const DebugSession& session, const TraceState& state, std::size_t openRows) {
  SearchSummary s;
  for (ContextId c : state.contextStack()) {
    if (c == 0) {
      s.contextStack.emplace_back("main search");
      continue;
    }
    const TraceContext* ctx = session.trace().context(c);
    s.contextStack.push_back("reroute " + std::to_string(c) +
                             (ctx && ctx->hypothesis ? " in hypothesis " + std::to_string(*ctx->hypothesis) : ""));
  }
  const ContextId active = state.activeContext();
  for (NodeId id : state.openList(active, openRows)) {
    const ReplayNode n = state.node(id, active);
    s.openTop.push_back({id, n.f, n.g, n.h});
  }
  s.epsilon = state.epsilon();
  s.iteration = state.iteration();
  if (const auto* b = state.bestSolution()) s.bestCost = b->cost;
  s.counts = state.statusCounts(0);
  for (const HypothesisState& h : state.hypotheses()) {
    HypothesisSummary row;
    row.hypothesis = h.hypothesis;
    if (!h.evaluated) {
      row.divergence = "not evaluated";
      row.reroute = "-";
      row.goalEdgeCost = "-";
    } else {
      row.divergence = h.divergenceNode == kNoNode ? "valid" : "diverges at node " + std::to_string(h.divergenceNode);
      if (h.rerouteStarted) {
        row.reroute = "from node " + (h.rerouteFrom == kNoNode ? std::string("?") : std::to_string(h.rerouteFrom)) +
                      (h.rerouteFinished ? (h.rerouteSucceeded ? ": ok" : ": FAILED") : ": running");
      } else {
        row.reroute = "-";
      }
      row.goalEdgeCost = h.cost ? num(*h.cost) : "-";
    }
    s.hypotheses.push_back(row);
  }
  return s;
}

}  // namespace hyposcope::viewer
