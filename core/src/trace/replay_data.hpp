// The tables a Replay builds from a trace (replay.hpp explains the scheme). Internal to core.
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <unordered_map>
#include <vector>

#include "hyposcope/trace/replay.hpp"

namespace hyposcope {

// One change to one node: the node's whole mutable record after the change.
struct NodeMutation {
  std::uint64_t event = 0;
  double g = std::numeric_limits<double>::infinity();
  double h = std::numeric_limits<double>::quiet_NaN();
  NodeId node = 0;
  NodeId parent = kNoNode;
  std::uint32_t iteration = 0;  // the main search's ARA* iteration when it happened
  std::uint16_t primitive = 0;
  ReplayStatus status = ReplayStatus::New;
  bool expanded = false;
};

struct ContextData {
  ContextId id = 0;
  std::optional<std::uint32_t> hypothesis;
  std::optional<ContextId> parent;
  std::uint64_t begin = 0;  // its first event (RerouteStarted, or 0 for the main search)
  std::uint64_t end = std::numeric_limits<std::uint64_t>::max();  // its RerouteFinished, inclusive
  double epsilon = 1.0;     // key epsilon of a reroute (the main search's when it started)
  // Immutable per node.
  std::vector<LatticeState> states;
  std::vector<std::uint64_t> createdAt;
  std::vector<std::uint8_t> flags;  // kFlagStateKnown | kFlagCandidate
  // Every mutation, in event order.
  std::vector<NodeMutation> mutations;
};
inline constexpr std::uint8_t kFlagStateKnown = 1;
inline constexpr std::uint8_t kFlagCandidate = 2;

struct Keyframe {
  std::uint64_t step = 0;          // state after this event
  std::size_t mutationEnd = 0;     // main-context mutations applied
  std::vector<std::uint32_t> latest;
};

struct HypothesisRecord {
  std::uint64_t event = 0;
  HypothesisState state;
};

inline constexpr std::uint32_t kNoMutation = 0xFFFFFFFFu;  // no mutation recorded for a node

// The status the engine would report: at the start of each ARA* iteration the engine moves
// INCONS into OPEN and empties CLOSED (engine.cpp, Engine::run), which the replay does lazily.
inline ReplayStatus derivedStatus(const NodeMutation& m, std::uint32_t iteration) {
  if (m.iteration < iteration) {
    if (m.status == ReplayStatus::Closed) return ReplayStatus::New;
    if (m.status == ReplayStatus::Incons) return ReplayStatus::Open;
  }
  return m.status;
}

// Which events name each node and each lattice cell, built on the first query that needs it and
// extended on later ones as the trace grows.
struct TouchIndex {
  std::uint64_t indexed = 0;  // events indexed
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> byNode;  // (context, node) -> events
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> byCell;  // (x, y) -> events
};

struct ReplayData {
  const Trace* trace = nullptr;
  ReplayOptions options;
  std::uint64_t applied = 0;  // events of the trace folded into the tables
  Mode mode = Mode::SH;
  std::uint32_t hypotheses = 1;
  double startEpsilon = 1.0;
  std::vector<ContextData> contexts;  // slot 0 = main
  std::unordered_map<ContextId, std::size_t> slotOf;
  std::vector<Keyframe> keyframes;    // main context, by step
  std::vector<std::vector<std::uint64_t>> byKind;  // event indices per kind
  std::vector<IterationSpan> iterations;
  std::vector<std::uint64_t> solutions;            // main-context SolutionImproved
  std::vector<std::vector<HypothesisRecord>> hypothesisHistory;  // per hypothesis
  std::vector<std::string> warnings;
  mutable TouchIndex touches;  // navigation's cache; the session's owner thread only

  // The events folded so far (the trace may already hold more).
  [[nodiscard]] std::span<const Event> events() const { return {trace->events().data(), applied}; }

  [[nodiscard]] const ContextData* contextData(ContextId id) const {
    auto it = slotOf.find(id);
    return it == slotOf.end() ? nullptr : &contexts[it->second];
  }
};

}  // namespace hyposcope
