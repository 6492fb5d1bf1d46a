#include "trace_store.hpp"

#include <algorithm>
#include <cstdio>
#include <random>

#include "hyposcope/trace/trace_file.hpp"

namespace hyposcope::server {

using nlohmann::json;

const char* sourceKindName(TraceSourceKind k) {
  switch (k) {
    case TraceSourceKind::Plan: return "plan";
    case TraceSourceKind::Upload: return "upload";
    case TraceSourceKind::Stored: return "stored";
    case TraceSourceKind::Drive: return "drive";
  }
  return "stored";
}

const char* planPhaseName(PlanPhase p) {
  switch (p) {
    case PlanPhase::None: return "none";
    case PlanPhase::Queued: return "queued";
    case PlanPhase::Planning: return "planning";
    case PlanPhase::Finished: return "finished";
    case PlanPhase::Cancelled: return "cancelled";
    case PlanPhase::Failed: return "failed";
  }
  return "none";
}

namespace {

std::int64_t nowTicks() { return std::chrono::steady_clock::now().time_since_epoch().count(); }

std::string randomHex(int digits) {
  static thread_local std::mt19937_64 rng{std::random_device{}() ^ static_cast<std::uint64_t>(nowTicks())};
  std::string s;
  for (int i = 0; i < digits; ++i) s += "0123456789abcdef"[rng() & 15u];
  return s;
}

// A file name stem made of id characters only.
std::string sanitize(const std::string& text) {
  std::string s;
  for (char c : text) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                      c == '-' || c == '.';
    s += keep ? c : '_';
  }
  while (!s.empty() && s.front() == '.') s.erase(s.begin());
  if (s.size() > 60) s.resize(60);
  return s;
}

json fileInfoOf(const std::filesystem::path& file) {
  auto f = TraceFile::open(file);
  if (!f) return {{"error", f.error().message}};
  const json& meta = f->metadata();
  json info = {{"events", f->eventCount()}, {"formatVersion", f->formatVersion()}, {"bytes", f->fileSize()}};
  info["mode"] = meta.is_object() && meta.contains("mode") ? meta["mode"] : json(nullptr);
  info["problem"] = meta.is_object() && meta.contains("problem") && meta["problem"].is_object()
                        ? meta["problem"].value("name", json(nullptr))
                        : json(nullptr);
  info["hypotheses"] = meta.is_object() && meta.contains("maps") && meta["maps"].is_array() ? json(meta["maps"].size())
                                                                                            : json(nullptr);
  return info;
}

}  // namespace

TraceStore::TraceStore(std::filesystem::path dir, std::size_t sessionCache)
    : dir_(std::move(dir)), sessionCache_(std::max<std::size_t>(1, sessionCache)) {}

bool TraceStore::validId(const std::string& id) {
  if (id.empty() || id.size() > 96 || id.front() == '.') return false;
  return std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
  });
}

Result<void> TraceStore::prepare() {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) return makeError(ErrorKind::Io, "cannot create the traces folder " + dir_.string() + ": " + ec.message());
  dir_ = std::filesystem::canonical(dir_, ec);
  if (ec) return makeError(ErrorKind::Io, "cannot resolve the traces folder: " + ec.message());
  // Uploads that a crash left half written.
  for (const auto& e : std::filesystem::directory_iterator(dir_, ec)) {
    if (e.path().filename().string().rfind(".upload-", 0) == 0) std::filesystem::remove(e.path(), ec);
  }
  const std::lock_guard lock(mutex_);
  scanLocked();
  return {};
}

void TraceStore::scanLocked() {
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir_, ec)) {
    if (!e.is_regular_file(ec) || e.path().extension() != kTraceExtension) continue;
    const std::string id = e.path().stem().string();
    if (!validId(id) || entries_.count(id) != 0) continue;
    entries_[id] = std::make_shared<TraceEntry>(id, e.path(), TraceSourceKind::Stored, randomHex(12));
  }
}

