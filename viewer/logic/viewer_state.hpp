// What the viewer shows, as one plain struct: which windows are open and what is selected. The
// windows read and write it; the GL-free classes beside it decide what it becomes.
#pragma once

#include <cstdint>
#include <optional>

#include "hyposcope/scene/scene.hpp"
#include "hyposcope/trace/replay.hpp"

namespace hyposcope::viewer {

struct WindowFlags {
  bool map = true;
  bool timeline = true;
  bool events = true;
  bool search = true;
  bool node = true;
  bool breakpoints = true;
  bool messages = true;
  bool compare = false;
  bool drive = false;
  bool parameters = false;
  bool exportView = false;
  bool openFile = false;
  bool help = false;
  bool goTo = false;
  bool bookmark = false;
  bool autoLayout = true;  // windows tiled to the display each frame (scripts rely on it)
};

// The selection: the current event and what the person pointed at. Linked both ways: the
// timeline, the event list and the map all read `event`, and any of them may move it.
struct Selection {
  std::uint64_t event = 0;
  std::optional<NodeId> node;  // the selected node (of `context`)
  ContextId context = 0;
  std::optional<LatticeCell> cell;  // the cell last clicked in the map (for a cell breakpoint)
  std::optional<NodeId> hovered;    // the node under the cursor
  std::optional<Point2> cursorWorld;
  std::optional<std::size_t> cursorPanel;
  bool followLive = true;  // a growing trace: stay on its last event
};

struct ViewerState {
  WindowFlags windows;
  Selection selection;
};

}  // namespace hyposcope::viewer
