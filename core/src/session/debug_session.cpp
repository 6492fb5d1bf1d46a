// DebugSession: opening, growth, navigation, bookmarks, scenes and picking (debug_session.hpp).
#include "hyposcope/session/debug_session.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <mutex>
#include <thread>

#include "hyposcope/session/trace_problem.hpp"
#include "hyposcope/trace/live_sink.hpp"
#include "hyposcope/trace/trace_file.hpp"
#include "hyposcope/trace/trace_follower.hpp"
#include "hyposcope/trace/trace_metadata.hpp"
#include "session/node_locator.hpp"

namespace hyposcope {

// The planner's side of a live session: a thread, its hand-over buffer and its result.
struct PlanRun {
  std::atomic<bool> cancel{false};
  LiveTraceBuffer buffer;
  std::unique_ptr<TraceFileSink> file;
  std::shared_ptr<TraceSink> observer;
  std::unique_ptr<TeeSink> fileAndObserver;
  std::unique_ptr<TeeSink> tee;
  std::mutex mutex;
  std::optional<SolveResult> result;  // under mutex
  std::thread thread;
};

struct DebugSession::Impl {
  SessionSource source = SessionSource::Memory;
  std::unique_ptr<Trace> trace;  // heap: the replay points at it
  std::unique_ptr<Replay> replay;
  std::optional<Problem> problem;
  std::optional<Error> problemError;
  std::shared_ptr<const SceneSource> sceneSource;
  std::optional<TraceSceneBuilder> builder;
  std::optional<std::filesystem::path> file;  // where bookmarks are saved
  std::optional<TraceFollower> follower;
  std::unique_ptr<PlanRun> plan;
  std::optional<SolveResult> result;
  std::optional<Error> error;
  bool growing = false;
  std::vector<Event> incoming;
  mutable std::map<ContextId, session_detail::NodeLocator> locators;

