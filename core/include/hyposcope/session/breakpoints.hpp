// Breakpoints: where "run to the next breakpoint" stops, forward or back. GL-free, so the viewer,
// the server and the tests share one definition of a hit.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "hyposcope/base/result.hpp"
#include "hyposcope/session/debug_session.hpp"

namespace hyposcope {

struct Breakpoint {
  enum class Type : std::uint8_t {
    Kind,           // any event of `kind`
    Node,           // any event naming `node` of `context`
    Cell,           // any event naming a node at lattice `cell`, or an edge into it
    FAbove,         // a main-search expansion whose f = g + epsilon * h exceeds `value`
    EpsilonBelow,   // an ARA* iteration starting with epsilon below `value`
    RerouteFailed,  // a reroute that finds no way to its target
  };
  Type type = Type::Kind;
  EventKind kind = EventKind::GraphRevised;
  NodeId node = 0;
  ContextId context = 0;
  LatticeCell cell;
  double value = 0.0;
  bool enabled = true;

  [[nodiscard]] static Breakpoint onKind(EventKind k) { return {Type::Kind, k, 0, 0, {}, 0.0}; }
  [[nodiscard]] static Breakpoint onNode(NodeId n, ContextId c = 0) { return {Type::Node, {}, n, c, {}, 0.0}; }
  [[nodiscard]] static Breakpoint onCell(LatticeCell cell) { return {Type::Cell, {}, 0, 0, cell}; }
  [[nodiscard]] static Breakpoint fAbove(double f) { return {Type::FAbove, {}, 0, 0, {}, f}; }
  [[nodiscard]] static Breakpoint epsilonBelow(double e) { return {Type::EpsilonBelow, {}, 0, 0, {}, e}; }
  [[nodiscard]] static Breakpoint rerouteFailed() { return {Type::RerouteFailed, {}, 0, 0, {}, 0.0}; }
};

// "kind graph_revised", "node 412 in context 0", "cell (3, -7)", "f > 25", "epsilon < 1.5",
// "reroute fails".
[[nodiscard]] std::string describe(const Breakpoint& b);
// The text form the server and scripts use: "kind:graph_revised", "node:412", "node:412@3"
// (context 3), "cell:3,-7", "f>25", "eps<1.5", "reroute_failed". Errors name the bad text.
[[nodiscard]] Result<Breakpoint> parseBreakpoint(std::string_view text);
[[nodiscard]] std::string formatBreakpoint(const Breakpoint& b);

// Whether event k hits b.
[[nodiscard]] bool hits(const DebugSession& session, const Breakpoint& b, std::uint64_t k);

struct BreakpointHit {
  std::uint64_t event = 0;
  std::size_t breakpoint = 0;  // index into the list given
};

// The nearest event after `from` (forward) or before it at which an enabled breakpoint hits;
// nullopt when none does. Uses the session's indexes (kinds, nodes, cells), not a scan, except
// for FAbove, which looks at expansions only.
[[nodiscard]] std::optional<BreakpointHit> findBreakpoint(const DebugSession& session, std::uint64_t from,
                                                          std::span<const Breakpoint> breakpoints, bool forward = true);

}  // namespace hyposcope
