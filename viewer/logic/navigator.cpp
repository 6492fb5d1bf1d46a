#include "navigator.hpp"

#include <charconv>

namespace hyposcope::viewer {

bool sameBreakpoint(const Breakpoint& a, const Breakpoint& b) {
  using T = Breakpoint::Type;
  if (a.type != b.type) return false;
  switch (a.type) {
    case T::Kind: return a.kind == b.kind;
    case T::Node: return a.node == b.node && a.context == b.context;
    case T::Cell: return a.cell.x == b.cell.x && a.cell.y == b.cell.y;
    case T::FAbove:
    case T::EpsilonBelow: return a.value == b.value;
    case T::RerouteFailed: return true;
  }
  return false;
}

std::size_t BreakpointList::add(const Breakpoint& b) {
  for (std::size_t i = 0; i < items_.size(); ++i) {
    if (sameBreakpoint(items_[i], b)) return i;
  }
  items_.push_back(b);
  return items_.size() - 1;
}

void BreakpointList::remove(std::size_t i) {
  if (i < items_.size()) items_.erase(items_.begin() + static_cast<std::ptrdiff_t>(i));
}

bool BreakpointList::hasNode(NodeId node, ContextId context) const {
  const Breakpoint want = Breakpoint::onNode(node, context);
  for (const auto& b : items_) {
    if (sameBreakpoint(b, want)) return true;
  }
  return false;
}

bool BreakpointList::toggleNode(NodeId node, ContextId context) {
  const Breakpoint want = Breakpoint::onNode(node, context);
  for (std::size_t i = 0; i < items_.size(); ++i) {
    if (sameBreakpoint(items_[i], want)) {
      remove(i);
      return false;
    }
  }
  items_.push_back(want);
  return true;
}

std::optional<std::uint64_t> stepOverBack(const Trace& trace, std::uint64_t k) {
  if (k == 0 || k >= trace.size()) return std::nullopt;
  const ContextId c = trace.at(k).context;
  const TraceContext* own = trace.context(c);
  std::uint64_t j = k - 1;
  while (true) {
    const ContextId cj = trace.at(j).context;
    if (cj == c) return j;
    // Left the own reroute at its start: its reroute_started is the step back.
    if (own != nullptr && c != 0 && j < own->begin) return own->begin;
    const TraceContext* inner = trace.context(cj);
    // Inside a nested reroute: jump to its reroute_started (an event of its parent context).
    std::uint64_t next = (inner != nullptr && inner->begin < j) ? inner->begin : j;
    if (next == j) {
      if (j == 0) return std::nullopt;
      --j;
    } else {
      j = next;
    }
  }
}

namespace {

MoveResult to(std::optional<std::uint64_t> e, std::string whyNot) {
  MoveResult r;
  r.event = e;
  if (!e) r.message = std::move(whyNot);
  return r;
}

std::string at(std::uint64_t k) { return " event " + std::to_string(k); }

}  // namespace

MoveResult navigate(const DebugSession& session, std::uint64_t from, Move move, EventKind kind,
                    const BreakpointList* breakpoints) {
  const std::uint64_t n = session.size();
  if (n == 0) return to(std::nullopt, "the trace has no events yet");
  if (from >= n) from = n - 1;
  const std::uint64_t last = n - 1;
  switch (move) {
    case Move::Next: return to(from < last ? std::optional(from + 1) : std::nullopt, "at the last event");
    case Move::Previous: return to(from > 0 ? std::optional(from - 1) : std::nullopt, "at the first event");
    case Move::StepOver: return to(session.stepOver(from), "no later event in this context after" + at(from));
    case Move::StepOverBack:
      return to(stepOverBack(session.trace(), from), "no earlier event in this context before" + at(from));
    case Move::StepInto: return to(session.stepInto(from), "at the last event");
    case Move::StepOut: return to(session.stepOut(from), "event " + std::to_string(from) + " is in no reroute");
    case Move::PageForward: return to(from < last ? std::optional(std::min(last, from + kPageEvents)) : std::nullopt, "at the last event");
    case Move::PageBack: return to(from > 0 ? std::optional(from - std::min(from, kPageEvents)) : std::nullopt, "at the first event");
    case Move::First: return to(std::uint64_t{0}, "");
    case Move::Last: return to(last, "");
    case Move::NextOfKind:
      return to(session.next(kind, from), "no " + std::string(eventKindName(kind)) + " after" + at(from));
    case Move::PreviousOfKind:
      return to(session.previous(kind, from), "no " + std::string(eventKindName(kind)) + " before" + at(from));
    case Move::NextBreakpoint:
    case Move::PreviousBreakpoint: {
      const bool forward = move == Move::NextBreakpoint;
      if (breakpoints == nullptr || breakpoints->items().empty()) return to(std::nullopt, "no breakpoint is set");
      const auto hit = findBreakpoint(session, from, breakpoints->items(), forward);
      if (!hit) return to(std::nullopt, std::string("no breakpoint hit ") + (forward ? "after" : "before") + at(from));
      MoveResult r = to(hit->event, "");
      r.breakpoint = hit->breakpoint;
      r.message = "breakpoint " + std::to_string(hit->breakpoint + 1) + " (" +
                  describe(breakpoints->items()[hit->breakpoint]) + ") at" + at(hit->event);
      return r;
    }
  }
  return to(std::nullopt, "unknown move");
}

Result<std::uint64_t> parseEventNumber(std::string_view text, std::uint64_t size) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '#')) text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) {
    return makeError(ErrorKind::Invalid, "'" + std::string(text) + "' is not an event number");
  }
  if (v >= size) {
    return makeError(ErrorKind::Invalid, "event " + std::to_string(v) + " is beyond the trace: it has " +
                                             std::to_string(size) + " events (0 .. " +
                                             std::to_string(size == 0 ? 0 : size - 1) + ")");
  }
  return v;
}

}  // namespace hyposcope::viewer
