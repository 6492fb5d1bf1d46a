// Traces: list, upload (streamed to disk, size-capped), info, download, events in a range with
// kind filters, bookmarks, and the diff of two traces.
#include <cstdio>
#include <fstream>

#include "hyposcope/scene/view_spec.hpp"
#include "hyposcope/trace/trace_json.hpp"
#include "routes.hpp"

namespace hyposcope::server {

using nlohmann::json;

namespace {

constexpr std::uint64_t kMaxEventsPerRequest = 5000;

json resultJson(const SolveResult& r) {
  return {{"status", solveStatusName(r.status)}, {"message", r.message}, {"solved", hasSolution(r.status)},
          {"pathDuration", r.pathDuration}, {"searchCost", r.searchCost}, {"epsilon", r.epsilon},
          {"planningTime", r.stats.planningTime}, {"expansions", r.stats.expansions}, {"reroutes", r.stats.reroutes},
          {"revisions", r.stats.revisions}, {"iterations", r.stats.iterations}};
}

json infoJson(ServerContext& ctx, TraceEntry& e, DebugSession* s) {
  json j = entryJson(e);
  if (e.phase == PlanPhase::Queued) j["position"] = ctx.plans->positionOf(e);
  if (s == nullptr) return j;
  const SessionStatus st = s->status();
  j["summary"] = traceSummaryJson(s->trace());
  j["result"] = st.result ? resultJson(*st.result) : json(nullptr);
  j["error"] = st.error ? json(st.error->message) : json(nullptr);
  j["problemError"] = s->problemError() ? json(s->problemError()->message) : json(nullptr);
  j["canRender"] = s->sceneSource() != nullptr;
  // The panels a snapshot shows by default, and every layer kind present in this trace's scenes.
  j["defaultPanels"] = isMultiHypothesis(s->mode()) ? formatPanels([&] {
    std::vector<ScenePanelSpec> p;
    for (std::uint32_t h = 0; h < std::min<std::uint32_t>(3, s->hypothesisCount()); ++h) p.push_back({{h}, {}});
    return p;
  }()) : std::string("0");
  json bookmarks = json::array();
  for (const auto& b : s->bookmarks()) bookmarks.push_back({{"name", b.name}, {"event", b.eventIndex}});
  j["bookmarks"] = bookmarks;
  return j;
}

void listRoute(const httplib::Request& req, httplib::Response& res, ServerContext& ctx) {
  QueryReader q(req, {});
  if (!q.ok()) return replyError(res, q.error());
  json list = json::array();
  for (auto& e : ctx.store->list()) {
    const std::lock_guard lock(e->mutex);
    list.push_back(entryJson(*e));
  }
  setNoStore(res);
  replyJson(res, {{"traces", list}});
}

void infoRoute(const httplib::Request& req, httplib::Response& res, ServerContext& ctx) {
  auto entry = entryOfPath(req, ctx);
  if (!entry) return replyError(res, entry.error());
  TraceEntry& e = **entry;
  const std::lock_guard lock(e.mutex);
  DebugSession* s = nullptr;
  if (e.phase != PlanPhase::Queued && !(e.phase == PlanPhase::Cancelled && !e.session && !std::filesystem::exists(e.file))) {
    auto opened = ctx.store->session(e);
    if (!opened && opened.error().status != 409) return replyError(res, opened.error());
    if (opened) s = *opened;
  }
  setNoStore(res);
  replyJson(res, infoJson(ctx, e, s));
}

void uploadRoute(const httplib::Request& req, httplib::Response& res, const httplib::ContentReader& reader,
                 ServerContext& ctx) {
  QueryReader q(req, {"name"});
  const std::string name = q.text("name", 80).value_or("upload");
  if (!q.ok()) return replyError(res, q.error());
  if (req.is_multipart_form_data()) {
    return replyError(res, badParameter("body", "send the trace file as the raw body (Content-Type: application/octet-stream)"));
  }
  const auto temp = ctx.store->temporaryPath();
  std::ofstream out(temp, std::ios::binary);
  std::size_t received = 0;
  bool tooLarge = false;
  const bool complete = reader([&](const char* data, std::size_t length) {
    received += length;
    if (received > ctx.options.maxUploadBytes) {
      tooLarge = true;
      return false;
    }
    out.write(data, static_cast<std::streamsize>(length));
    return static_cast<bool>(out);
  });
  out.close();
  std::error_code ec;
  // httplib stops reading a body beyond its payload limit itself, and says so with 413.
  if (tooLarge || (!complete && res.status == 413)) {
    std::filesystem::remove(temp, ec);
    return replyError(res, {413, "body", "the upload is larger than " + std::to_string(ctx.options.maxUploadBytes) + " bytes"});
  }
  if (!complete) {
    std::filesystem::remove(temp, ec);
    return replyError(res, badParameter("body", "the upload ended before its Content-Length"));
  }
  if (!out) {
    std::filesystem::remove(temp, ec);
    return replyError(res, {500, "body", "cannot write the upload to the traces folder"});
  }
  auto entry = ctx.store->addUpload(temp, name);
  if (!entry) return replyError(res, entry.error());
  const std::lock_guard lock((*entry)->mutex);
  res.set_header("Location", "/api/v1/traces/" + (*entry)->id);
  replyJson(res, entryJson(**entry), 201);
}

void fileRoute(const httplib::Request& req, httplib::Response& res, ServerContext& ctx) {
  auto entry = entryOfPath(req, ctx);
  if (!entry) return replyError(res, entry.error());
  TraceEntry& e = **entry;
  {
    const std::lock_guard lock(e.mutex);
    if (e.phase == PlanPhase::Queued || e.phase == PlanPhase::Planning) {
      return replyError(res, {409, "trace", "trace '" + e.id + "' is still being planned; download it once it has ended"});
    }
  }
  std::error_code ec;
  const auto size = std::filesystem::file_size(e.file, ec);
  if (ec) return replyError(res, {409, "trace", "trace '" + e.id + "' has no file"});
  auto in = std::make_shared<std::ifstream>(e.file, std::ios::binary);
  if (!*in) return replyError(res, {409, "trace", "trace '" + e.id + "' has no file"});
  // Once open, a file deleted meanwhile is still read whole; one cut short ends the response
  // early (the connection closes before its Content-Length, which a client sees as an error).
  res.set_header("Content-Disposition", "attachment; filename=\"" + e.id + kTraceExtension + "\"");
  res.set_content_provider(size, "application/octet-stream",
                           [in](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
                             std::vector<char> buf(std::min<std::size_t>(length, 1 << 16));
                             in->seekg(static_cast<std::streamoff>(offset));
                             in->read(buf.data(), static_cast<std::streamsize>(buf.size()));
                             const auto got = static_cast<std::size_t>(in->gcount());
                             if (got == 0) return false;
                             sink.write(buf.data(), got);
                             return true;
                           });
}

void eventsRoute(const httplib::Request& req, httplib::Response& res, ServerContext& ctx) {
  QueryReader q(req, {"from", "to", "kinds", "limit", "order"});
  const auto from = q.unsignedInt("from", UINT64_MAX);
  const auto to = q.unsignedInt("to", UINT64_MAX);
  const auto limit = q.unsignedInt("limit", kMaxEventsPerRequest).value_or(200);
  const bool descending = q.choice("order", {"asc", "desc"}).value_or("asc") == "desc";
  std::bitset<kEventKindCount> kinds;
  kinds.set();
  if (auto k = q.text("kinds", 1000)) {
    auto parsed = parseEventKinds(*k);
    if (!parsed) q.fail(badParameter("kinds", parsed.error().message));
    else kinds = *parsed;
  }
  if (!q.ok()) return replyError(res, q.error());
  auto locked = lockSession(ctx, req.matches[1]);
  if (!locked) return replyError(res, locked.error());
  const Trace& t = locked->session->trace();
  const std::uint64_t size = locked->session->size();
  const std::uint64_t lo = std::min(from.value_or(0), size);
  const std::uint64_t hi = std::min(to.value_or(size), size);
  json events = json::array();
  std::optional<std::uint64_t> more;
  auto take = [&](std::uint64_t i) {
    const Event& e = t.at(i);
    if (!kinds.test(e.payload.index())) return true;
    if (events.size() >= limit) {
      more = i;
      return false;
    }
    json j = eventToJson(e);
    j["index"] = i;
    events.push_back(std::move(j));
    return true;
  };
  if (descending) {
    for (std::uint64_t i = hi; i > lo && take(i - 1); --i) {}
  } else {
    for (std::uint64_t i = lo; i < hi && take(i); ++i) {}
  }
  setNoStore(res);
  replyJson(res, {{"from", lo}, {"to", hi}, {"order", descending ? "desc" : "asc"}, {"events", events},
                  {"total", size}, {"growing", locked->session->status().growing},
                  {"more", more ? json(*more) : json(nullptr)}});
}

void bookmarkRoute(const httplib::Request& req, httplib::Response& res, ServerContext& ctx) {
  QueryReader q(req, {});
  if (!q.ok()) return replyError(res, q.error());
  auto body = jsonBody(req, ctx);
  if (!body) return replyError(res, body.error());
  const json& b = *body;
  if (!b.contains("name") || !b["name"].is_string() || b["name"].get<std::string>().empty() ||
      b["name"].get<std::string>().size() > 200) {
    return replyError(res, badParameter("name", "field 'name' must be a string of 1..200 characters"));
  }
  if (!b.contains("event") || !b["event"].is_number_unsigned()) {
    return replyError(res, badParameter("event", "field 'event' must be an event index"));
  }
  auto locked = lockSession(ctx, req.matches[1]);
  if (!locked) return replyError(res, locked.error());
  const auto event = b["event"].get<std::uint64_t>();
  if (event >= locked->session->size()) {
    return replyError(res, badParameter("event", "event " + std::to_string(event) + " is beyond the trace's " +
                                                     std::to_string(locked->session->size()) + " events"));
  }
  if (auto r = locked->session->setBookmark(b["name"].get<std::string>(), event); !r) {
    std::error_code ec;
    const bool fileGone = !std::filesystem::exists(locked->entry->file, ec);
    return replyError(res, {fileGone ? 409 : 500, fileGone ? "trace" : "",
                            "cannot save the bookmark: " + (fileGone ? "the trace's file is gone" : r.error().message)});
  }
  json list = json::array();
  for (const auto& bm : locked->session->bookmarks()) list.push_back({{"name", bm.name}, {"event", bm.eventIndex}});
  replyJson(res, {{"bookmarks", list}}, 201);
}

void diffRoute(const httplib::Request& req, httplib::Response& res, ServerContext& ctx) {
  QueryReader q(req, {"a", "b"});
  q.require("a");
  q.require("b");
  const auto a = q.text("a", 100);
  const auto b = q.text("b", 100);
  if (!q.ok()) return replyError(res, q.error());
  if (*a == *b) return replyError(res, badParameter("b", "a and b name the same trace"));
  // Both locks, always in id order, so two diffs of the same pair cannot deadlock.
  const bool aFirst = *a < *b;
  auto first = lockSession(ctx, aFirst ? *a : *b);
  if (!first) {
    ApiError e = first.error();
    if (e.parameter == "trace") e.parameter = aFirst ? "a" : "b";
    return replyError(res, e);
  }
  auto second = lockSession(ctx, aFirst ? *b : *a);
  if (!second) {
    ApiError e = second.error();
    if (e.parameter == "trace") e.parameter = aFirst ? "b" : "a";
    return replyError(res, e);
  }
  const Trace& ta = (aFirst ? first : second)->session->trace();
  const Trace& tb = (aFirst ? second : first)->session->trace();
  auto diff = diffTraces(ta, tb);
  if (!diff) return replyError(res, badParameter("b", diff.error().message));
  json j = diffToJson(*diff);
  j["a"]["trace"] = *a;
  j["b"]["trace"] = *b;
  setNoStore(res);
  replyJson(res, j);
}

}  // namespace

void registerTraceRoutes(httplib::Server& http, ServerContext& ctx) {
  http.Get("/api/v1/traces", [&ctx](const httplib::Request& req, httplib::Response& res) { listRoute(req, res, ctx); });
  http.Post("/api/v1/traces", [&ctx](const httplib::Request& req, httplib::Response& res,
                                     const httplib::ContentReader& reader) { uploadRoute(req, res, reader, ctx); });
  http.Get(R"(/api/v1/traces/([^/]+))", [&ctx](const httplib::Request& req, httplib::Response& res) { infoRoute(req, res, ctx); });
  http.Get(R"(/api/v1/traces/([^/]+)/file)", [&ctx](const httplib::Request& req, httplib::Response& res) { fileRoute(req, res, ctx); });
  http.Get(R"(/api/v1/traces/([^/]+)/events)", [&ctx](const httplib::Request& req, httplib::Response& res) { eventsRoute(req, res, ctx); });
  http.Post(R"(/api/v1/traces/([^/]+)/bookmarks)", [&ctx](const httplib::Request& req, httplib::Response& res) { bookmarkRoute(req, res, ctx); });
  http.Get("/api/v1/diff", [&ctx](const httplib::Request& req, httplib::Response& res) { diffRoute(req, res, ctx); });
}

}  // namespace hyposcope::server