  void adopt(Trace t) {
    trace = std::make_unique<Trace>(std::move(t));
    replay = std::make_unique<Replay>(*trace);
  }
  void setProblem(Result<Problem> p) {
    if (!p) {
      problemError = p.error();
      return;
    }
    auto s = SceneSource::fromProblem(*p);
    if (!s) {
      problemError = s.error();
      return;
    }
    problem = std::move(*p);
    sceneSource = std::make_shared<const SceneSource>(std::move(*s));
    builder.emplace(sceneSource);
  }
  void append(std::vector<Event>& events) {
    if (events.empty()) return;
    trace->append(events);
    replay->extend();
    events.clear();
  }
  void finishPlan() {
    if (!plan) return;
    if (plan->thread.joinable()) plan->thread.join();
    const std::lock_guard lock(plan->mutex);
    result = plan->result;
    if (plan->file) {
      if (auto r = plan->file->close(); !r) error = r.error();
    }
  }
};

DebugSession::DebugSession(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
DebugSession::DebugSession(DebugSession&&) noexcept = default;
DebugSession& DebugSession::operator=(DebugSession&&) noexcept = default;

DebugSession::~DebugSession() {
  if (impl_ && impl_->plan) {
    impl_->plan->cancel = true;
    if (impl_->plan->thread.joinable()) impl_->plan->thread.join();
  }
}

Result<DebugSession> DebugSession::openFile(const std::filesystem::path& path, SessionFileOptions options) {
  auto impl = std::make_unique<Impl>();
  impl->file = path;
  if (options.follow) {
    auto f = TraceFollower::open(path);
    if (!f) return f.error();
    impl->source = SessionSource::FollowedFile;
    impl->follower.emplace(std::move(*f));
    impl->adopt(Trace::fromEvents(impl->follower->metadata(), {}));
    impl->trace->origin().source = path.string();
    impl->growing = true;
    DebugSession s(std::move(impl));
    s.refresh();  // the chunks already there, and the problem once the metadata is
    return s;
  }
  auto trace = Trace::load(path);
  if (!trace) return trace.error();
  impl->source = SessionSource::File;
  if (options.findProblem) {
    impl->setProblem(problemForTrace(trace->metadata(), path.string(), options.problem));
  } else {
    impl->problemError = makeError(ErrorKind::Invalid, "the session was opened without its problem");
  }
  impl->adopt(std::move(*trace));
  return DebugSession(std::move(impl));
}

DebugSession DebugSession::fromTrace(Trace trace, std::optional<Problem> problem) {
  auto impl = std::make_unique<Impl>();
  impl->setProblem(problem ? Result<Problem>(std::move(*problem))
                           : problemForTrace(trace.metadata(), trace.origin().source));
  impl->adopt(std::move(trace));
  return DebugSession(std::move(impl));
}

Result<DebugSession> DebugSession::plan(Problem problem, SessionPlanOptions options) {
  if (options.timeLimit) problem.planner.timeLimit = *options.timeLimit;
  auto impl = std::make_unique<Impl>();
  impl->source = SessionSource::Plan;
  auto run = std::make_unique<PlanRun>();
  const nlohmann::json metadata = traceMetadata(problem);
  if (options.traceFile) {
    auto sink = TraceFileSink::create(*options.traceFile, metadata);
    if (!sink) return sink.error();
    run->file = std::move(*sink);
    impl->file = options.traceFile;
  }
  TraceSink* stored = run->file.get();
  if (options.observer) {
    run->observer = std::move(options.observer);
    run->fileAndObserver = std::make_unique<TeeSink>(run->file.get(), run->observer.get());
    stored = run->fileAndObserver.get();
  }
  run->tee = std::make_unique<TeeSink>(&run->buffer, stored);
  impl->adopt(Trace::fromEvents(metadata, {}));
  impl->setProblem(problem);
  impl->growing = true;
  PlanRun* r = run.get();
  run->thread = std::thread([r, problem = std::move(problem)]() {
    StopCondition stop = StopCondition::after(problem.planner.timeLimit);
    stop.cancel = &r->cancel;
    SolveResult result = makePlanner(problem.planner.mode)->solve(problem, stop, r->tee.get());
    const std::lock_guard lock(r->mutex);
    r->result = std::move(result);
  });
  impl->plan = std::move(run);
  return DebugSession(std::move(impl));
}

std::uint64_t DebugSession::refresh() {
  Impl& m = *impl_;
  if (!m.growing) return 0;
  const std::uint64_t before = m.trace->size();
  if (m.plan) {
    const bool done = m.plan->buffer.drain(m.incoming);
    m.append(m.incoming);
    if (done) {
      m.finishPlan();
      m.growing = false;
    }
  } else if (m.follower) {
    auto events = m.follower->poll();
    if (!events) {
      m.error = events.error();
      m.growing = false;
    } else {
      const bool first = m.trace->size() == 0 && !m.problem && !m.problemError && m.follower->ready();
      if (m.follower->ready() && m.trace->metadata().empty()) {
        m.adopt(Trace::fromEvents(m.follower->metadata(), {}));
        m.trace->origin().source = m.follower->name();
      }
      m.append(*events);
      m.trace->origin().bookmarks = m.follower->bookmarks();
      m.trace->origin().formatVersion = m.follower->formatVersion();
      if ((first || (!m.problem && !m.problemError)) && m.follower->ready()) {
        m.setProblem(problemForTrace(m.trace->metadata(), m.follower->name()));
      }
      if (m.follower->finished()) m.growing = false;
    }
  }
  return m.trace->size() - before;
}

SessionStatus DebugSession::status() const {
  SessionStatus s;
  s.source = impl_->source;
  s.growing = impl_->growing;
  s.events = impl_->trace->size();
  s.result = impl_->result;
  s.error = impl_->error;
  return s;
}

void DebugSession::cancel() {
  if (impl_->plan) impl_->plan->cancel = true;
  if (impl_->follower && impl_->growing) impl_->growing = false;
}

bool DebugSession::wait(std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (impl_->growing) {
    refresh();
    if (!impl_->growing) break;
    if (std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(impl_->plan ? 2 : 20));
  }
  return true;
}

const Trace& DebugSession::trace() const { return *impl_->trace; }
const Replay& DebugSession::replay() const { return *impl_->replay; }
std::uint64_t DebugSession::size() const { return impl_->replay->size(); }

Mode DebugSession::mode() const {
  if (impl_->trace->size() > 0) {
    if (const auto* s = std::get_if<SearchStarted>(&impl_->trace->at(0).payload)) return s->mode;
  }
  if (impl_->problem) return impl_->problem->planner.mode;
  const auto& meta = impl_->trace->metadata();
  const auto named = parseMode(meta.is_object() && meta.contains("mode") && meta["mode"].is_string()
                                   ? meta["mode"].get<std::string>()
                                   : std::string("sh"));
  return named ? *named : Mode::SH;
}

std::uint32_t DebugSession::hypothesisCount() const {
  if (impl_->trace->size() > 0) {
    if (const auto* s = std::get_if<SearchStarted>(&impl_->trace->at(0).payload)) return std::max<std::uint32_t>(1, s->hypotheses);
  }
  return impl_->problem ? static_cast<std::uint32_t>(impl_->problem->world.size()) : 1;
}

const Problem* DebugSession::problem() const { return impl_->problem ? &*impl_->problem : nullptr; }
const Error* DebugSession::problemError() const { return impl_->problemError ? &*impl_->problemError : nullptr; }
std::shared_ptr<const SceneSource> DebugSession::sceneSource() const { return impl_->sceneSource; }

Result<TraceState> DebugSession::stateAt(std::uint64_t k) const { return impl_->replay->stateAt(k); }

std::optional<std::uint64_t> DebugSession::next(EventKind kind, std::uint64_t from) const {
  return impl_->replay->nextOfKind(from, kind);
}
std::optional<std::uint64_t> DebugSession::previous(EventKind kind, std::uint64_t from) const {
  return impl_->replay->previousOfKind(from, kind);
}
std::optional<std::uint64_t> DebugSession::stepOver(std::uint64_t k) const { return impl_->replay->stepOver(k); }
std::optional<std::uint64_t> DebugSession::stepOut(std::uint64_t k) const { return impl_->replay->stepOut(k); }
std::optional<std::uint64_t> DebugSession::stepInto(std::uint64_t k) const {
  return k + 1 < size() ? std::optional<std::uint64_t>(k + 1) : std::nullopt;
}
std::optional<std::uint64_t> DebugSession::nextTouchingNode(std::uint64_t from, NodeId node, ContextId c) const {
  return impl_->replay->nextTouchingNode(from, node, c);
}
std::optional<std::uint64_t> DebugSession::previousTouchingNode(std::uint64_t from, NodeId node, ContextId c) const {
  return impl_->replay->previousTouchingNode(from, node, c);
}
std::optional<std::uint64_t> DebugSession::nextTouchingCell(std::uint64_t from, LatticeCell cell) const {
  return impl_->replay->nextTouchingCell(from, cell);
}
std::optional<std::uint64_t> DebugSession::previousTouchingCell(std::uint64_t from, LatticeCell cell) const {
  return impl_->replay->previousTouchingCell(from, cell);
}

const std::vector<TraceBookmark>& DebugSession::bookmarks() const { return impl_->trace->origin().bookmarks; }

std::optional<std::uint64_t> DebugSession::bookmark(std::string_view name) const {
  for (const auto& b : bookmarks()) {
    if (b.name == name) return b.eventIndex;
  }
  return std::nullopt;
}

Result<void> DebugSession::setBookmark(const std::string& name, std::uint64_t event) {
  Impl& m = *impl_;
  if (name.empty() || name.size() > kTraceMaxBookmarkName) {
    return makeError(ErrorKind::Invalid, "a bookmark name must have 1 to " + std::to_string(kTraceMaxBookmarkName) + " bytes");
  }
  if (event >= size()) {
    return makeError(ErrorKind::Invalid, "event " + std::to_string(event) + " is past the last event (the trace has " +
                                             std::to_string(size()) + ")");
  }
  // A file that is still being written gets its bookmarks once it is finished.
  if (m.file && !m.growing) {
    if (auto r = appendTraceBookmark(*m.file, name, event); !r) return r;
  }
  auto& marks = m.trace->origin().bookmarks;
  auto it = std::find_if(marks.begin(), marks.end(), [&](const TraceBookmark& b) { return b.name == name; });
  if (it != marks.end()) {
    it->eventIndex = event;
  } else {
    marks.push_back({name, event});
  }
  return {};
}

Result<const Scene*> DebugSession::scene(std::uint64_t k, const TraceViewOptions& options) {
  Impl& m = *impl_;
  if (!m.builder) {
    return makeError(ErrorKind::Invalid, "no picture without the problem: " +
                                             (m.problemError ? m.problemError->message : std::string("none known")));
  }
  auto state = stateAt(k);
  if (!state) return state.error();
  return m.builder->update(*state, options);
}

const SceneUpdateStats& DebugSession::sceneStats() const {
  static const SceneUpdateStats none;
  return impl_->builder ? impl_->builder->stats() : none;
}

std::optional<NodeId> DebugSession::nodeNear(std::uint64_t k, Point2 world, const PickOptions& o) const {
  const Impl& m = *impl_;
  if (!m.sceneSource) return std::nullopt;
  auto state = stateAt(k);
  if (!state || !state->hasContext(o.context)) return std::nullopt;
  auto [it, inserted] = m.locators.try_emplace(o.context, o.context);
  it->second.extend(*m.replay);
  const Point2 l = m.sceneSource->toLattice(world);
  const double spacing = m.sceneSource->space().lattice().spacing;
  const TraceState& s = *state;
  return it->second.nearest(l.x, l.y, o.maxDistance / spacing, s.nodeCount(o.context), [&](NodeId id) {
    if (!o.reachedOnly) return true;
    const ReplayNode n = s.node(id, o.context);
    return n.expanded || n.status != ReplayStatus::New;
  });
}

std::optional<LatticeCell> DebugSession::cellAt(Point2 world) const {
  if (!impl_->sceneSource) return std::nullopt;
  const Point2 l = impl_->sceneSource->toLattice(world);
  if (!std::isfinite(l.x) || !std::isfinite(l.y) || std::abs(l.x) > 1e9 || std::abs(l.y) > 1e9) return std::nullopt;
  return LatticeCell{static_cast<std::int32_t>(std::lround(l.x)), static_cast<std::int32_t>(std::lround(l.y))};
}

Result<Scene> DebugSession::comparisonFigure(std::span<const Mode> modes, const Palette& palette,
                                             const std::function<void(Mode, const SolveResult*)>& progress) const {
  if (!impl_->problem) {
    return makeError(ErrorKind::Invalid, "no figure without the problem: " +
                                             (impl_->problemError ? impl_->problemError->message : std::string("none known")));
  }
  return hyposcope::comparisonFigure(*impl_->problem, planModes(*impl_->problem, modes, progress), palette);
}

std::vector<ModeRun> planModes(const Problem& problem, std::span<const Mode> modes,
                               const std::function<void(Mode, const SolveResult*)>& progress) {
  std::vector<ModeRun> runs;
  for (Mode m : modes) {
    if (progress) progress(m, nullptr);
    Problem p = problem;
    p.planner.mode = m;
    runs.push_back({m, makePlanner(m)->solve(p, StopCondition::after(p.planner.timeLimit), nullptr)});
    if (progress) progress(m, &runs.back().result);
  }
  return runs;
}

}  // namespace hyposcope
