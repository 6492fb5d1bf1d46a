// Recorded drives: the list, a drive's cycles (each cycle's search is a trace of the store, so
// every trace route steps through it), and the playback picture of a cycle as SVG.
#include "drive_catalog.hpp"
#include "hyposcope/base/build_info.hpp"
#include "hyposcope/scene/svg_writer.hpp"
#include "hyposcope/scene/trace_scene.hpp"
#include "routes.hpp"

namespace hyposcope::server {

using nlohmann::json;

namespace {

void listRoute(const httplib::Request& req, httplib::Response& res, ServerContext& ctx) {
  QueryReader q(req, {});
  if (!q.ok()) return replyError(res, q.error());
  json out = json::array();
  for (const auto& d : ctx.drives->drives()) out.push_back(DriveCatalog::summaryJson(*d));
  res.set_content(out.dump(), "application/json");
}

void indexRoute(const httplib::Request& req, httplib::Response& res, ServerContext& ctx) {
  QueryReader q(req, {});
  if (!q.ok()) return replyError(res, q.error());
  auto d = ctx.drives->drive(req.matches[1]);
  if (!d) return replyError(res, d.error());
  res.set_content(DriveCatalog::indexJson(**d).dump(), "application/json");
}

void playbackRoute(const httplib::Request& req, httplib::Response& res, ServerContext& ctx) {
  QueryReader q(req, {"width"});
  const auto width = q.unsignedInt("width", static_cast<std::uint64_t>(ctx.options.maxImageSide));
  if (!q.ok()) return replyError(res, q.error());
  auto d = ctx.drives->drive(req.matches[1]);
  if (!d) return replyError(res, d.error());
  const auto cycle = parseUnsigned(req.matches[2].str());
  DriveEntry& entry = **d;
  const std::lock_guard lock(entry.mutex);
  if (!cycle || *cycle >= entry.session.cycleCount()) {
    return replyError(res, notFound("cycle", "drive '" + entry.id + "' has cycles 0.." +
                                                 std::to_string(entry.session.cycleCount() - 1)));
  }
  const std::string etag = etagOf("drive|" + entry.id + "|" + std::to_string(*cycle) + "|" +
                                  std::to_string(width.value_or(0)) + "|" + buildInfoString());
  if (notModified(req, res, etag)) return;
  std::string missing;
  auto scene = entry.session.playbackScene(static_cast<std::size_t>(*cycle), &missing);
  if (!scene) return replyError(res, {500, "cycle", scene.error().message});
  const auto [w, h] = suggestedImageSize(*scene, static_cast<int>(width.value_or(640)), ctx.options.maxImageSide);
  auto svg = writeSvg(*scene, {w, h, true});
  if (!svg) return replyError(res, {500, "cycle", svg.error().message});
  if (!missing.empty()) res.set_header("X-Hyposcope-Warning", missing.substr(0, 300));
  res.set_header("ETag", etag);
  res.set_header("Cache-Control", "no-cache");
  res.set_content(std::move(*svg), "image/svg+xml");
}

}  // namespace

void registerDriveRoutes(httplib::Server& http, ServerContext& ctx) {
  http.Get("/api/v1/drives", [&ctx](const httplib::Request& req, httplib::Response& res) { listRoute(req, res, ctx); });
  http.Get(R"(/api/v1/drives/([^/]+))",
           [&ctx](const httplib::Request& req, httplib::Response& res) { indexRoute(req, res, ctx); });
  http.Get(R"(/api/v1/drives/([^/]+)/cycles/([^/]+)/playback\.svg)",
           [&ctx](const httplib::Request& req, httplib::Response& res) { playbackRoute(req, res, ctx); });
}

}  // namespace hyposcope::server
