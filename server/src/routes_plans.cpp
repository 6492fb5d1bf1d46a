// POST /api/v1/plans: plan a dataset's problem in a mode; the trace id comes back at once (202)
// and the plan runs on the pool. POST /api/v1/traces/{id}/cancel stops it.
#include "routes.hpp"

namespace hyposcope::server {

using nlohmann::json;

namespace {

// A body field of the wanted type, or a 400 naming it.
template <class T>
std::optional<T> field(const json& body, const char* name, bool required, std::optional<ApiError>& error) {
  if (error) return std::nullopt;
  if (!body.contains(name) || body[name].is_null()) {
    if (required) error = badParameter(name, std::string("field '") + name + "' is required");
    return std::nullopt;
  }
  const json& v = body[name];
  if constexpr (std::is_same_v<T, std::string>) {
    if (v.is_string()) return v.get<std::string>();
    error = badParameter(name, std::string("field '") + name + "' must be a string");
  } else if constexpr (std::is_integral_v<T>) {
    if (v.is_number_integer()) return v.get<T>();
    error = badParameter(name, std::string("field '") + name + "' must be an integer");
  } else {
    if (v.is_number()) return v.get<T>();
    error = badParameter(name, std::string("field '") + name + "' must be a number");
  }
  return std::nullopt;
}

Checked<PlanRequest> readPlanRequest(const json& body, ServerContext& ctx) {
  static const std::set<std::string> known{"dataset", "problem", "mode", "hypotheses", "timeLimit", "epsilon"};
  for (auto it = body.begin(); it != body.end(); ++it) {
    if (known.count(it.key()) == 0) {
      return badParameter(it.key(), "unknown field '" + it.key() +
                                        "' (known: dataset, problem, mode, hypotheses, timeLimit, epsilon)");
    }
  }
  std::optional<ApiError> error;
  const auto dataset = field<std::string>(body, "dataset", true, error);
  const auto problem = field<std::string>(body, "problem", true, error);
  const auto mode = field<std::string>(body, "mode", false, error);
  const auto hyps = field<std::int64_t>(body, "hypotheses", false, error);
  const auto timeLimit = field<double>(body, "timeLimit", false, error);
  const auto epsilon = field<double>(body, "epsilon", false, error);
  if (error) return *error;
  PlanRequest r;
  r.dataset = *dataset;
  r.problem = *problem;
  if (mode) {
    auto m = parseMode(*mode);
    if (!m) return badParameter("mode", m.error().message);
    r.mode = *m;
  }
  auto loaded = ctx.catalog->problem(*dataset, *problem);
  if (!loaded) return loaded.error();
  Problem p = **loaded;
  const auto maps = static_cast<std::int64_t>(p.world.size());
  if (hyps && (*hyps < 1 || *hyps > maps)) {
    return badParameter("hypotheses", "hypotheses must be in 1.." + std::to_string(maps) + " (the problem's maps)");
  }
  // SH plans on the newest map alone, but keeps the maps asked for in its trace's metadata, so
  // its trace and a multi-hypothesis one of the same maps can be diffed.
  const std::int64_t h = hyps.value_or(std::min<std::int64_t>(maps, 2));
  p.world = p.world.newest(static_cast<std::size_t>(h));
  p.mapPaths.resize(static_cast<std::size_t>(h));
  r.hypotheses = static_cast<std::uint32_t>(h);
  r.timeLimit = timeLimit.value_or(p.planner.timeLimit > 0 ? p.planner.timeLimit : 1.0);
  if (!(r.timeLimit > 0) || r.timeLimit > ctx.options.maxPlanSeconds) {
    char range[64];
    std::snprintf(range, sizeof range, "(0, %g]", ctx.options.maxPlanSeconds);
    return badParameter("timeLimit", std::string("timeLimit must be in ") + range + " seconds (the server's cap)");
  }
  if (epsilon) {
    if (!(*epsilon >= 1.0 && *epsilon <= 100.0)) return badParameter("epsilon", "epsilon must be in 1..100");
    p.planner.initialEpsilon = *epsilon;
  }
  p.planner.mode = r.mode;
  p.planner.timeLimit = r.timeLimit;
  r.prepared = std::make_shared<const Problem>(std::move(p));
  return r;
}

}  // namespace

void registerPlanRoutes(httplib::Server& http, ServerContext& ctx) {
  http.Post("/api/v1/plans", [&ctx](const httplib::Request& req, httplib::Response& res) {
    QueryReader q(req, {});
    if (!q.ok()) return replyError(res, q.error());
    auto body = jsonBody(req, ctx);
    if (!body) return replyError(res, body.error());
    auto request = readPlanRequest(*body, ctx);
    if (!request) return replyError(res, request.error());
    auto entry = ctx.store->addPlan(std::move(*request));
    auto position = ctx.plans->submit(entry);
    if (!position) {
      ctx.store->remove(entry->id);
      return replyError(res, position.error());
    }
    res.set_header("Location", "/api/v1/traces/" + entry->id);
    replyJson(res, {{"id", entry->id}, {"phase", "queued"}, {"position", *position},
                    {"trace", "/api/v1/traces/" + entry->id}}, 202);
  });
  http.Post(R"(/api/v1/traces/([^/]+)/cancel)", [&ctx](const httplib::Request& req, httplib::Response& res) {
    auto entry = entryOfPath(req, ctx);
    if (!entry) return replyError(res, entry.error());
    if (!(*entry)->plan) return replyError(res, {409, "trace", "trace '" + (*entry)->id + "' is not a plan"});
    ctx.plans->cancel(**entry);
    const std::lock_guard lock((*entry)->mutex);
    replyJson(res, {{"id", (*entry)->id}, {"phase", planPhaseName((*entry)->phase)}, {"cancelRequested", true}});
  });
}

}  // namespace hyposcope::server
