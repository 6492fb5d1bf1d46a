#include "hyposcope/trace/events.hpp"

namespace hyposcope {

std::string_view edgeVerdictName(EdgeVerdict v) {
  switch (v) {
    case EdgeVerdict::Kept: return "kept";
    case EdgeVerdict::NotImproving: return "not_improving";
    case EdgeVerdict::InvalidInMode: return "invalid_in_mode";
    case EdgeVerdict::Kinodynamic: return "kinodynamic";
    case EdgeVerdict::OutsideMap: return "outside_map";
    case EdgeVerdict::TargetInvalid: return "target_invalid";
  }
  return "?";
}

std::string_view finishReasonName(FinishReason r) {
  switch (r) {
    case FinishReason::Optimal: return "optimal";
    case FinishReason::TimeLimit: return "time_limit";
    case FinishReason::Exhausted: return "exhausted";
    case FinishReason::Cancelled: return "cancelled";
    case FinishReason::Invalid: return "invalid";
  }
  return "?";
}

std::string_view goalOutcomeName(GoalOutcome o) {
  switch (o) {
    case GoalOutcome::Accepted: return "accepted";
    case GoalOutcome::Evaluate: return "evaluate";
  }
  return "?";
}

std::optional<EventKind> parseEventKind(std::string_view name) {
  for (std::size_t i = 0; i < kEventKindNames.size(); ++i) {
    if (kEventKindNames[i] == name) return static_cast<EventKind>(i);
  }
  return std::nullopt;
}

}  // namespace hyposcope
