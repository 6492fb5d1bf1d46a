// A dataset's benchmark: its status and results, the two box plots as SVG, and a small run on
// request (bounded: a few problems, a short time limit per run, one run at a time).
#include "hyposcope/bench/benchmark.hpp"
#include "routes.hpp"

namespace hyposcope::server {

using nlohmann::json;

namespace {

Checked<BenchRequest> readBenchRequest(const json& body, const ServerContext& ctx) {
  BenchRequest r;
  r.settings.modes = {Mode::SH, Mode::VEH, Mode::GEGRH};
  r.settings.hypotheses = {2};
  r.settings.timeLimit = 0.5;
  for (auto it = body.begin(); it != body.end(); ++it) {
    const std::string& k = it.key();
    const json& v = it.value();
    if (k == "modes") {
      if (!v.is_string()) return badParameter("modes", "field 'modes' must be a string like \"sh,veh,gegrh\"");
      auto m = parseModeList(v.get<std::string>());
      if (!m) return badParameter("modes", m.error().message);
      r.settings.modes = *m;
    } else if (k == "hypotheses") {
      if (!v.is_string()) return badParameter("hypotheses", "field 'hypotheses' must be a string like \"2,3\"");
      auto h = parseHypothesisList(v.get<std::string>());
      if (!h) return badParameter("hypotheses", h.error().message);
      r.settings.hypotheses = *h;
    } else if (k == "timeLimit") {
      if (!v.is_number() || v.get<double>() <= 0 || v.get<double>() > 2.0) {
        return badParameter("timeLimit", "field 'timeLimit' must be a number in (0, 2] seconds per run");
      }
      r.settings.timeLimit = v.get<double>();
    } else if (k == "problems") {
      if (!v.is_number_unsigned() || v.get<std::size_t>() < 1 || v.get<std::size_t>() > ctx.options.benchMaxProblems) {
        return badParameter("problems", "field 'problems' must be an integer in 1.." + std::to_string(ctx.options.benchMaxProblems));
      }
      r.problems = v.get<std::size_t>();
    } else {
      return badParameter(k, "unknown field '" + k + "' (known: modes, hypotheses, timeLimit, problems)");
    }
  }
  return r;
}

}  // namespace

void registerBenchRoutes(httplib::Server& http, ServerContext& ctx) {
  http.Get(R"(/api/v1/datasets/([^/]+)/bench)", [&ctx](const httplib::Request& req, httplib::Response& res) {
    QueryReader q(req, {});
    if (!q.ok()) return replyError(res, q.error());
    auto d = ctx.catalog->dataset(req.matches[1]);
    if (!d) return replyError(res, d.error());
    setNoStore(res);
    replyJson(res, ctx.bench->status(**d));
  });
  http.Get(R"(/api/v1/datasets/([^/]+)/bench/(box_path_duration|box_planning_time)\.svg)",
           [&ctx](const httplib::Request& req, httplib::Response& res) {
             QueryReader q(req, {});
             if (!q.ok()) return replyError(res, q.error());
             auto d = ctx.catalog->dataset(req.matches[1]);
             if (!d) return replyError(res, d.error());
             const auto results = ctx.bench->results(**d);
             if (!results) {
               return replyError(res, notFound("dataset", "no benchmark results for '" + req.matches[1].str() +
                                                              "' yet; POST /api/v1/datasets/" + req.matches[1].str() + "/bench"));
             }
             const auto metric = req.matches[2] == "box_path_duration" ? BoxPlotMetric::PathDuration : BoxPlotMetric::PlanningTime;
             setNoStore(res);
             res.set_content(benchBoxPlotSvg(*results, metric), "image/svg+xml");
           });
  http.Post(R"(/api/v1/datasets/([^/]+)/bench)", [&ctx](const httplib::Request& req, httplib::Response& res) {
    QueryReader q(req, {});
    if (!q.ok()) return replyError(res, q.error());
    auto d = ctx.catalog->dataset(req.matches[1]);
    if (!d) return replyError(res, d.error());
    auto body = jsonBody(req, ctx);
    if (!body) return replyError(res, body.error());
    auto request = readBenchRequest(*body, ctx);
    if (!request) return replyError(res, request.error());
    auto started = ctx.bench->start(**d, *request);
    if (!started) return replyError(res, started.error());
    replyJson(res, *started, 202);
  });
}

}  // namespace hyposcope::server
