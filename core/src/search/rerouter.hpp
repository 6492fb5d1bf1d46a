// The Rerouter: a sub-search over the same lattice inside one hypothesis, from a state to a
// target state (PEH) or to the goal region (GEH, GEGRH). Weighted A* with the main search's
// current epsilon, edges valid in that hypothesis only, costs in that hypothesis's terrain.
// Each call is its own search context; its expansions are recorded under that context.
#pragma once

#include <chrono>
#include <optional>

#include "emitter.hpp"
#include "hyposcope/search/planner.hpp"
#include "hyposcope/lattice/search_space.hpp"
#include "node.hpp"
#include "trajectory.hpp"

namespace hyposcope::search {

struct RerouteRequest {
  std::size_t hypothesis = 0;
  NodeId fromNode = 0;                     // in the parent context, for the trace
  LatticeState from;
  std::optional<LatticeState> target;      // exact lattice state; nullopt = goal region
  NodeId targetNode = kNoNode;             // in the parent context, for the trace
  double epsilon = 1.0;
  std::int64_t maxExpansions = 0;
  std::chrono::steady_clock::time_point deadline;
  ContextId parentContext = 0;
};

class Rerouter {
 public:
  Rerouter(const SearchSpace& space, const StopCondition& stop, Emitter& emitter)
      : space_(space), stop_(stop), emitter_(emitter) {}

  RerouteResult run(const RerouteRequest& request);

 private:
  const SearchSpace& space_;
  const StopCondition& stop_;
  Emitter& emitter_;
  std::vector<EdgeEval> successors_;  // reused between calls
};

}  // namespace hyposcope::search
