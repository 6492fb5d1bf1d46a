// ViewerDocument: what each shortcut, button and script command does to the document.
#include <cmath>

#include "document.hpp"

namespace hyposcope::viewer {

bool ViewerDocument::apply(Move move) {
  if (!session_) {
    status = "nothing is open";
    return false;
  }
  const MoveResult r = navigate(*session_, current(), move, chosenKind, &breakpoints);
  status = r.message;
  if (!r.event) return false;
  moveTo(*r.event);
  if (move == Move::Last) state.selection.followLive = true;
  return true;
}

void ViewerDocument::select(NodeId node, ContextId context) {
  state.selection.node = node;
  state.selection.context = context;
}

bool ViewerDocument::selectAt(Point2 world, double maxDistance) {
  if (!session_) return false;
  if (const auto cell = session_->cellAt(world)) state.selection.cell = *cell;
  const TraceState* s = currentState();
  PickOptions o;
  o.maxDistance = maxDistance;
  o.context = s != nullptr ? s->activeContext() : 0;
  auto n = session_->nodeNear(current(), world, o);
  if (!n && o.context != 0) {
    o.context = 0;
    n = session_->nodeNear(current(), world, o);
  }
  if (!n) {
    state.selection.node.reset();
    return false;
  }
  select(*n, o.context);
  return true;
}

void ViewerDocument::clearSelection() {
  state.selection.node.reset();
  state.selection.cell.reset();
  state.selection.hovered.reset();
}

bool ViewerDocument::addBreakpoint(std::string_view text) {
  auto b = parseBreakpoint(text);
  if (!b) {
    inform(Message::Level::Error, "breakpoint: " + b.error().message);
    return false;
  }
  breakpoints.add(*b);
  status = "breakpoint set: " + describe(*b);
  return true;
}

bool ViewerDocument::setBookmark(const std::string& name) {
  if (!session_ || session_->size() == 0) {
    inform(Message::Level::Error, "bookmark: nothing is open");
    return false;
  }
  if (name.empty()) {
    inform(Message::Level::Error, "bookmark: give it a name");
    return false;
  }
  auto r = session_->setBookmark(name, current());
  if (!r) {
    inform(Message::Level::Error, "bookmark '" + name + "' kept in memory only: " + r.error().message);
    return false;
  }
  status = "bookmark '" + name + "' at event " + std::to_string(current());
  return true;
}

void ViewerDocument::perform(Action action) {
  using A = Action;
  auto kindMove = [&](EventKind k, bool forward) {
    const EventKind saved = chosenKind;
    chosenKind = k;
    apply(forward ? Move::NextOfKind : Move::PreviousOfKind);
    chosenKind = saved;
  };
  switch (action) {
    case A::NextEvent: apply(Move::Next); break;
    case A::PreviousEvent: apply(Move::Previous); break;
    case A::StepOver: apply(Move::StepOver); break;
    case A::StepOverBack: apply(Move::StepOverBack); break;
    case A::StepInto: apply(Move::StepInto); break;
    case A::StepOut: apply(Move::StepOut); break;
    case A::PageForward: apply(Move::PageForward); break;
    case A::PageBack: apply(Move::PageBack); break;
    case A::First: apply(Move::First); break;
    case A::Last: apply(Move::Last); break;
    case A::NextOfKind: apply(Move::NextOfKind); break;
    case A::PreviousOfKind: apply(Move::PreviousOfKind); break;
    case A::NextRevision: kindMove(EventKind::GraphRevised, true); break;
    case A::PreviousRevision: kindMove(EventKind::GraphRevised, false); break;
    case A::NextSolution: kindMove(EventKind::SolutionImproved, true); break;
    case A::PreviousSolution: kindMove(EventKind::SolutionImproved, false); break;
    case A::NextEvaluation: kindMove(EventKind::GoalEdgeCostUpdated, true); break;
    case A::PreviousEvaluation: kindMove(EventKind::GoalEdgeCostUpdated, false); break;
    case A::NextBreakpoint: apply(Move::NextBreakpoint); break;
    case A::PreviousBreakpoint: apply(Move::PreviousBreakpoint); break;
    case A::ToggleNodeBreakpoint:
      if (!state.selection.node) {
        status = "select a node first (click it in the map)";
      } else {
        const bool on = breakpoints.toggleNode(*state.selection.node, state.selection.context);
        status = (on ? "breakpoint on node " : "removed the breakpoint on node ") + std::to_string(*state.selection.node);
      }
      break;
    case A::PlayPause:
      playback.toggle();
      if (playback.playing()) state.selection.followLive = false;
      break;
    case A::Faster: playback.faster(); break;
    case A::Slower: playback.slower(); break;
    case A::GoTo: state.windows.goTo = true; break;
    case A::Bookmark: state.windows.bookmark = true; break;
    case A::Fit: camera.forget(); break;
    case A::NextCycle: stepCycle(1); break;
    case A::PreviousCycle: stepCycle(-1); break;
    case A::ShowPanel1: arrangement = {false, 0u}; break;
    case A::ShowPanel2: arrangement = {false, 1u}; break;
    case A::ShowPanel3: arrangement = {false, 2u}; break;
    case A::ShowAllPanels: arrangement = {}; break;
    case A::ToggleOverlay: arrangement = {!arrangement.overlay, std::nullopt}; break;
    case A::ClearSelection: clearSelection(); break;
    case A::Help: state.windows.help = !state.windows.help; break;
  }
}

}  // namespace hyposcope::viewer
