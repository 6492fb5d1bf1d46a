// The viewer's document: the sessions it holds (the trace being debugged and the one compared
// with it), the selection, breakpoints, playback, markers, the event list and the map view's
// settings, and the messages the windows show. Every decision about what is shown is made here,
// GL-free; the windows draw it and call its functions. Bad input never throws out of here: it
// becomes a message, and the session that was open stays open.
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "event_list.hpp"
#include "key_map.hpp"
#include "map_view.hpp"
#include "navigator.hpp"
#include "playback.hpp"
#include "recent_files.hpp"
#include "hyposcope/session/drive_session.hpp"
#include "timeline_markers.hpp"
#include "viewer_state.hpp"

namespace hyposcope::viewer {

struct Message {
  enum class Level : std::uint8_t { Info, Warning, Error };
  Level level = Level::Info;
  std::string text;
};

enum class FileKind : std::uint8_t { Trace, Problem, Drive };
// A trace by its magic bytes, a recorded drive by its drive.json (the file or its folder), a
// problem by its JSON; the error says what the file is not.
[[nodiscard]] Result<FileKind> detectFileKind(const std::filesystem::path& path);

class ViewerDocument {
 public:
  explicit ViewerDocument(std::filesystem::path recentStore = RecentFiles::defaultStore());
  ~ViewerDocument();

  // ---- opening (each failure is a message; the open session stays)
  // A trace or a problem file (planned in `mode`, else the problem's own).
  bool open(const std::filesystem::path& path, std::optional<Mode> mode = std::nullopt,
            std::optional<std::filesystem::path> problemFile = std::nullopt);
  bool openTrace(const std::filesystem::path& path, std::optional<std::filesystem::path> problemFile = std::nullopt);
  bool planProblemFile(const std::filesystem::path& path, std::optional<Mode> mode);
  bool plan(Problem problem, std::optional<Mode> mode, std::string label);
  bool replan(std::optional<Mode> mode);  // the open problem again
  // The second trace: a file of the same problem, or the open problem planned in another mode.
  bool openCompareTrace(const std::filesystem::path& path);
  bool planCompare(Mode mode);
  void closeCompare();
  // A recorded drive (drive.json or its folder): its cycles' searches, cycle 0 opened.
  bool openDrive(const std::filesystem::path& path);
  // Cycle i's search, at the same event (clamped); false (and a message) when it cannot open.
  bool selectCycle(std::size_t i);
  void stepCycle(int by);  // the next (1) or previous (-1) cycle
  void toggleDrivePlaying();

  // ---- every frame
  // Takes in what the sessions produced, follows a live trace, plays `seconds` of playback.
  void tick(double seconds);

  // ---- moving and acting
  void moveTo(std::uint64_t event);
  bool apply(Move move);  // false (and a status line) when there is nowhere to go
  void perform(Action action);
  void select(NodeId node, ContextId context);
  // Selects the node of the active context nearest `world` in a panel; false when none is near.
  bool selectAt(Point2 world, double maxDistance = 2.0);
  void clearSelection();
  bool addBreakpoint(std::string_view text);  // the text form of breakpoints.hpp
  bool setBookmark(const std::string& name);

  // ---- what is shown
  [[nodiscard]] DebugSession* session() { return session_.get(); }
  [[nodiscard]] const DebugSession* session() const { return session_.get(); }
  [[nodiscard]] DebugSession* compareSession() { return compare_.get(); }
  [[nodiscard]] DriveSession* drive() { return drive_.get(); }
  [[nodiscard]] std::optional<std::size_t> cycle() const { return cycle_; }
  [[nodiscard]] const Problem* problem() const;  // the session's, or the one being planned
  [[nodiscard]] std::uint64_t current() const { return state.selection.event; }
  // The state at the current event (cached until it moves); nullptr without events.
  [[nodiscard]] const TraceState* currentState();
  // The scene at the current event with the map view's panels and layers; an error says why not.
  // `coarse`: primitives sampled every kCoarseSampleSpacing m (a few times fewer segments), from
  // a builder of its own so both stay incremental; the map view draws it while the event moves.
  [[nodiscard]] Result<const Scene*> currentScene(bool coarse = false);
  // Changes whenever currentScene() built something new (either builder).
  [[nodiscard]] std::uint64_t sceneVersion() const { return sceneVersion_; }
  static constexpr double kCoarseSampleSpacing = 1.6;
  [[nodiscard]] TraceViewOptions viewOptions() const;
  [[nodiscard]] const std::optional<Result<TraceDiff>>& diff() const { return diff_; }
  [[nodiscard]] std::string title() const;
  [[nodiscard]] const std::string& sourceLabel() const { return sourceLabel_; }

  void inform(Message::Level level, std::string text);
  [[nodiscard]] const std::vector<Message>& messages() const { return messages_; }
  void clearMessages() { messages_.clear(); }

  ViewerState state;
  BreakpointList breakpoints;
  PlaybackClock playback;
  TimelineMarkers markers;
  EventListModel events;
  EventKind chosenKind = EventKind::GraphRevised;  // the kind selector's (N / Shift+N)
  PanelArrangement arrangement;
  LayerVisibility layers;
  MapCamera camera;
  RecentFiles recent;
  std::string status;  // the last navigation's word ("no graph_revised after event 120")
  bool drivePlaying = false;  // cycles advance one per cycle period (tick)

 private:
  // keepView: the camera stays (a change of cycle shows the same ground).
  void adopt(DebugSession session, std::string label, std::optional<Problem> planned, bool keepView = false);
  void tickDrive(double seconds);
  void leaveDrive();
  [[nodiscard]] std::string cycleLabel(std::size_t i) const;
  void reportPlanEnd(const DebugSession& s, const std::string& label);

  std::unique_ptr<DebugSession> session_;
  std::unique_ptr<DebugSession> compare_;
  std::unique_ptr<DriveSession> drive_;  // a recorded drive, when one is open
  std::optional<std::size_t> cycle_;     // its cycle the session shows
  double driveClock_ = 0.0;
  std::optional<Problem> planned_;  // the problem of a plan (a file session finds its own)
  std::string sourceLabel_;
  std::string compareLabel_;
  bool reportedEnd_ = true;
  bool reportedCompareEnd_ = true;
  std::optional<Result<TraceDiff>> diff_;
  std::optional<TraceState> state_;
  std::vector<Message> messages_;
  // The scene built last and what it was built for: the map view asks every frame, the session
  // builds only when the step or the options change.
  struct SceneKey {
    std::uint64_t event = 0;
    std::vector<std::string> hidden;
    std::vector<ScenePanelSpec> panels;
    bool operator==(const SceneKey&) const = default;
  };
  std::array<std::optional<SceneKey>, 2> sceneKey_;  // fine, coarse
  std::array<const Scene*, 2> scene_{nullptr, nullptr};
  std::optional<TraceSceneBuilder> coarseBuilder_;
  std::uint64_t sceneVersion_ = 0;
};

}  // namespace hyposcope::viewer
