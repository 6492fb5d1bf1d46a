// The key map of docs/shortcuts.md, shared with the web inspector. Keys are named here, not as
// GLFW or ImGui codes, so the table is GL-free and a test holds it to the document.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace hyposcope::viewer {

enum class Key : std::uint8_t {
  Right, Left, Up, Down, PageUp, PageDown, Home, End, Space, Escape, F1, F5, F9,
  Plus, Minus, Question, BracketRight, BracketLeft,  // typed characters (their physical keys differ between layouts)
  N, R, S, E, G, B, F, O, D0, D1, D2, D3,
};

struct KeyChord {
  Key key = Key::Space;
  bool shift = false;
  bool operator==(const KeyChord&) const = default;
};

enum class Action : std::uint8_t {
  NextEvent, PreviousEvent, StepOver, StepOverBack, StepInto, StepOut, PageForward, PageBack, First, Last,
  NextOfKind, PreviousOfKind, NextRevision, PreviousRevision, NextSolution, PreviousSolution,
  NextEvaluation, PreviousEvaluation, NextBreakpoint, PreviousBreakpoint, ToggleNodeBreakpoint,
  PlayPause, Faster, Slower, GoTo, Bookmark, Fit, ShowPanel1, ShowPanel2, ShowPanel3, ShowAllPanels,
  ToggleOverlay, ClearSelection, NextCycle, PreviousCycle, Help,
};

struct Shortcut {
  KeyChord chord;
  Action action;
  std::string_view keys;  // as docs/shortcuts.md writes it: "Shift+→", "F5", "?"
  std::string_view description;
};

// Every shortcut, in the document's order.
[[nodiscard]] const std::vector<Shortcut>& shortcuts();
// The action of a chord; a chord with Shift that has no action of its own is not the unshifted one.
[[nodiscard]] std::optional<Action> actionFor(KeyChord chord);

}  // namespace hyposcope::viewer
