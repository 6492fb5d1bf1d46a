// Upgrading the events of format versions 1 and 2 to version 3 on load: those versions did not
// record goal_reached's outcome nor node_cost_improved's primitive, so replay had to infer them.
// The inference lives here, once, and replay is a plain fold over version 3 events.
#pragma once

#include <unordered_map>
#include <unordered_set>

#include "hyposcope/trace/events.hpp"

namespace hyposcope::trace_detail {

// Fed every event of a trace in order (it keeps state across chunks).
class TraceUpgrader {
 public:
  void apply(Event& e);

 private:
  struct Kept {
    NodeId to = kNoNode;
    std::uint16_t primitive = 0;
  };
  Mode mode_ = Mode::SH;
  std::unordered_map<ContextId, Kept> lastKept_;                     // per context
  std::unordered_map<ContextId, std::unordered_set<NodeId>> candidates_;  // per context
};

}  // namespace hyposcope::trace_detail
