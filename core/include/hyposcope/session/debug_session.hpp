// DebugSession: the one object every front end holds (docs/session.md). It is
// opened from a trace file, from an in-memory trace, or from a problem it plans in a worker
// thread; it owns the trace, its replay and the problem the trace was planned on, and answers the
// state at any step, navigation, bookmarks, the scene of a step and picking.
//
// Threading (docs/session.md): a session is used by one thread at a time, its owner (the viewer's
// UI thread; the server serialises requests on one session with a lock). Only the planner runs on
// a thread of the session's own, and it touches nothing but a hand-over buffer: refresh(), on the
// owner's thread, moves what it produced into the trace and the replay. A TraceState taken from
// the session stays valid (answering for its own step) across refresh(), until the session dies.
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hyposcope/base/result.hpp"
#include "hyposcope/problem/problem.hpp"
#include "hyposcope/scene/figure.hpp"
#include "hyposcope/scene/trace_scene.hpp"
#include "hyposcope/search/planner.hpp"
#include "hyposcope/trace/replay.hpp"
#include "hyposcope/trace/trace.hpp"
#include "hyposcope/trace/trace_sink.hpp"

namespace hyposcope {

struct SessionFileOptions {
  std::optional<std::filesystem::path> problem;  // the problem file, instead of the one the trace names
  bool follow = false;  // the file is still being written: grow with it (refresh() reads new chunks)
  bool findProblem = true;  // false: do not look for the problem (no scenes or picking; opens faster)
};

struct SessionPlanOptions {
  std::optional<std::filesystem::path> traceFile;  // also write the trace there while planning
  std::optional<double> timeLimit;                 // instead of problem.planner.timeLimit (0: none)
  // Also gets every event, on the planning thread, after the trace file (tests hold a plan
  // mid-search with it, so a cancel is sure to find it running).
  std::shared_ptr<TraceSink> observer;
};

enum class SessionSource : std::uint8_t { Memory, File, FollowedFile, Plan };

struct SessionStatus {
  SessionSource source = SessionSource::Memory;
  bool growing = false;    // more events may come (a plan running, a followed file not finished)
  std::uint64_t events = 0;
  std::optional<SolveResult> result;  // a plan's outcome, once it has ended
  std::optional<Error> error;         // what stopped a plan or a follow early
};

// Where picking looks and how far.
struct PickOptions {
  ContextId context = 0;
  double maxDistance = 2.0;  // m from the point
  bool reachedOnly = true;   // skip nodes never expanded nor put on a list
};

// Plans `problem` in each mode, one after the other, each with problem.planner's limits;
// `progress` hears of each mode before it is planned (result null) and after.
[[nodiscard]] std::vector<ModeRun> planModes(const Problem& problem, std::span<const Mode> modes,
                                             const std::function<void(Mode, const SolveResult*)>& progress = {});

class DebugSession {
 public:
  // A trace file (any readable version). The problem is found from the trace's metadata or
  // options.problem; without one the session still answers everything but scenes and picking
  // (problemError() says why).
  [[nodiscard]] static Result<DebugSession> openFile(const std::filesystem::path& trace, SessionFileOptions options = {});
  // An in-memory trace, with the problem it was planned on when known (else from its metadata).
  [[nodiscard]] static DebugSession fromTrace(Trace trace, std::optional<Problem> problem = std::nullopt);
  // Plans `problem` in problem.planner.mode on a worker thread; the trace grows while it runs.
  [[nodiscard]] static Result<DebugSession> plan(Problem problem, SessionPlanOptions options = {});

  DebugSession(DebugSession&&) noexcept;
  DebugSession& operator=(DebugSession&&) noexcept;
  ~DebugSession();  // cancels a running plan and waits for it

