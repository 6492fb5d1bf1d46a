#include "key_map.hpp"

namespace hyposcope::viewer {

const std::vector<Shortcut>& shortcuts() {
  using A = Action;
  using K = Key;
  static const std::vector<Shortcut> table{
      {{K::Right}, A::NextEvent, "→", "next event"},
      {{K::Left}, A::PreviousEvent, "←", "previous event"},
      {{K::Right, true}, A::StepOver, "Shift+→", "step over: the next event of the same search context"},
      {{K::Left, true}, A::StepOverBack, "Shift+←", "step over back: the previous event of the same context"},
      {{K::Down}, A::StepInto, "↓", "step into (from a reroute_started: the reroute's first event)"},
      {{K::Up}, A::StepOut, "↑", "step out of the reroute the current event is in"},
      {{K::PageDown}, A::PageForward, "PageDown", "1000 events forward"},
      {{K::PageUp}, A::PageBack, "PageUp", "1000 events back"},
      {{K::Home}, A::First, "Home", "first event"},
      {{K::End}, A::Last, "End", "last event"},
      {{K::N}, A::NextOfKind, "N", "next event of the kind chosen in the kind selector"},
      {{K::N, true}, A::PreviousOfKind, "Shift+N", "previous event of the chosen kind"},
      {{K::R}, A::NextRevision, "R", "next graph revision"},
      {{K::R, true}, A::PreviousRevision, "Shift+R", "previous graph revision"},
      {{K::S}, A::NextSolution, "S", "next solution"},
      {{K::S, true}, A::PreviousSolution, "Shift+S", "previous solution"},
      {{K::E}, A::NextEvaluation, "E", "next goal evaluation (goal_edge_cost_updated)"},
      {{K::E, true}, A::PreviousEvaluation, "Shift+E", "previous goal evaluation"},
      {{K::F5}, A::NextBreakpoint, "F5", "run to the next breakpoint hit"},
      {{K::F5, true}, A::PreviousBreakpoint, "Shift+F5", "run back to the previous breakpoint hit"},
      {{K::F9}, A::ToggleNodeBreakpoint, "F9", "toggle a breakpoint on the selected node"},
      {{K::Space}, A::PlayPause, "Space", "play / pause"},
      {{K::Plus}, A::Faster, "+", "play faster"},
      {{K::Minus}, A::Slower, "-", "play slower"},
      {{K::G}, A::GoTo, "G", "go to event number"},
      {{K::B}, A::Bookmark, "B", "bookmark the current event"},
      {{K::F}, A::Fit, "F", "fit the view to the search"},
      {{K::D1}, A::ShowPanel1, "1", "show only panel 1"},
      {{K::D2}, A::ShowPanel2, "2", "show only panel 2"},
      {{K::D3}, A::ShowPanel3, "3", "show only panel 3"},
      {{K::D0}, A::ShowAllPanels, "0", "show every panel"},
      {{K::O}, A::ToggleOverlay, "O", "overlay the hypotheses in one panel / side by side"},
      {{K::Escape}, A::ClearSelection, "Esc", "clear the selection"},
      {{K::BracketRight}, A::NextCycle, "]", "next cycle of a recorded drive"},
      {{K::BracketLeft}, A::PreviousCycle, "[", "previous cycle of a recorded drive"},
      {{K::Question}, A::Help, "?", "help"},
      {{K::F1}, A::Help, "F1", "help"},
  };
  return table;
}

std::optional<Action> actionFor(KeyChord chord) {
  for (const auto& s : shortcuts()) {
    if (s.chord == chord) return s.action;
  }
  return std::nullopt;
}

}  // namespace hyposcope::viewer
