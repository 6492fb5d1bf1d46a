// GET /api/v1/traces/{id}/snapshot.png|svg: a step drawn with the view's panels, layers, region
// and size. The scene is built under the session's lock; the PNG is drawn by a render worker
// outside it. A step never changes once it exists, so its snapshot is cached and carries an ETag
// (the trace entry's token, the step, the view, the build) that browsers revalidate for free.
// GET /api/v1/traces/{id}/layout: where each panel of that picture lies, in pixels and metres.
#include "hyposcope/base/build_info.hpp"
#include "hyposcope/scene/svg_writer.hpp"
#include "routes.hpp"
#include "scene_views.hpp"

namespace hyposcope::server {

using nlohmann::json;

namespace {

void snapshotRoute(const httplib::Request& req, httplib::Response& res, ServerContext& ctx) {
  const bool svg = req.matches[2] == "svg";
  QueryReader q(req, {"step", HYPOSCOPE_VIEW_PARAMS});
  q.require("step");
  const auto stepText = q.text("step", 40);
  const ViewRequest view = readView(q, ctx.options.maxImageSide);
  if (!q.ok()) return replyError(res, q.error());
  auto entry = ctx.store->find(req.matches[1]);
  if (!entry) return replyError(res, entry.error());

  // A numeric step names the same pixels forever: answer from the ETag or the cache without
  // touching the session. "last" moves while a plan runs, so it is never cached.
  const bool fixedStep = *stepText != "last";
  const std::string key = (*entry)->token + "|" + *stepText + "|" + view.sceneKey() + "|" + view.sizeKey() +
                          (svg ? "|svg" : "|png");
  const std::string etag = etagOf(key + "|" + buildInfoString());
  if (fixedStep) {
    if (notModified(req, res, etag)) return;
    if (auto body = ctx.cache->get(key)) {
      setImmutable(res, etag);
      return res.set_content(body->bytes, body->contentType);
    }
  }
  auto locked = lockSession(ctx, req.matches[1]);
  if (!locked) return replyError(res, locked.error());
  auto step = stepOf(q, *locked->session);
  if (!step) return replyError(res, step.error());
  const auto sceneStart = std::chrono::steady_clock::now();
  auto built = buildView(ctx, *locked, *step, view);
  if (!built) return replyError(res, built.error());
  locked->lock.unlock();  // drawing needs only the copy
  const double sceneMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - sceneStart).count();

  std::shared_ptr<CachedBody> body;
  if (svg) {
    auto text = writeSvg(built->scene, {built->width, built->height, true});
    if (!text) return replyError(res, {500, "", text.error().message});
    body = std::make_shared<CachedBody>(CachedBody{std::move(*text), "image/svg+xml"});
  } else {
    auto png = ctx.render->submit(std::move(built->scene), built->width, built->height).get();
    if (!png) {
      const int status = png.error().kind == ErrorKind::Unsupported || png.error().kind == ErrorKind::TooLarge ? 503 : 500;
      if (status == 503) res.set_header("Retry-After", "1");
      return replyError(res, {status, "", png.error().message});
    }
    body = std::make_shared<CachedBody>(CachedBody{std::string(png->bytes.begin(), png->bytes.end()), "image/png"});
    res.set_header("Server-Timing", "scene;dur=" + std::to_string(sceneMs) + ", queue;dur=" + std::to_string(png->timing.queueMs) +
                                        ", render;dur=" + std::to_string(png->timing.renderMs) +
                                        ", encode;dur=" + std::to_string(png->timing.encodeMs));
  }
  res.set_header("X-Hyposcope-Step", std::to_string(*step));
  if (fixedStep) {
    ctx.cache->put(key, body);
    setImmutable(res, etag);
  } else {
    setNoStore(res);
  }
  res.set_content(body->bytes, body->contentType);
}

json layoutJson(const BuiltView& v) {
  json panels = json::array();
  const auto layouts = layoutPanels(v.scene, v.width, v.height);
  for (std::size_t i = 0; i < layouts.size(); ++i) {
    const PanelLayout& l = layouts[i];
    panels.push_back({{"index", i},
                      {"title", i < v.scene.panels.size() ? v.scene.panels[i].title : std::string()},
                      {"viewport", {l.viewport.x, l.viewport.y, l.viewport.width, l.viewport.height}},
                      {"region", {l.region.minX, l.region.minY, l.region.maxX, l.region.maxY}},
                      {"scale", l.transform.scale},
                      {"offset", {l.transform.offsetX, l.transform.offsetY}}});
  }
  json layers = json::array();
  if (!v.scene.panels.empty()) {
    for (const Layer& l : v.scene.panels.front().layers) layers.push_back({{"path", l.path}, {"visible", l.visible}});
  }
  return {{"width", v.width}, {"height", v.height}, {"panels", panels}, {"layers", layers}};
}

void layoutRoute(const httplib::Request& req, httplib::Response& res, ServerContext& ctx) {
  QueryReader q(req, {"step", HYPOSCOPE_VIEW_PARAMS});
  q.require("step");
  const ViewRequest view = readView(q, ctx.options.maxImageSide);
  if (!q.ok()) return replyError(res, q.error());
  auto lv = lockAndBuildView(ctx, q, req.matches[1], view);
  if (!lv) return replyError(res, lv.error());
  json j = layoutJson(lv->built);
  j["step"] = lv->step;
  replyJson(res, j);
}

}  // namespace

void registerSnapshotRoutes(httplib::Server& http, ServerContext& ctx) {
  http.Get(R"(/api/v1/traces/([^/]+)/snapshot\.(png|svg))",
           [&ctx](const httplib::Request& req, httplib::Response& res) { snapshotRoute(req, res, ctx); });
  http.Get(R"(/api/v1/traces/([^/]+)/layout)",
           [&ctx](const httplib::Request& req, httplib::Response& res) { layoutRoute(req, res, ctx); });
}

}  // namespace hyposcope::server
