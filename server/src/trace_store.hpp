// Traces the server knows by id: its own plans, uploads, and the files found in the traces folder
// (so a link made yesterday still opens). Each entry owns at most one DebugSession, used under the
// entry's lock (one thread at a time, docs/session.md); a bounded number of sessions stay open,
// the least recently used closed first (never one that is planning or in use).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hyposcope/problem/problem.hpp"
#include "hyposcope/scene/trace_scene.hpp"
#include "hyposcope/session/debug_session.hpp"
#include "http_reply.hpp"

namespace hyposcope::server {

inline constexpr const char* kTraceExtension = ".hpstrace";

enum class TraceSourceKind : std::uint8_t { Plan, Upload, Stored, Drive };
enum class PlanPhase : std::uint8_t { None, Queued, Planning, Finished, Cancelled, Failed };
[[nodiscard]] const char* sourceKindName(TraceSourceKind k);
[[nodiscard]] const char* planPhaseName(PlanPhase p);

// What a plan was asked for, and the problem prepared from it (mode, maps, limits set).
struct PlanRequest {
  std::string dataset;
  std::string problem;
  Mode mode = Mode::GEGRH;
  std::uint32_t hypotheses = 0;
  double timeLimit = 1.0;
  std::shared_ptr<const Problem> prepared;
};

// A scene builder kept for one set of view options, so views that differ (the page's main view
// and its compare view) do not rebuild each other's scenes from nothing.
struct SceneView {
  std::string key;
  TraceSceneBuilder builder;
};

struct TraceEntry {
  TraceEntry(std::string id, std::filesystem::path file, TraceSourceKind source, std::string token)
      : id(std::move(id)), file(std::move(file)), source(source), token(std::move(token)) {}

  const std::string id;
  const std::filesystem::path file;
  const TraceSourceKind source;
  const std::string token;  // differs between two entries that ever had the same id (ETags)
  std::optional<PlanRequest> plan;  // set before the entry is published, then read only
  std::atomic<bool> cancelRequested{false};
  // Read without the lock by the session cache's eviction; written under it.
  std::atomic<bool> hasSession{false};
  std::atomic<std::int64_t> lastUsed{0};  // steady-clock ticks of the last use

  // ---- guarded by mutex: the per-session lock every request that touches the session takes
  std::mutex mutex;
  std::optional<DebugSession> session;
  std::list<SceneView> views;  // most recent first
  PlanPhase phase = PlanPhase::None;
  std::string failure;          // why a plan failed or the file cannot be opened
  nlohmann::json fileInfo;      // mode, problem, events read from the file's header (listings)
};

class TraceStore {
 public:
  TraceStore(std::filesystem::path dir, std::size_t sessionCache);
  [[nodiscard]] Result<void> prepare();  // creates the folder and registers its traces

  [[nodiscard]] const std::filesystem::path& dir() const { return dir_; }
  // Every entry, ordered by id; picks up trace files added to the folder by hand.
  [[nodiscard]] std::vector<std::shared_ptr<TraceEntry>> list();
  [[nodiscard]] Checked<std::shared_ptr<TraceEntry>> find(const std::string& id);
  // A new entry for a plan (its file named after the problem and mode, made unique).
  [[nodiscard]] std::shared_ptr<TraceEntry> addPlan(PlanRequest request);
  // Moves an uploaded file (already written to a temporary path in the folder) in as a trace;
  // 400 when it is not a readable trace file.
  [[nodiscard]] Checked<std::shared_ptr<TraceEntry>> addUpload(const std::filesystem::path& temp, const std::string& nameHint);
  [[nodiscard]] std::filesystem::path temporaryPath();
  // A trace file outside the folder under a given id (a recorded drive's cycles); a second call
  // with the same id keeps the first.
  void addExternal(const std::string& id, const std::filesystem::path& file);
  // Forgets an entry that was never started (a plan refused by the pool).
  void remove(const std::string& id);

  // The entry's session, opened from its file when closed, and refreshed. The caller holds
  // entry.mutex. 409 while the plan is queued, 500 when the file cannot be read.
  [[nodiscard]] Checked<DebugSession*> session(TraceEntry& entry);
  // Records that entry (whose lock the caller holds) opened a session; closes others beyond the cap.
  void noteOpened(TraceEntry& entry);
  [[nodiscard]] std::size_t openSessions();

  // The id rule: 1..96 of [A-Za-z0-9_.-], not starting with '.'.
  [[nodiscard]] static bool validId(const std::string& id);

 private:
  void scanLocked();
  std::string uniqueIdLocked(const std::string& base);

  std::filesystem::path dir_;
  std::size_t sessionCache_;
  std::mutex mutex_;  // guards entries_ and counter_ (never held while taking an entry's lock)
  std::map<std::string, std::shared_ptr<TraceEntry>> entries_;
  std::uint64_t counter_ = 0;
};

// After a refresh of a planning entry's session (the caller holds entry.mutex): once the plan has
// ended, its phase (finished, cancelled or failed). Whoever refreshes first settles it.
void settlePlanPhase(TraceEntry& entry);

// The listing of an entry: id, source, phase, mode, problem, events (the caller holds entry.mutex).
[[nodiscard]] nlohmann::json entryJson(TraceEntry& entry);

}  // namespace hyposcope::server
