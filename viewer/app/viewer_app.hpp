// The viewer's windows around one ViewerDocument: each window is one function in its own file
// (window_*.cpp) that draws what the document decides. ViewerApp holds what only drawing needs
// (the renderer, the canvases, text buffers of dialogs) and routes keys to the document.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "document.hpp"
#include "inspect.hpp"
#include "map_canvas.hpp"
#include "param_form.hpp"
#include "hyposcope/render/renderer.hpp"

namespace hyposcope::viewer {

// Where each tiled window goes for a display of the given size (pixels).
struct WindowRect {
  float x = 0, y = 0, w = 0, h = 0;
};
struct TiledLayout {
  WindowRect map, timeline, events, search, node, breakpoints, messages;
};
[[nodiscard]] TiledLayout tiledLayout(float width, float height, float menuBar);

struct MapWindowState {
  MapCanvas canvas;
  Scene shown;                        // the scene as last drawn (regions from the camera)
  std::vector<PanelLayout> layouts;   // its panels' placement in the canvas, in canvas pixels
  float originX = 0, originY = 0;     // the canvas's top-left on the screen
  std::string error;                  // why nothing is drawn
  // Level of detail while the event moves (playing, scrubbing, stepping fast): the coarse scene
  // drawn at `scale` of the window's pixels, the scale adapted to keep a draw near its budget;
  // once the event has stood still for kSettleSeconds the full scene is drawn at full size.
  bool adaptive = true;               // off in scripts: screenshots show the full scene
  double scale = 1.0;
  double drawMs = 0.0;                // the last canvas draw, GL finished
  std::uint64_t lastEvent = ~0ull;
  double lastMove = -1e9;             // ImGui time of the last change of event
  std::string drawnKey;               // what the canvas holds: nothing changed, nothing drawn
};

struct CompareWindowState {
  MapCanvas canvas;
  std::optional<TraceSceneBuilder> builderA, builderB;
  Scene scene;
  std::uint64_t builtFor = ~0ull;
  std::uint64_t drawnFor = ~0ull;  // the scene the canvas holds (drawn again only when it changes)
  std::string error;
};

struct DriveWindowState {
  MapCanvas canvas;
  Scene scene;                              // the playback picture of builtFor
  const DriveSession* of = nullptr;         // the drive it was built from
  std::size_t builtFor = ~std::size_t{0};   // the cycle
  std::size_t drawnFor = ~std::size_t{0};   // the cycle the canvas holds
  std::string error;
};

struct DialogState {
  std::array<char, 64> goTo{};
  std::array<char, 64> bookmark{};
  std::array<char, 128> breakpoint{};
  std::array<char, 1024> path{};
  std::filesystem::path folder;
  int openMode = 4;          // index into kAllModes for problems (GEGRH)
  bool openAsCompare = false;
  int exportWidth = 1600, exportHeight = 900;
  std::array<char, 1024> exportPath{};
  std::string exportResult;
  std::optional<ParamForm> params;
  const Problem* paramsOf = nullptr;
  int compareMode = 1;       // VEH
  std::uint64_t listFollowed = ~0ull;  // the event the event list last scrolled to
  int contextFilter = 0;
  int contextId = 0;
};

class ViewerApp {
 public:
  ViewerApp(ViewerDocument& doc, render::Renderer& renderer);
  // Every window for a display of this size; keys are read unless a text field has them.
  void buildFrame(float displayWidth, float displayHeight);
  // The map view (as the map window shows it) to a PNG or SVG file of the given size.
  [[nodiscard]] Result<void> exportView(const std::filesystem::path& file, int width, int height);
  // What the windows show, for scripts and tests: selection, panels (screen rectangles),
  // node panel lines, search summary, status, messages.
  [[nodiscard]] nlohmann::json dump() const;

  ViewerDocument& doc;
  render::Renderer& renderer;
  MapWindowState map;
  CompareWindowState compare;
  DriveWindowState drive;
  DialogState dialogs;
  std::vector<std::string> nodeLines;    // what the node window drew last
  std::vector<std::string> searchLines;  // what the search window drew last
  SearchSummary search;                   // the search window's content, and the step it is for
  std::pair<const void*, std::uint64_t> searchFor{nullptr, ~0ull};
  bool quitRequested = false;

 private:
  void handleKeys();
};

// One function per window (window_<name>.cpp).
void drawMenuBar(ViewerApp& app);
void drawMapWindow(ViewerApp& app, const WindowRect* tile);
void drawTimelineWindow(ViewerApp& app, const WindowRect* tile);
void drawEventsWindow(ViewerApp& app, const WindowRect* tile);
void drawSearchWindow(ViewerApp& app, const WindowRect* tile);
void drawNodeWindow(ViewerApp& app, const WindowRect* tile);
void drawBreakpointsWindow(ViewerApp& app, const WindowRect* tile);
void drawMessagesWindow(ViewerApp& app, const WindowRect* tile);
void drawCompareWindow(ViewerApp& app);
void drawDriveWindow(ViewerApp& app);
void drawParametersWindow(ViewerApp& app);
void drawExportWindow(ViewerApp& app);
void drawOpenWindow(ViewerApp& app);
void drawHelpWindow(ViewerApp& app);
void drawGoToAndBookmarkPopups(ViewerApp& app);

// Places a window at its tile (every frame while the layout is tiled).
void placeWindow(const WindowRect* tile);

}  // namespace hyposcope::viewer
