// Navigation: every way the viewer moves the current event (keys, buttons, scripts) as one
// GL-free function of the session, the current event and the breakpoints, so the unit tests
// drive exactly what a person does.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hyposcope/session/breakpoints.hpp"
#include "hyposcope/session/debug_session.hpp"

namespace hyposcope::viewer {

enum class Move : std::uint8_t {
  Next, Previous,              // one event
  StepOver, StepOverBack,      // the next / previous event of the same context (a reroute skipped whole)
  StepInto, StepOut,
  PageForward, PageBack,       // kPageEvents events
  First, Last,
  NextOfKind, PreviousOfKind,  // of the kind given
  NextBreakpoint, PreviousBreakpoint,
};
inline constexpr std::uint64_t kPageEvents = 1000;

struct MoveResult {
  std::optional<std::uint64_t> event;  // where to go; nullopt: stay (message says why)
  std::string message;                 // "no graph_revised after event 120", "breakpoint 2 (f > 25)"
  std::optional<std::size_t> breakpoint;  // the breakpoint hit, for NextBreakpoint / PreviousBreakpoint
};

// The breakpoints a person set, in the order set.
class BreakpointList {
 public:
  [[nodiscard]] const std::vector<Breakpoint>& items() const { return items_; }
  [[nodiscard]] std::vector<Breakpoint>& items() { return items_; }
  // Adds b unless an equal one exists; returns its index.
  std::size_t add(const Breakpoint& b);
  void remove(std::size_t i);
  // F9: a breakpoint on the node, removed when there is one already. True when it now exists.
  bool toggleNode(NodeId node, ContextId context);
  [[nodiscard]] bool hasNode(NodeId node, ContextId context) const;
  void clear() { items_.clear(); }

 private:
  std::vector<Breakpoint> items_;
};

[[nodiscard]] bool sameBreakpoint(const Breakpoint& a, const Breakpoint& b);

// Where `move` goes from event `from` (kind: for NextOfKind / PreviousOfKind).
[[nodiscard]] MoveResult navigate(const DebugSession& session, std::uint64_t from, Move move,
                                  EventKind kind = EventKind::GraphRevised, const BreakpointList* breakpoints = nullptr);

// The previous event of the same context as event k: a reroute that lies between is skipped
// whole (to its reroute_started). nullopt at the start of the trace.
[[nodiscard]] std::optional<std::uint64_t> stepOverBack(const Trace& trace, std::uint64_t k);

// "goto 120", "#120" or "120": an event number within [0, size); the error says the range.
[[nodiscard]] Result<std::uint64_t> parseEventNumber(std::string_view text, std::uint64_t size);

}  // namespace hyposcope::viewer