std::vector<std::shared_ptr<TraceEntry>> TraceStore::list() {
  const std::lock_guard lock(mutex_);
  scanLocked();
  std::vector<std::shared_ptr<TraceEntry>> out;
  for (auto& [id, e] : entries_) out.push_back(e);
  return out;
}

Checked<std::shared_ptr<TraceEntry>> TraceStore::find(const std::string& id) {
  if (!validId(id)) return notFound("trace", "no trace '" + id.substr(0, 100) + "' (ids are letters, digits, _ . -)");
  const std::lock_guard lock(mutex_);
  auto it = entries_.find(id);
  if (it == entries_.end()) {
    scanLocked();
    it = entries_.find(id);
  }
  if (it == entries_.end()) return notFound("trace", "no trace '" + id + "' (GET /api/v1/traces lists them)");
  return it->second;
}

std::string TraceStore::uniqueIdLocked(const std::string& base) {
  std::string id;
  std::error_code ec;
  do {
    id = base + "-" + randomHex(6);
  } while (entries_.count(id) != 0 || std::filesystem::exists(dir_ / (id + kTraceExtension), ec));
  return id;
}

std::shared_ptr<TraceEntry> TraceStore::addPlan(PlanRequest request) {
  const std::lock_guard lock(mutex_);
  const std::string base = sanitize(request.problem + "-" + std::string(modeName(request.mode)) + "-h" +
                                    std::to_string(request.hypotheses));
  const std::string id = uniqueIdLocked(base);
  auto entry = std::make_shared<TraceEntry>(id, dir_ / (id + kTraceExtension), TraceSourceKind::Plan, randomHex(12));
  entry->plan = std::move(request);
  entry->phase = PlanPhase::Queued;
  entries_[id] = entry;
  return entry;
}

void TraceStore::addExternal(const std::string& id, const std::filesystem::path& file) {
  const std::lock_guard lock(mutex_);
  if (!validId(id) || entries_.count(id) != 0) return;
  entries_[id] = std::make_shared<TraceEntry>(id, file, TraceSourceKind::Drive, randomHex(12));
}

void TraceStore::remove(const std::string& id) {
  const std::lock_guard lock(mutex_);
  entries_.erase(id);
}

std::filesystem::path TraceStore::temporaryPath() {
  const std::lock_guard lock(mutex_);
  return dir_ / (".upload-" + std::to_string(++counter_) + "-" + randomHex(8));
}

Checked<std::shared_ptr<TraceEntry>> TraceStore::addUpload(const std::filesystem::path& temp, const std::string& nameHint) {
  std::error_code ec;
  if (auto f = TraceFile::open(temp); !f) {
    std::filesystem::remove(temp, ec);
    return badParameter("body", "the upload is not a readable trace file: " + f.error().message);
  }
  const std::lock_guard lock(mutex_);
  std::string base = sanitize(nameHint);
  if (base.empty()) base = "upload";
  const std::string id = uniqueIdLocked(base);
  const auto file = dir_ / (id + kTraceExtension);
  std::filesystem::rename(temp, file, ec);
  if (ec) {
    std::filesystem::remove(temp, ec);
    return ApiError{500, "", "cannot store the upload: " + ec.message()};
  }
  auto entry = std::make_shared<TraceEntry>(id, file, TraceSourceKind::Upload, randomHex(12));
  entries_[id] = entry;
  return entry;
}

void settlePlanPhase(TraceEntry& entry) {
  if (entry.phase != PlanPhase::Planning || !entry.session) return;
  const SessionStatus status = entry.session->status();
  if (status.growing) return;
  const auto reason = entry.session->trace().finishReason();
  entry.phase = reason == FinishReason::Cancelled ? PlanPhase::Cancelled : PlanPhase::Finished;
  if (status.error) {
    entry.phase = PlanPhase::Failed;
    entry.failure = status.error->message;
  }
  entry.fileInfo = nullptr;
}

