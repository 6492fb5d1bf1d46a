#include "document.hpp"

#include <array>
#include <fstream>

namespace hyposcope::viewer {

Result<FileKind> detectFileKind(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    if (std::filesystem::is_regular_file(path / kDriveRecordFile, ec)) return FileKind::Drive;
    return makeError(ErrorKind::Invalid, path.string() +
                                             " is a folder: open a trace (.hpstrace), a problem (.json) or a recorded drive "
                                             "(a folder with drive.json) in it");
  }
  if (path.filename() == kDriveRecordFile) return FileKind::Drive;
  std::ifstream in(path, std::ios::binary);
  if (!in) return makeError(ErrorKind::Io, "cannot open " + path.string());
  std::array<char, 64> head{};
  in.read(head.data(), head.size());
  const auto n = static_cast<std::size_t>(in.gcount());
  if (n >= kTraceFileMagic.size() &&
      std::equal(kTraceFileMagic.begin(), kTraceFileMagic.end(), head.begin(),
                 [](std::uint8_t a, char b) { return a == static_cast<std::uint8_t>(b); })) {
    return FileKind::Trace;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const char c = head[i];
    if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
    if (c == '{') return FileKind::Problem;
    break;
  }
  return makeError(ErrorKind::Parse, path.string() + " is neither a hyposcope trace (it does not start with HPSTRACE) "
                                                     "nor a problem file (JSON)");
}

ViewerDocument::ViewerDocument(std::filesystem::path recentStore) : recent(std::move(recentStore)) { recent.load(); }
ViewerDocument::~ViewerDocument() = default;

void ViewerDocument::inform(Message::Level level, std::string text) {
  messages_.push_back({level, std::move(text)});
  if (messages_.size() > 200) messages_.erase(messages_.begin());
}

bool ViewerDocument::open(const std::filesystem::path& path, std::optional<Mode> mode,
                          std::optional<std::filesystem::path> problemFile) {
  const auto kind = detectFileKind(path);
  if (!kind) {
    inform(Message::Level::Error, kind.error().message);
    return false;
  }
  switch (*kind) {
    case FileKind::Trace: return openTrace(path, std::move(problemFile));
    case FileKind::Drive: return openDrive(path);
    case FileKind::Problem: break;
  }
  return planProblemFile(path, mode);
}

bool ViewerDocument::openTrace(const std::filesystem::path& path, std::optional<std::filesystem::path> problemFile) {
  SessionFileOptions o;
  o.problem = std::move(problemFile);
  auto s = DebugSession::openFile(path, o);
  if (!s) {
    inform(Message::Level::Error, "cannot open trace " + path.string() + ": " + s.error().describe());
    return false;
  }
  const TraceOrigin& origin = s->trace().origin();
  if (origin.recovered) inform(Message::Level::Warning, path.string() + " was damaged: " + origin.recoveryMessage);
  if (s->problemError() != nullptr) {
    inform(Message::Level::Warning, "no maps for " + path.string() + ": " + s->problemError()->message);
  }
  for (const auto& w : s->replay().warnings()) inform(Message::Level::Warning, w);
  recent.add(path);
  leaveDrive();
  adopt(std::move(*s), path.filename().string(), std::nullopt);
  inform(Message::Level::Info, "opened " + path.string() + " (" + std::to_string(session_->size()) + " events)");
  return true;
}

bool ViewerDocument::planProblemFile(const std::filesystem::path& path, std::optional<Mode> mode) {
  auto p = readProblem(path);
  if (!p) {
    inform(Message::Level::Error, "cannot read problem " + path.string() + ": " + p.error().describe());
    return false;
  }
  recent.add(path);
  return plan(std::move(*p), mode, path.filename().string());
}

bool ViewerDocument::plan(Problem problem, std::optional<Mode> mode, std::string label) {
  if (mode) problem.planner.mode = *mode;
  auto s = DebugSession::plan(problem);
  if (!s) {
    inform(Message::Level::Error, "cannot plan " + label + ": " + s.error().describe());
    return false;
  }
  const std::string what = label + " in " + std::string(modeName(problem.planner.mode));
  leaveDrive();
  adopt(std::move(*s), what, std::move(problem));
  inform(Message::Level::Info, "planning " + what);
  return true;
}

bool ViewerDocument::replan(std::optional<Mode> mode) {
  const Problem* p = problem();
  if (p == nullptr) {
    inform(Message::Level::Error, "nothing to plan: open a problem, or a trace whose problem can be found");
    return false;
  }
  const std::string label = p->name.empty() ? "the problem" : p->name;
  return plan(*p, mode, label);
}

void ViewerDocument::adopt(DebugSession session, std::string label, std::optional<Problem> planned, bool keepView) {
  state_.reset();
  scene_ = {nullptr, nullptr};
  sceneKey_ = {};
  coarseBuilder_.reset();
  ++sceneVersion_;
  playback.pause();
  closeCompare();
  session_ = std::make_unique<DebugSession>(std::move(session));
  planned_ = std::move(planned);
  sourceLabel_ = std::move(label);
  reportedEnd_ = !session_->status().growing && !planned_;
  markers.reset();
  events.update(session_->trace());
  markers.update(session_->trace());
  if (!keepView) camera.forget();
  state.selection = Selection{};
  state.selection.followLive = session_->status().growing;
  state.selection.event = state.selection.followLive && session_->size() > 0 ? session_->size() - 1 : 0;
  status.clear();
}

const Problem* ViewerDocument::problem() const {
  if (session_ && session_->problem() != nullptr) return session_->problem();
  return planned_ ? &*planned_ : nullptr;
}

