#include "hyposcope/session/breakpoints.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

namespace hyposcope {
namespace {

std::string number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

template <class T>
std::optional<T> parseNumber(std::string_view s) {
  T v{};
  const auto* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, v);
  if (r.ec != std::errc() || r.ptr != end) return std::nullopt;
  return v;
}

std::optional<double> parseReal(std::string_view s) {
  try {
    std::size_t used = 0;
    const double v = std::stod(std::string(s), &used);
    if (used != s.size() || !std::isfinite(v)) return std::nullopt;
    return v;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// Epsilon of the main search when event k happened.
double epsilonAt(const Replay& r, std::uint64_t k) {
  double eps = r.iterations().empty() ? 1.0 : r.iterations().front().epsilon;
  for (const auto& it : r.iterations()) {
    if (it.first > k) break;
    eps = it.epsilon;
  }
  return eps;
}

// The next (previous) event of `kind` after (before) `from` for which `accept` holds.
template <class Accept>
std::optional<std::uint64_t> scanKind(const DebugSession& s, EventKind kind, std::uint64_t from, bool forward,
                                      Accept accept) {
  std::optional<std::uint64_t> at = forward ? s.next(kind, from) : s.previous(kind, from);
  while (at && !accept(*at)) at = forward ? s.next(kind, *at) : s.previous(kind, *at);
  return at;
}

std::optional<std::uint64_t> nextHit(const DebugSession& s, const Breakpoint& b, std::uint64_t from, bool forward) {
  using T = Breakpoint::Type;
  switch (b.type) {
    case T::Kind: return forward ? s.next(b.kind, from) : s.previous(b.kind, from);
    case T::Node:
      return forward ? s.nextTouchingNode(from, b.node, b.context) : s.previousTouchingNode(from, b.node, b.context);
    case T::Cell: return forward ? s.nextTouchingCell(from, b.cell) : s.previousTouchingCell(from, b.cell);
    case T::FAbove:
    case T::EpsilonBelow:
    case T::RerouteFailed: {
      const EventKind kind = b.type == T::FAbove         ? EventKind::NodeExpanded
                             : b.type == T::EpsilonBelow ? EventKind::IterationStarted
                                                         : EventKind::RerouteFinished;
      return scanKind(s, kind, from, forward, [&](std::uint64_t k) { return hits(s, b, k); });
    }
  }
  return std::nullopt;
}

}  // namespace

std::string describe(const Breakpoint& b) {
  using T = Breakpoint::Type;
  switch (b.type) {
    case T::Kind: return "kind " + std::string(eventKindName(b.kind));
    case T::Node: return "node " + std::to_string(b.node) + " in context " + std::to_string(b.context);
    case T::Cell: return "cell (" + std::to_string(b.cell.x) + ", " + std::to_string(b.cell.y) + ")";
    case T::FAbove: return "f > " + number(b.value);
    case T::EpsilonBelow: return "epsilon < " + number(b.value);
    case T::RerouteFailed: return "reroute fails";
  }
  return "?";
}

std::string formatBreakpoint(const Breakpoint& b) {
  using T = Breakpoint::Type;
  switch (b.type) {
    case T::Kind: return "kind:" + std::string(eventKindName(b.kind));
    case T::Node: return "node:" + std::to_string(b.node) + (b.context ? "@" + std::to_string(b.context) : "");
    case T::Cell: return "cell:" + std::to_string(b.cell.x) + "," + std::to_string(b.cell.y);
    case T::FAbove: return "f>" + number(b.value);
    case T::EpsilonBelow: return "eps<" + number(b.value);
    case T::RerouteFailed: return "reroute_failed";
  }
  return "?";
}

Result<Breakpoint> parseBreakpoint(std::string_view text) {
  auto bad = [&](const std::string& why) {
    return makeError(ErrorKind::Invalid, "breakpoint '" + std::string(text) + "': " + why +
                                             " (use kind:NAME, node:ID[@CONTEXT], cell:X,Y, f>V, eps<V or reroute_failed)");
  };
  if (text == "reroute_failed") return Breakpoint::rerouteFailed();
  if (text.substr(0, 5) == "kind:") {
    const auto k = parseEventKind(text.substr(5));
    if (!k) return bad("unknown event kind");
    return Breakpoint::onKind(*k);
  }
  if (text.substr(0, 5) == "node:") {
    const std::string_view rest = text.substr(5);
    const std::size_t at = rest.find('@');
    const auto n = parseNumber<NodeId>(rest.substr(0, at));
    const auto c = at == std::string_view::npos ? std::optional<ContextId>(0) : parseNumber<ContextId>(rest.substr(at + 1));
    if (!n || !c) return bad("expected a node id and an optional @context");
    return Breakpoint::onNode(*n, *c);
  }
  if (text.substr(0, 5) == "cell:") {
    const std::string_view rest = text.substr(5);
    const std::size_t comma = rest.find(',');
    if (comma == std::string_view::npos) return bad("expected X,Y");
    const auto x = parseNumber<std::int32_t>(rest.substr(0, comma));
    const auto y = parseNumber<std::int32_t>(rest.substr(comma + 1));
    if (!x || !y) return bad("expected integer lattice coordinates X,Y");
    return Breakpoint::onCell({*x, *y});
  }
  if (text.substr(0, 2) == "f>") {
    const auto v = parseReal(text.substr(2));
    if (!v) return bad("expected a number after f>");
    return Breakpoint::fAbove(*v);
  }
  if (text.substr(0, 4) == "eps<") {
    const auto v = parseReal(text.substr(4));
    if (!v) return bad("expected a number after eps<");
    return Breakpoint::epsilonBelow(*v);
  }
  return bad("not a breakpoint");
}

bool hits(const DebugSession& s, const Breakpoint& b, std::uint64_t k) {
  using T = Breakpoint::Type;
  if (k >= s.size()) return false;
  const Event& e = s.trace().at(k);
  switch (b.type) {
    case T::Kind: return eventKind(e.payload) == b.kind;
    case T::Node:  // the last event naming the node at or before k is k itself
      return s.previousTouchingNode(k + 1, b.node, b.context) == k;
    case T::Cell:
      return s.previousTouchingCell(k + 1, b.cell) == k;
    case T::FAbove: {
      const auto* x = std::get_if<NodeExpanded>(&e.payload);
      return x && e.context == 0 && x->g + epsilonAt(s.replay(), k) * (std::isnan(x->h) ? 0.0 : x->h) > b.value;
    }
    case T::EpsilonBelow: {
      const auto* x = std::get_if<IterationStarted>(&e.payload);
      return x && e.context == 0 && x->epsilon < b.value;
    }
    case T::RerouteFailed: {
      const auto* x = std::get_if<RerouteFinished>(&e.payload);
      return x && !x->success;
    }
  }
  return false;
}

std::optional<BreakpointHit> findBreakpoint(const DebugSession& s, std::uint64_t from,
                                            std::span<const Breakpoint> breakpoints, bool forward) {
  std::optional<BreakpointHit> best;
  for (std::size_t i = 0; i < breakpoints.size(); ++i) {
    if (!breakpoints[i].enabled) continue;
    const auto at = nextHit(s, breakpoints[i], from, forward);
    if (!at) continue;
    if (!best || (forward ? *at < best->event : *at > best->event)) best = BreakpointHit{*at, i};
  }
  return best;
}

}  // namespace hyposcope
