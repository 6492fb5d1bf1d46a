// What the node and search panels say, as lines of text built from a TraceState: GL-free, so the
// tests read the same words the windows draw (and the scripted mode dumps them).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "hyposcope/session/debug_session.hpp"

namespace hyposcope::viewer {

// A node of context c at the state's step: lattice state, g, h, f, status, parent, and its
// validity in each hypothesis (the edge from its parent, and whether it lies on each
// hypothesis's path). The first line is "node <id>" (with the context when not the main search).
[[nodiscard]] std::vector<std::string> nodeInfoLines(const DebugSession& session, const TraceState& state, NodeId node,
                                                     ContextId c = 0);

// The validity mask of the kept edge from the node's current parent into it, found among the
// events that name it up to the state's step (bit h: valid in hypothesis h); nullopt for the
// start node or when no such edge is within reach.
[[nodiscard]] std::optional<std::uint32_t> parentEdgeMask(const DebugSession& session, const TraceState& state,
                                                          NodeId node, ContextId c = 0);

struct OpenEntry {
  NodeId node = 0;
  double f = 0.0, g = 0.0, h = 0.0;
};

struct HypothesisSummary {
  std::uint32_t hypothesis = 0;
  std::string divergence;  // "valid", "diverges at node 12", "not evaluated"
  std::string reroute;     // "from node 9: ok, 14 s" / "failed" / "-"
  std::string goalEdgeCost;
};

// The search panel's content at one step.
struct SearchSummary {
  std::vector<std::string> contextStack;  // "main search", "reroute 4 in hypothesis 1"
  std::vector<OpenEntry> openTop;          // the innermost context's OPEN, in pop order
  double epsilon = 1.0;
  std::uint32_t iteration = 0;
  std::optional<double> bestCost;
  std::array<std::size_t, kReplayStatusCount> counts{};
  std::vector<HypothesisSummary> hypotheses;
};
[[nodiscard]] SearchSummary summarizeSearch(const DebugSession& session, const TraceState& state, std::size_t openRows = 10);

}  // namespace hyposcope::viewer