Checked<DebugSession*> TraceStore::session(TraceEntry& entry) {
  entry.lastUsed = nowTicks();
  if (entry.session) {
    entry.session->refresh();
    settlePlanPhase(entry);
    return &*entry.session;
  }
  if (entry.phase == PlanPhase::Queued) {
    return ApiError{409, "trace", "trace '" + entry.id + "' is queued and has not started; poll GET /api/v1/traces/" + entry.id};
  }
  std::error_code ec;
  if (!std::filesystem::exists(entry.file, ec)) {
    return ApiError{409, "trace", "trace '" + entry.id + "' has no file" +
                                      (entry.failure.empty() ? std::string() : ": " + entry.failure)};
  }
  // A file damaged or cut short since it was listed is the trace's state, not the server's fault.
  auto s = DebugSession::openFile(entry.file);
  if (!s) return ApiError{409, "trace", "cannot open trace '" + entry.id + "': " + s.error().message};
  entry.session.emplace(std::move(*s));
  noteOpened(entry);
  return &*entry.session;
}

void TraceStore::noteOpened(TraceEntry& entry) {
  entry.hasSession = true;
  entry.lastUsed = nowTicks();
  std::vector<std::shared_ptr<TraceEntry>> open;
  {
    const std::lock_guard lock(mutex_);
    for (auto& [id, e] : entries_) {
      if (e->hasSession) open.push_back(e);
    }
  }
  if (open.size() <= sessionCache_) return;
  std::sort(open.begin(), open.end(), [](const auto& a, const auto& b) { return a->lastUsed < b->lastUsed; });
  std::size_t count = open.size();
  for (auto& e : open) {
    if (count <= sessionCache_) break;
    if (e.get() == &entry) continue;
    // try_lock only: the caller holds its own entry's lock, and a busy session is in use anyway.
    std::unique_lock lock(e->mutex, std::try_to_lock);
    if (!lock.owns_lock() || !e->session || e->phase == PlanPhase::Planning || e->session->status().growing) continue;
    e->views.clear();
    e->session.reset();
    e->hasSession = false;
    --count;
  }
}

std::size_t TraceStore::openSessions() {
  const std::lock_guard lock(mutex_);
  return static_cast<std::size_t>(
      std::count_if(entries_.begin(), entries_.end(), [](const auto& kv) { return kv.second->hasSession.load(); }));
}

json entryJson(TraceEntry& e) {
  json j = {{"id", e.id}, {"source", sourceKindName(e.source)}, {"phase", planPhaseName(e.phase)},
            {"file", e.file.filename().string()}};
  if (e.plan) {
    j["dataset"] = e.plan->dataset;
    j["problemId"] = e.plan->problem;
    j["mode"] = modeName(e.plan->mode);
    j["hypotheses"] = e.plan->hypotheses;
    j["timeLimit"] = e.plan->timeLimit;
  }
  if (!e.failure.empty()) j["failure"] = e.failure;
  if (e.session) {
    const SessionStatus st = e.session->status();
    const Trace& t = e.session->trace();
    j["events"] = st.events;
    j["growing"] = st.growing;
    j["mode"] = modeName(e.session->mode());
    j["hypotheses"] = e.session->hypothesisCount();
    if (const Problem* p = e.session->problem()) j["problem"] = p->name;
    if (auto r = t.finishReason()) j["finishReason"] = finishReasonName(*r);
    if (const SolutionImproved* s = t.finalSolution()) {
      j["solution"] = {{"cost", s->cost}, {"primaryDuration", s->primaryDuration}, {"event", *t.finalSolutionIndex()}};
    }
    return j;
  }
  if (e.phase == PlanPhase::Queued) {
    j["events"] = 0;
    j["growing"] = true;
    return j;
  }
  if (e.fileInfo.is_null()) e.fileInfo = fileInfoOf(e.file);
  for (auto& [k, v] : e.fileInfo.items()) j[k] = v;
  j["growing"] = false;
  return j;
}

}  // namespace hyposcope::server
