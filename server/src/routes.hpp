// What the request handlers share, and the functions that register each group of routes.
// Path patterns are anchored regexes (httplib matches the whole path); ids are captured as
// [^/]+ and checked by the store or catalog, so an unknown id is a 404 naming it.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>

#include <httplib.h>

#include "bench_jobs.hpp"
#include "dataset_catalog.hpp"
#include "drive_catalog.hpp"
#include "hyposcope/server/inspection_server.hpp"
#include "plan_pool.hpp"
#include "query.hpp"
#include "render_pool.hpp"
#include "snapshot_cache.hpp"
#include "trace_store.hpp"

namespace hyposcope::server {

struct ServerContext {
  ServerOptions options;
  std::unique_ptr<DatasetCatalog> catalog;
  std::unique_ptr<TraceStore> store;
  std::unique_ptr<DriveCatalog> drives;
  std::unique_ptr<PlanPool> plans;
  std::unique_ptr<RenderPool> render;
  std::unique_ptr<SnapshotCache> cache;
  std::unique_ptr<BenchJobs> bench;
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
  std::atomic<int> figuresRunning{0};
  std::atomic<bool> stopping{false};
};

void registerMetaRoutes(httplib::Server& http, ServerContext& ctx);
void registerDatasetRoutes(httplib::Server& http, ServerContext& ctx);
void registerPlanRoutes(httplib::Server& http, ServerContext& ctx);
void registerTraceRoutes(httplib::Server& http, ServerContext& ctx);
void registerStateRoutes(httplib::Server& http, ServerContext& ctx);
void registerSnapshotRoutes(httplib::Server& http, ServerContext& ctx);
void registerBenchRoutes(httplib::Server& http, ServerContext& ctx);
void registerDriveRoutes(httplib::Server& http, ServerContext& ctx);
// Last: every GET outside /api/ is a file under the web folder.
void registerStaticRoutes(httplib::Server& http, ServerContext& ctx);

// A JSON request body: 413 above maxJsonBytes, 400 (parameter "body") when it is not an object.
[[nodiscard]] Checked<nlohmann::json> jsonBody(const httplib::Request& req, const ServerContext& ctx);

// The session of the trace named by the path's first capture, locked for the caller's scope.
struct LockedSession {
  std::shared_ptr<TraceEntry> entry;
  std::unique_lock<std::mutex> lock;
  DebugSession* session = nullptr;
};
[[nodiscard]] Checked<LockedSession> lockSession(ServerContext& ctx, const std::string& id);

// A step parameter: required, "last" or 0..events-1 (400 naming it otherwise).
[[nodiscard]] Checked<std::uint64_t> stepOf(QueryReader& q, const DebugSession& session, const char* name = "step");

// The locked session of trace `id`, the step of q's "step" and the state after it.
struct LockedState {
  LockedSession locked;
  std::uint64_t step = 0;
  TraceState state;
};
[[nodiscard]] Checked<LockedState> lockStateAt(ServerContext& ctx, QueryReader& q, const std::string& id);

// The entry of the trace named by the path's first capture, for routes that take no query
// parameters (400 for any, 404 for an unknown id).
[[nodiscard]] Checked<std::shared_ptr<TraceEntry>> entryOfPath(const httplib::Request& req, ServerContext& ctx);

}  // namespace hyposcope::server
