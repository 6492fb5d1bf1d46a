// Datasets, their problems, each map as a PNG, and the paper's comparison figure of a problem
// planned in several modes.
#include "hyposcope/base/build_info.hpp"
#include "hyposcope/bench/benchmark.hpp"
#include "hyposcope/scene/svg_writer.hpp"
#include "hyposcope/session/debug_session.hpp"
#include "routes.hpp"
#include "view_params.hpp"

namespace hyposcope::server {

using nlohmann::json;

namespace {

constexpr const char* kProblemPath = R"(/api/v1/datasets/([^/]+)/problems/([^/]+))";

void replyBody(const httplib::Request& req, httplib::Response& res, const CachedBody& body, const std::string& etag) {
  if (notModified(req, res, etag)) return;
  setImmutable(res, etag);
  res.set_content(body.bytes, body.contentType);
}

void mapRoute(const httplib::Request& req, httplib::Response& res, ServerContext& ctx) {
  QueryReader q(req, {});
  if (!q.ok()) return replyError(res, q.error());
  auto problem = ctx.catalog->problem(req.matches[1], req.matches[2]);
  if (!problem) return replyError(res, problem.error());
  const auto h = parseUnsigned(req.matches[3].str());
  if (!h || *h >= (*problem)->world.size()) {
    return replyError(res, notFound("map", "problem '" + req.matches[2].str() + "' has maps 0.." +
                                               std::to_string((*problem)->world.size() - 1)));
  }
  const std::string key = "map|" + req.matches[1].str() + "|" + req.matches[2].str() + "|" + std::to_string(*h);
  const std::string etag = etagOf(key + "|" + buildInfoString());
  if (notModified(req, res, etag)) return;
  auto body = ctx.cache->get(key);
  if (!body) {
    auto png = mapPng(**problem, *h);
    if (!png) return replyError(res, {500, "map", png.error().message});
    body = std::make_shared<CachedBody>(CachedBody{std::string(png->begin(), png->end()), "image/png"});
    ctx.cache->put(key, body);
  }
  replyBody(req, res, *body, etag);
}

// A figure request: which modes, how many maps, how long each may plan.
struct FigureRequest {
  std::vector<Mode> modes;
  std::optional<std::size_t> hypotheses;
  double timeLimit = 1.0;
};

void figureRoute(const httplib::Request& req, httplib::Response& res, ServerContext& ctx) {
  const bool svg = req.matches[3] == "svg";
  QueryReader q(req, {"modes", "hypotheses", "timeLimit", "size", "width", "palette"});
  FigureRequest f;
  if (auto m = q.text("modes", 100)) {
    auto modes = parseModeList(*m);
    if (!modes) q.fail(badParameter("modes", modes.error().message));
    else f.modes = *modes;
  } else {
    f.modes = {Mode::SH, Mode::VEH, Mode::GEGRH};
  }
  const auto hyps = q.integer("hypotheses", 1, static_cast<std::int64_t>(kMaxHypotheses));
  f.timeLimit = q.number("timeLimit", 0.05, std::min(5.0, ctx.options.maxPlanSeconds)).value_or(1.0);
  ViewRequest view = readView(q, ctx.options.maxImageSide);
  if (!q.ok()) return replyError(res, q.error());
  auto problem = ctx.catalog->problem(req.matches[1], req.matches[2]);
  if (!problem) return replyError(res, problem.error());
  Problem p = **problem;
  if (hyps) {
    if (static_cast<std::size_t>(*hyps) > p.world.size()) {
      return replyError(res, badParameter("hypotheses", "the problem has " + std::to_string(p.world.size()) + " maps"));
    }
    p.world = p.world.newest(static_cast<std::size_t>(*hyps));
    p.mapPaths.resize(static_cast<std::size_t>(*hyps));
  }
  p.planner.timeLimit = f.timeLimit;
  std::string modesKey;
  for (Mode m : f.modes) modesKey += std::string(modeName(m)) + ",";
  const std::string key = "figure|" + req.matches[1].str() + "|" + req.matches[2].str() + "|" + modesKey + "|" +
                          std::to_string(p.world.size()) + "|" + std::to_string(f.timeLimit) + "|" + view.sizeKey() +
                          "|" + view.palette + (svg ? "|svg" : "|png");
  const std::string etag = etagOf(key + "|" + buildInfoString());
  if (notModified(req, res, etag)) return;
  if (auto body = ctx.cache->get(key)) return replyBody(req, res, *body, etag);
  // Planning several modes is a plan's worth of work: it takes a plan worker's share.
  if (ctx.figuresRunning.fetch_add(1) >= ctx.options.planWorkers) {
    ctx.figuresRunning.fetch_sub(1);
    return replyError(res, {429, "", "comparison figures are being planned already; retry shortly"});
  }
  const auto runs = planModes(p, f.modes);
  ctx.figuresRunning.fetch_sub(1);
  const Scene scene = comparisonFigure(p, runs, view.options.palette);
  const auto [w, h] = imageSize(view, scene, ctx.options.maxImageSide);
  std::shared_ptr<CachedBody> body;
  if (svg) {
    auto text = writeSvg(scene, {w, h, true});
    if (!text) return replyError(res, {500, "", text.error().message});
    body = std::make_shared<CachedBody>(CachedBody{std::move(*text), "image/svg+xml"});
  } else {
    auto png = ctx.render->submit(scene, w, h).get();
    if (!png) return replyError(res, {png.error().kind == ErrorKind::Unsupported ? 503 : 500, "", png.error().message});
    body = std::make_shared<CachedBody>(CachedBody{std::string(png->bytes.begin(), png->bytes.end()), "image/png"});
  }
  ctx.cache->put(key, body);
  replyBody(req, res, *body, etag);
}

}  // namespace

void registerDatasetRoutes(httplib::Server& http, ServerContext& ctx) {
  http.Get("/api/v1/datasets", [&ctx](const httplib::Request& req, httplib::Response& res) {
    QueryReader q(req, {});
    if (!q.ok()) return replyError(res, q.error());
    json list = json::array();
    for (const auto& d : ctx.catalog->datasets()) list.push_back(ctx.catalog->datasetJson(d));
    replyJson(res, {{"datasets", list}});
  });
  http.Get(R"(/api/v1/datasets/([^/]+))", [&ctx](const httplib::Request& req, httplib::Response& res) {
    QueryReader q(req, {});
    if (!q.ok()) return replyError(res, q.error());
    auto d = ctx.catalog->dataset(req.matches[1]);
    if (!d) return replyError(res, d.error());
    replyJson(res, ctx.catalog->datasetJson(**d));
  });
  http.Get(kProblemPath, [&ctx](const httplib::Request& req, httplib::Response& res) {
    QueryReader q(req, {});
    if (!q.ok()) return replyError(res, q.error());
    auto p = ctx.catalog->problem(req.matches[1], req.matches[2]);
    if (!p) return replyError(res, p.error());
    replyJson(res, DatasetCatalog::problemJson(req.matches[1], req.matches[2], **p));
  });
  http.Get(std::string(kProblemPath) + R"(/maps/([^/]+)\.png)",
           [&ctx](const httplib::Request& req, httplib::Response& res) { mapRoute(req, res, ctx); });
  http.Get(std::string(kProblemPath) + R"(/figure\.(png|svg))",
           [&ctx](const httplib::Request& req, httplib::Response& res) { figureRoute(req, res, ctx); });
}

}  // namespace hyposcope::server
