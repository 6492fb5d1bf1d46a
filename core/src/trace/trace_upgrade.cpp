#include "trace/trace_upgrade.hpp"

#include "hyposcope/base/overloaded.hpp"

namespace hyposcope::trace_detail {

// The rules the version 2 replay applied (docs/trace_format.md, "Versioning"): a cost improvement
// follows the kept edge that caused it, in the same context; a multi-hypothesis search accepts a
// popped goal only when it is an evaluated candidate, and sends any other goal to evaluation.
void TraceUpgrader::apply(Event& e) {
  std::visit(Overloaded{
                 [&](const SearchStarted& s) {
                   if (e.context == 0) mode_ = s.mode;
                 },
                 [&](const EdgeGenerated& x) {
                   if (x.verdict == EdgeVerdict::Kept && x.to != kNoNode) lastKept_[e.context] = {x.to, x.primitive};
                 },
                 [&](NodeCostImproved& x) {
                   auto it = lastKept_.find(e.context);
                   if (it != lastKept_.end() && it->second.to == x.node) x.primitive = it->second.primitive;
                 },
                 [&](GoalReached& x) {
                   const auto it = candidates_.find(e.context);
                   const bool candidate = it != candidates_.end() && it->second.count(x.node) > 0;
                   x.outcome = !isMultiHypothesis(mode_) || candidate ? GoalOutcome::Accepted : GoalOutcome::Evaluate;
                 },
                 [&](const GoalEdgeCostUpdated& x) {
                   if (x.candidate != kNoNode) candidates_[e.context].insert(x.candidate);
                 },
                 [](const IterationStarted&) {},
                 [](const NodeExpanded&) {},
                 [](const DivergenceFound&) {},
                 [](const RerouteStarted&) {},
                 [](const RerouteFinished&) {},
                 [](const GraphRevised&) {},
                 [](const SolutionImproved&) {},
                 [](const SearchFinished&) {},
             },
             e.payload);
}

}  // namespace hyposcope::trace_detail