void ViewerDocument::reportPlanEnd(const DebugSession& s, const std::string& label) {
  const SessionStatus st = s.status();
  if (st.error) inform(Message::Level::Error, label + " stopped: " + st.error->describe());
  if (st.result) {
    const SolveResult& r = *st.result;
    const bool solved = r.status == SolveStatus::Optimal || r.status == SolveStatus::TimeLimitWithSolution;
    inform(solved ? Message::Level::Info : Message::Level::Error,
           label + ": " + std::string(solveStatusName(r.status)) + (r.message.empty() ? "" : ": " + r.message) + ", " +
               std::to_string(st.events) + " events");
  }
}

void ViewerDocument::tick(double seconds) {
  tickDrive(seconds);
  if (session_) {
    if (session_->refresh() > 0 || events.rowCount() != session_->size()) {
      events.update(session_->trace());
      markers.update(session_->trace());
    }
    if (!reportedEnd_ && !session_->status().growing) {
      reportedEnd_ = true;
      reportPlanEnd(*session_, sourceLabel_);
    }
    const std::uint64_t n = session_->size();
    if (state.selection.followLive && n > 0 && !playback.playing()) moveTo(n - 1), state.selection.followLive = true;
    if (playback.playing()) {
      const std::uint64_t due = playback.advance(seconds);
      const PlayStep step = playFrame(*session_, current(), due, breakpoints, playback);
      if (step.event != current()) moveTo(step.event);
      if (!step.message.empty()) status = step.message;
    }
  }
  if (compare_) {
    compare_->refresh();
    if (!reportedCompareEnd_ && !compare_->status().growing) {
      reportedCompareEnd_ = true;
      reportPlanEnd(*compare_, compareLabel_);
    }
    if (!diff_ && session_ && !compare_->status().growing && !session_->status().growing) {
      diff_ = diffTraces(session_->trace(), compare_->trace());
      if (!diff_->ok()) inform(Message::Level::Error, "cannot compare: " + diff_->error().message);
    }
  }
}

void ViewerDocument::moveTo(std::uint64_t event) {
  if (!session_ || session_->size() == 0) return;
  event = std::min(event, session_->size() - 1);
  if (event != state.selection.event) state_.reset();
  state.selection.event = event;
  state.selection.followLive = false;
}

const TraceState* ViewerDocument::currentState() {
  if (!session_ || session_->size() == 0) return nullptr;
  if (state_ && state_->step() == current()) return &*state_;
  auto s = session_->stateAt(current());
  if (!s) {
    status = s.error().message;
    state_.reset();
    return nullptr;
  }
  state_ = std::move(*s);
  return &*state_;
}

TraceViewOptions ViewerDocument::viewOptions() const {
  TraceViewOptions o;
  o.hidden = layers.hiddenNames();
  if (session_) o.panels = panelSpecs(session_->hypothesisCount(), arrangement);
  return o;
}

Result<const Scene*> ViewerDocument::currentScene(bool coarse) {
  if (!session_) return makeError(ErrorKind::Invalid, "open a trace or a problem (File > Open, or drop a file here)");
  if (session_->size() == 0) return makeError(ErrorKind::Invalid, "waiting for the first event");
  if (session_->problemError() != nullptr && session_->problem() == nullptr) return *session_->problemError();
  TraceViewOptions o = viewOptions();
  const std::size_t which = coarse ? 1 : 0;
  SceneKey key{current(), o.hidden, o.panels};
  if (scene_[which] != nullptr && sceneKey_[which] == key) return scene_[which];
  Result<const Scene*> r = makeError(ErrorKind::Invalid, "no scene");
  if (!coarse) {
    r = session_->scene(current(), o);
  } else {
    const TraceState* st = currentState();
    if (st == nullptr) return makeError(ErrorKind::Invalid, status);
    if (!coarseBuilder_) coarseBuilder_.emplace(session_->sceneSource());
    o.curveSampleSpacing = kCoarseSampleSpacing;
    r = coarseBuilder_->update(*st, o);
  }
  ++sceneVersion_;
  if (!r) {
    scene_[which] = nullptr;
    sceneKey_[which].reset();
    return r;
  }
  scene_[which] = *r;
  sceneKey_[which] = std::move(key);
  return scene_[which];
}

std::string ViewerDocument::title() const {
  std::string t = "hyposcope viewer";
  if (!session_) return t;
  t += " - " + sourceLabel_ + " - " + std::string(modeName(session_->mode()));
  if (session_->status().growing) t += " (growing)";
  return t;
}

bool ViewerDocument::openCompareTrace(const std::filesystem::path& path) {
  SessionFileOptions o;
  o.findProblem = false;
  auto s = DebugSession::openFile(path, o);
  if (!s) {
    inform(Message::Level::Error, "cannot open trace " + path.string() + " to compare: " + s.error().describe());
    return false;
  }
  compare_ = std::make_unique<DebugSession>(std::move(*s));
  compareLabel_ = path.filename().string();
  reportedCompareEnd_ = true;
  diff_.reset();
  return true;
}

bool ViewerDocument::planCompare(Mode mode) {
  const Problem* p = problem();
  if (p == nullptr) {
    inform(Message::Level::Error, "nothing to compare: the open trace has no problem to plan again");
    return false;
  }
  Problem copy = *p;
  copy.planner.mode = mode;
  auto s = DebugSession::plan(copy);
  if (!s) {
    inform(Message::Level::Error, "cannot plan in " + std::string(modeName(mode)) + ": " + s.error().describe());
    return false;
  }
  compare_ = std::make_unique<DebugSession>(std::move(*s));
  compareLabel_ = "the problem in " + std::string(modeName(mode));
  reportedCompareEnd_ = false;
  diff_.reset();
  state.windows.compare = true;
  return true;
}

void ViewerDocument::closeCompare() {
  compare_.reset();
  diff_.reset();
}

}  // namespace hyposcope::viewer
