// The state at a step (with each hypothesis's path), one node's record, picking a node under a
// pixel of a snapshot, and navigation: the next or previous event of a kind, step over / into /
// out of a reroute, the next breakpoint hit.
#include "hyposcope/session/breakpoints.hpp"
#include "hyposcope/trace/trace_json.hpp"
#include "routes.hpp"
#include "scene_views.hpp"

namespace hyposcope::server {

using nlohmann::json;

namespace {

json poseJson(const TrajectoryPose& p) { return {p.x, p.y}; }

json hypothesisPathsJson(const TraceState& s, const SceneSource* source) {
  json paths = json::array();
  for (std::uint32_t h = 0; h < s.hypothesisCount(); ++h) {
    const auto path = s.hypothesisPath(h);
    if (!path) {
      paths.push_back(nullptr);
      continue;
    }
    json points = json::array();
    if (source != nullptr) {
      for (NodeId n : path->prefix) {
        const ReplayNode node = s.node(n, 0);
        if (!node.stateKnown) continue;
        const Point2 p = source->position(node.state);
        points.push_back({p.x, p.y});
      }
      for (const auto& pose : path->reroute) points.push_back(poseJson(pose));
    }
    paths.push_back({{"hypothesis", h}, {"prefix", path->prefix}, {"rerouted", path->rerouted},
                     {"failed", path->failed}, {"reroutePoses", path->reroute.size()}, {"points", points}});
  }
  return paths;
}

void stateRoute(const httplib::Request& req, httplib::Response& res, ServerContext& ctx) {
  QueryReader q(req, {"step", "open", "allNodes"});
  q.require("step");
  StateJsonOptions options;
  options.openLimit = q.unsignedInt("open", 10000).value_or(50);
  options.allNodes = q.flag("allNodes").value_or(false);
  if (!q.ok()) return replyError(res, q.error());
  auto at = lockStateAt(ctx, q, req.matches[1]);
  if (!at) return replyError(res, at.error());
  const DebugSession& session = *at->locked.session;
  json j = stateToJson(at->state, options);
  j["hypothesisPaths"] = hypothesisPathsJson(at->state, session.sceneSource().get());
  j["eventJson"] = eventToJson(at->state.event());
  j["events"] = session.size();
  j["growing"] = session.status().growing;
  replyJson(res, j);
}

// "412" or "412@3" (node 412 of context 3).
std::optional<std::pair<NodeId, ContextId>> parseNodeRef(const std::string& text) {
  const auto at = text.find('@');
  const auto n = parseUnsigned(text.substr(0, at));
  const auto c = at == std::string::npos ? std::optional<std::uint64_t>(0) : parseUnsigned(text.substr(at + 1));
  if (!n || !c || *n > UINT32_MAX || *c > UINT32_MAX) return std::nullopt;
  return std::pair{static_cast<NodeId>(*n), static_cast<ContextId>(*c)};
}

json nodeDetails(const DebugSession& session, const TraceState& s, NodeId n, ContextId c) {
  json j = replayNodeToJson(s.node(n, c));
  j["context"] = c;
  j["pathTo"] = s.pathTo(n, c);
  if (auto source = session.sceneSource(); source && s.node(n, c).stateKnown) {
    const Point2 p = source->position(s.node(n, c).state);
    j["world"] = {p.x, p.y};
  }
  const auto next = session.nextTouchingNode(s.step(), n, c);
  const auto prev = session.previousTouchingNode(s.step(), n, c);
  j["nextEvent"] = next ? json(*next) : json(nullptr);
  j["previousEvent"] = prev ? json(*prev) : json(nullptr);
  return j;
}

void nodeRoute(const httplib::Request& req, httplib::Response& res, ServerContext& ctx) {
  QueryReader q(req, {"step", "context"});
  q.require("step");
  const auto context = q.unsignedInt("context", UINT32_MAX).value_or(0);
  if (!q.ok()) return replyError(res, q.error());
  const auto node = parseUnsigned(req.matches[2].str());
  if (!node || *node > UINT32_MAX) return replyError(res, notFound("node", "no node '" + req.matches[2].str() + "'"));
  auto at = lockStateAt(ctx, q, req.matches[1]);
  if (!at) return replyError(res, at.error());
  const TraceState& state = at->state;
  const auto c = static_cast<ContextId>(context);
  if (!state.hasContext(c)) return replyError(res, notFound("context", "context " + std::to_string(c) + " is not active at this step"));
  if (*node >= state.nodeCount(c)) {
    return replyError(res, notFound("node", "node " + std::to_string(*node) + " does not exist at step " +
                                                std::to_string(at->step) + " (" + std::to_string(state.nodeCount(c)) + " nodes)"));
  }
  replyJson(res, nodeDetails(*at->locked.session, state, static_cast<NodeId>(*node), c));
}

void pickRoute(const httplib::Request& req, httplib::Response& res, ServerContext& ctx) {
  QueryReader q(req, {"step", "px", "py", "context", HYPOSCOPE_VIEW_PARAMS});
  q.require("step");
  q.require("px");
  q.require("py");
  const double side = ctx.options.maxImageSide;
  const auto px = q.number("px", 0, side);
  const auto py = q.number("py", 0, side);
  const auto context = q.unsignedInt("context", UINT32_MAX).value_or(0);
  const ViewRequest view = readView(q, ctx.options.maxImageSide);
  if (!q.ok()) return replyError(res, q.error());
  auto lv = lockAndBuildView(ctx, q, req.matches[1], view);
  if (!lv) return replyError(res, lv.error());
  const BuiltView& built = lv->built;
  DebugSession* session = lv->locked.session;
  const std::uint64_t step = lv->step;
  const auto layouts = layoutPanels(built.scene, built.width, built.height);
  json j = {{"step", step}, {"panel", nullptr}, {"world", nullptr}, {"cell", nullptr}, {"node", nullptr}};
  for (std::size_t i = 0; i < layouts.size(); ++i) {
    if (!layouts[i].viewport.contains(*px, *py)) continue;
    const Point2 w = layouts[i].transform.toWorld(*px, *py);
    j["panel"] = i;
    j["world"] = {w.x, w.y};
    if (auto cell = session->cellAt(w)) j["cell"] = {cell->x, cell->y};
    PickOptions pick;
    pick.context = static_cast<ContextId>(context);
    // Within 12 pixels of the click, however far that is in metres at this zoom.
    pick.maxDistance = std::max(0.5, 12.0 / std::max(1e-9, layouts[i].transform.scale));
    if (auto n = session->nodeNear(step, w, pick)) {
      auto state = session->stateAt(step);
      if (state) j["node"] = nodeDetails(*session, *state, *n, pick.context);
    }
    break;
  }
  replyJson(res, j);
}

// The previous event of k's context: a nested reroute is skipped whole, back to its start.
std::optional<std::uint64_t> stepOverBack(const DebugSession& s, std::uint64_t k) {
  const Trace& t = s.trace();
  const ContextId c = t.at(k).context;
  const TraceContext* own = t.context(c);
  // A reroute's events all lie after its reroute_started (an event of the parent context).
  const std::uint64_t floor = own != nullptr && c != 0 ? own->begin : 0;
  std::uint64_t j = k;
  while (j > floor) {
    --j;
    const Event& e = t.at(j);
    const ContextId cj = e.context;
    if (cj == c) {
      // A reroute is skipped whole: from after its reroute_finished, back to its reroute_started.
      if (const auto* f = std::get_if<RerouteFinished>(&e.payload)) {
        if (const TraceContext* r = t.context(f->rerouteContext); r != nullptr && r->begin < j) return r->begin;
      }
      return j;
    }
    // An event of a reroute nested in c's span: jump to just after its reroute_started.
    if (const TraceContext* tc = t.context(cj); tc != nullptr && tc->begin > floor && tc->begin < j) j = tc->begin + 1;
  }
  return std::nullopt;
}

Checked<std::vector<Breakpoint>> breakpointList(const std::string& text) {
  std::vector<Breakpoint> list;
  for (const auto& item : splitList(text, ';')) {
    auto b = parseBreakpoint(item);
    if (!b) return badParameter("breakpoints", b.error().message);
    list.push_back(*b);
  }
  if (list.empty()) return badParameter("breakpoints", "give at least one breakpoint (kind:graph_revised;f>25)");
  return list;
}

void navigateRoute(const httplib::Request& req, httplib::Response& res, ServerContext& ctx) {
  QueryReader q(req, {"from", "op", "kind", "breakpoints", "node", "cell"});
  q.require("from");
  q.require("op");
  const auto op = q.choice("op", {"next", "previous", "first", "last", "next_kind", "previous_kind", "step_over",
                                  "step_over_back", "step_into", "step_out", "next_breakpoint", "previous_breakpoint",
                                  "next_node", "previous_node", "next_cell", "previous_cell"});
  std::optional<EventKind> kind;
  if (auto k = q.text("kind", 60)) {
    kind = parseEventKind(*k);
    if (!kind) q.fail(badParameter("kind", "unknown event kind '" + *k + "'"));
  }
  const auto bpText = q.text("breakpoints", 2000);
  const auto nodeText = q.text("node", 40);
  const auto cellText = q.text("cell", 40);
  if (!q.ok()) return replyError(res, q.error());
  auto locked = lockSession(ctx, req.matches[1]);
  if (!locked) return replyError(res, locked.error());
  const DebugSession& s = *locked->session;
  auto from = stepOf(q, s, "from");
  if (!from) return replyError(res, from.error());
  const std::uint64_t k = *from, size = s.size();
  std::optional<std::uint64_t> to;
  json extra = json::object();
  const std::string& o = *op;
  if (o == "next") to = k + 1 < size ? std::optional(k + 1) : std::nullopt;
  else if (o == "previous") to = k > 0 ? std::optional(k - 1) : std::nullopt;
  else if (o == "first") to = 0;
  else if (o == "last") to = size - 1;
  else if (o == "next_kind" || o == "previous_kind") {
    if (!kind) return replyError(res, badParameter("kind", "op " + o + " needs kind"));
    to = o == "next_kind" ? s.next(*kind, k) : s.previous(*kind, k);
  } else if (o == "step_over") to = s.stepOver(k);
  else if (o == "step_over_back") to = stepOverBack(s, k);
  else if (o == "step_into") to = s.stepInto(k);
  else if (o == "step_out") to = s.stepOut(k);
  else if (o == "next_breakpoint" || o == "previous_breakpoint") {
    if (!bpText) return replyError(res, badParameter("breakpoints", "op " + o + " needs breakpoints"));
    auto list = breakpointList(*bpText);
    if (!list) return replyError(res, list.error());
    if (auto hit = findBreakpoint(s, k, *list, o == "next_breakpoint")) {
      to = hit->event;
      extra["breakpoint"] = hit->breakpoint;
      extra["description"] = describe((*list)[hit->breakpoint]);
    }
  } else if (o == "next_node" || o == "previous_node") {
    const auto ref = nodeText ? parseNodeRef(*nodeText) : std::nullopt;
    if (!ref) return replyError(res, badParameter("node", "op " + o + " needs node=N or node=N@CONTEXT"));
    to = o == "next_node" ? s.nextTouchingNode(k, ref->first, ref->second) : s.previousTouchingNode(k, ref->first, ref->second);
  } else {
    const auto parts = cellText ? splitList(*cellText) : std::vector<std::string>{};
    std::optional<double> cx, cy;
    if (parts.size() == 2) {
      cx = parseNumber(parts[0]);
      cy = parseNumber(parts[1]);
    }
    if (!cx || !cy || *cx != static_cast<std::int32_t>(*cx) || *cy != static_cast<std::int32_t>(*cy)) {
      return replyError(res, badParameter("cell", "op " + o + " needs cell=X,Y (lattice integers)"));
    }
    const LatticeCell cell{static_cast<std::int32_t>(*cx), static_cast<std::int32_t>(*cy)};
    to = o == "next_cell" ? s.nextTouchingCell(k, cell) : s.previousTouchingCell(k, cell);
  }
  json j = {{"from", k}, {"op", o}, {"event", to ? json(*to) : json(nullptr)}, {"events", size}};
  if (to && *to < size) j["kind"] = eventKindName(s.trace().at(*to).payload);
  j.update(extra);
  replyJson(res, j);
}

}  // namespace

void registerStateRoutes(httplib::Server& http, ServerContext& ctx) {
  http.Get(R"(/api/v1/traces/([^/]+)/state)", [&ctx](const httplib::Request& req, httplib::Response& res) { stateRoute(req, res, ctx); });
  http.Get(R"(/api/v1/traces/([^/]+)/nodes/([^/]+))", [&ctx](const httplib::Request& req, httplib::Response& res) { nodeRoute(req, res, ctx); });
  http.Get(R"(/api/v1/traces/([^/]+)/pick)", [&ctx](const httplib::Request& req, httplib::Response& res) { pickRoute(req, res, ctx); });
  http.Get(R"(/api/v1/traces/([^/]+)/navigate)", [&ctx](const httplib::Request& req, httplib::Response& res) { navigateRoute(req, res, ctx); });
}

}  // namespace hyposcope::server
