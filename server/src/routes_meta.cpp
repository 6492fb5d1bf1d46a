// GET /api/v1/health, /api/v1/version and /api/v1/meta (what the page builds its controls from:
// modes, planner parameters with their ranges, layer kinds, event kinds, the server's limits).
#include "hyposcope/base/build_info.hpp"
#include "hyposcope/problem/params.hpp"
#include "hyposcope/scene/view_spec.hpp"
#include "hyposcope/trace/events.hpp"
#include "routes.hpp"

namespace hyposcope::server {

using nlohmann::json;

namespace {

json metaJson(const ServerContext& ctx) {
  json modes = json::array();
  for (Mode m : kAllModes) modes.push_back({{"name", modeName(m)}, {"multiHypothesis", isMultiHypothesis(m)}});
  json params = json::array();
  for (const ParamSpec& p : parameterSpecs()) {
    params.push_back({{"group", p.group}, {"name", p.name}, {"unit", p.unit}, {"default", p.defaultValue},
                      {"min", p.min}, {"max", p.max}, {"help", p.help}});
  }
  json layers = json::array();
  for (const TraceLayerKind& k : kTraceLayerKinds) {
    layers.push_back({{"name", k.name}, {"group", k.group}, {"description", k.description}});
  }
  json extras = json::array();
  for (auto e : kSceneExtras) extras.push_back(e);
  json kinds = json::array();
  for (auto k : kEventKindNames) kinds.push_back(k);
  const ServerOptions& o = ctx.options;
  return {{"modes", modes},
          {"parameters", params},
          {"layers", layers},
          {"sceneExtras", extras},
          {"eventKinds", kinds},
          {"limits",
           {{"maxImageSide", o.maxImageSide},
            {"maxPlanSeconds", o.maxPlanSeconds},
            {"maxUploadBytes", o.maxUploadBytes},
            {"maxJsonBytes", o.maxJsonBytes},
            {"planWorkers", o.planWorkers},
            {"planQueue", o.planQueue},
            {"benchMaxProblems", o.benchMaxProblems},
            {"maxHypotheses", kMaxHypotheses}}}};
}

}  // namespace

void registerMetaRoutes(httplib::Server& http, ServerContext& ctx) {
  http.Get("/api/v1/health", [&ctx](const httplib::Request& req, httplib::Response& res) {
    QueryReader q(req, {});
    if (!q.ok()) return replyError(res, q.error());
    const auto cache = ctx.cache->stats();
    const double uptime = std::chrono::duration<double>(std::chrono::steady_clock::now() - ctx.started).count();
    setNoStore(res);
    replyJson(res, {{"status", ctx.stopping ? "stopping" : "ok"},
                    {"uptimeSeconds", uptime},
                    {"plansRunning", ctx.plans->running()},
                    {"plansQueued", ctx.plans->queued()},
                    {"openSessions", ctx.store->openSessions()},
                    {"render", {{"available", ctx.render->available()}, {"workers", ctx.render->workers()},
                                {"description", ctx.render->description()}}},
                    {"snapshotCache", {{"entries", cache.entries}, {"bytes", cache.bytes}, {"hits", cache.hits},
                                       {"misses", cache.misses}}}});
  });
  http.Get("/api/v1/version", [](const httplib::Request& req, httplib::Response& res) {
    QueryReader q(req, {});
    if (!q.ok()) return replyError(res, q.error());
    const BuildInfo& b = buildInfo();
    replyJson(res, {{"name", "hyposcope"}, {"version", b.version}, {"gitRev", b.gitRev}, {"buildType", b.buildType},
                    {"compiler", b.compiler}, {"api", 1}, {"traceFormat", kTraceFormatVersion}});
  });
  http.Get("/api/v1/meta", [&ctx](const httplib::Request& req, httplib::Response& res) {
    QueryReader q(req, {});
    if (!q.ok()) return replyError(res, q.error());
    replyJson(res, metaJson(ctx));
  });
}

}  // namespace hyposcope::server
