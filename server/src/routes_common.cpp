// Helpers every group of routes uses: JSON bodies, the locked session of a trace, steps.
#include "routes.hpp"

namespace hyposcope::server {

Checked<nlohmann::json> jsonBody(const httplib::Request& req, const ServerContext& ctx) {
  if (req.body.size() > ctx.options.maxJsonBytes) {
    return ApiError{413, "body", "the JSON body is " + std::to_string(req.body.size()) + " bytes; at most " +
                                     std::to_string(ctx.options.maxJsonBytes) + " are accepted"};
  }
  if (req.body.empty()) return nlohmann::json::object();
  auto j = nlohmann::json::parse(req.body, nullptr, false);
  if (j.is_discarded()) return badParameter("body", "the body is not valid JSON");
  if (!j.is_object()) return badParameter("body", "the body must be a JSON object");
  return j;
}

Checked<LockedSession> lockSession(ServerContext& ctx, const std::string& id) {
  auto entry = ctx.store->find(id);
  if (!entry) return entry.error();
  LockedSession s;
  s.entry = std::move(*entry);
  s.lock = std::unique_lock(s.entry->mutex);
  auto session = ctx.store->session(*s.entry);
  if (!session) return session.error();
  s.session = *session;
  return s;
}

Checked<std::uint64_t> stepOf(QueryReader& q, const DebugSession& session, const char* name) {
  const std::uint64_t size = session.size();
  const auto text = q.text(name, 40);
  if (!q.ok()) return q.error();
  if (!text) return badParameter(name, std::string("parameter '") + name + "' is required (an event index, or last)");
  if (size == 0) return ApiError{409, name, "the trace has no events yet"};
  if (*text == "last") return size - 1;
  const auto k = parseUnsigned(*text);
  if (!k) return badParameter(name, std::string("parameter '") + name + "' must be an event index or last, got '" + *text + "'");
  if (*k >= size) {
    return badParameter(name, std::string("parameter '") + name + "' is " + *text + " but the trace has " +
                                  std::to_string(size) + " events (0.." + std::to_string(size - 1) + ")" +
                                  (session.status().growing ? " so far" : ""));
  }
  return *k;
}

Checked<LockedState> lockStateAt(ServerContext& ctx, QueryReader& q, const std::string& id) {
  auto locked = lockSession(ctx, id);
  if (!locked) return locked.error();
  auto step = stepOf(q, *locked->session);
  if (!step) return step.error();
  auto state = locked->session->stateAt(*step);
  if (!state) return ApiError{500, "step", state.error().message};
  return LockedState{std::move(*locked), *step, std::move(*state)};
}

Checked<std::shared_ptr<TraceEntry>> entryOfPath(const httplib::Request& req, ServerContext& ctx) {
  QueryReader q(req, {});
  if (!q.ok()) return q.error();
  return ctx.store->find(req.matches[1]);
}

}  // namespace hyposcope::server