  // ---- growth (owner thread)
  // Takes in what the planner or the followed file produced since the last call; returns how
  // many events arrived.
  std::uint64_t refresh();
  [[nodiscard]] SessionStatus status() const;
  // Asks a running plan to stop (it ends with FinishReason::Cancelled); a follow just stops.
  void cancel();
  // Blocks until a plan ends or a followed file is finished (at most `timeout`), refreshing;
  // true when it has.
  bool wait(std::chrono::milliseconds timeout = std::chrono::hours(24));

  // ---- what the session holds
  [[nodiscard]] const Trace& trace() const;
  [[nodiscard]] const Replay& replay() const;
  [[nodiscard]] std::uint64_t size() const;  // events so far
  [[nodiscard]] Mode mode() const;
  [[nodiscard]] std::uint32_t hypothesisCount() const;
  [[nodiscard]] const Problem* problem() const;      // nullptr when it could not be found
  [[nodiscard]] const Error* problemError() const;   // why, when problem() is null
  [[nodiscard]] std::shared_ptr<const SceneSource> sceneSource() const;  // null without a problem

  // ---- state and navigation (owner thread)
  [[nodiscard]] Result<TraceState> stateAt(std::uint64_t k) const;
  [[nodiscard]] std::optional<std::uint64_t> next(EventKind kind, std::uint64_t from) const;      // > from
  [[nodiscard]] std::optional<std::uint64_t> previous(EventKind kind, std::uint64_t from) const;  // < from
  // From a reroute_started: past its reroute_finished; else the next event of the same context.
  [[nodiscard]] std::optional<std::uint64_t> stepOver(std::uint64_t k) const;
  // From a reroute_started: the reroute's first event; else the next event.
  [[nodiscard]] std::optional<std::uint64_t> stepInto(std::uint64_t k) const;
  // Past the reroute_finished of the innermost reroute active at k.
  [[nodiscard]] std::optional<std::uint64_t> stepOut(std::uint64_t k) const;
  [[nodiscard]] std::optional<std::uint64_t> nextTouchingNode(std::uint64_t from, NodeId node, ContextId c = 0) const;
  [[nodiscard]] std::optional<std::uint64_t> previousTouchingNode(std::uint64_t from, NodeId node, ContextId c = 0) const;
  [[nodiscard]] std::optional<std::uint64_t> nextTouchingCell(std::uint64_t from, LatticeCell cell) const;
  [[nodiscard]] std::optional<std::uint64_t> previousTouchingCell(std::uint64_t from, LatticeCell cell) const;

  // ---- bookmarks: named event indices, kept in the trace file when the session came from one
  [[nodiscard]] const std::vector<TraceBookmark>& bookmarks() const;
  [[nodiscard]] std::optional<std::uint64_t> bookmark(std::string_view name) const;
  // Adds or moves a bookmark; a file session appends it to the file (appendTraceBookmark).
  [[nodiscard]] Result<void> setBookmark(const std::string& name, std::uint64_t event);

  // ---- pictures and picking (need the problem)
  // The scene of step k, built incrementally from the one this session built last. The pointer
  // stays valid until the next scene() call. Front ends with several views keep a
  // TraceSceneBuilder each (from sceneSource()).
  [[nodiscard]] Result<const Scene*> scene(std::uint64_t k, const TraceViewOptions& options = {});
  [[nodiscard]] const SceneUpdateStats& sceneStats() const;
  // The node of a context that exists at step k nearest to a world point (within maxDistance),
  // found through a spatial index of node positions.
  [[nodiscard]] std::optional<NodeId> nodeNear(std::uint64_t k, Point2 world, const PickOptions& options = {}) const;
  // The lattice cell a world point falls in.
  [[nodiscard]] std::optional<LatticeCell> cellAt(Point2 world) const;
  // The session's problem planned in each mode (planModes) and drawn as the comparison figure.
  [[nodiscard]] Result<Scene> comparisonFigure(std::span<const Mode> modes, const Palette& palette = Palette::paper(),
                                               const std::function<void(Mode, const SolveResult*)>& progress = {}) const;

  struct Impl;

 private:
  explicit DebugSession(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace hyposcope
