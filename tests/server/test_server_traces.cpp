// Traces over HTTP: upload and download, info, events with filters, the state of a step, a node,
// picking, navigation, breakpoints, bookmarks and the diff of two traces, each checked against
// what a DebugSession on the same file answers in process.
#include <gtest/gtest.h>

#include "hyposcope/session/breakpoints.hpp"
#include "hyposcope/session/debug_session.hpp"
#include "hyposcope/trace/replay.hpp"
#include "server/server_fixture.hpp"

namespace hyposcope::testing {
namespace {

using nlohmann::json;

class ServerTraces : public ServerWithTrace {
 protected:
  json get(const std::string& path) { return jsonOf(client_->Get(path.c_str())); }
  httplib::Result getRaw(const std::string& path) { return client_->Get(path.c_str()); }
  std::string base() const { return "/api/v1/traces/" + id_; }
};

TEST_F(ServerTraces, DownloadGivesTheFileAndUploadTakesItBack) {
  auto dl = getRaw(base() + "/file");
  ASSERT_TRUE(dl);
  ASSERT_EQ(dl->status, 200);
  EXPECT_EQ(dl->body, slurp(options_.tracesDir / (id_ + ".hpstrace")));
  EXPECT_NE(dl->get_header_value("Content-Disposition").find(id_), std::string::npos);

  auto up = client_->Post("/api/v1/traces?name=again", dl->body, "application/octet-stream");
  ASSERT_TRUE(up);
  ASSERT_EQ(up->status, 201) << up->body;
  const std::string copy = jsonOf(up)["id"];
  EXPECT_EQ(copy.rfind("again-", 0), 0u);
  const json info = get("/api/v1/traces/" + copy);
  EXPECT_EQ(info["source"], "upload");
  EXPECT_EQ(info["events"], session_->size());
  EXPECT_TRUE(info["canRender"].get<bool>());

  auto junk = client_->Post("/api/v1/traces", std::string(5000, 'z'), "application/octet-stream");
  ASSERT_TRUE(junk);
  EXPECT_EQ(junk->status, 400);
  EXPECT_EQ(errorParameter(junk), "body");
  EXPECT_EQ(get("/api/v1/traces")["traces"].size(), 2u);  // the junk was not kept
}

TEST_F(ServerTraces, UnknownTraceIs404Everywhere) {
  for (const std::string p : {"", "/file", "/events", "/state?step=0", "/snapshot.png?step=0", "/navigate?from=0&op=next",
                              "/nodes/0?step=0", "/layout?step=0", "/pick?step=0&px=1&py=1"}) {
    auto r = getRaw("/api/v1/traces/no-such-trace" + p);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 404) << p;
    EXPECT_EQ(errorParameter(r), "trace") << p;
  }
  auto bad = getRaw("/api/v1/traces/..%2F..%2Fetc");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 404);
}

TEST_F(ServerTraces, EventsInARangeWithKindFilters) {
  const json all = get(base() + "/events?from=10&to=20");
  ASSERT_EQ(all["events"].size(), 10u);
  EXPECT_EQ(all["events"][0]["index"], 10);
  EXPECT_EQ(all["events"][0]["seq"], session_->trace().at(10).seq);
  EXPECT_EQ(all["events"][0]["kind"], std::string(eventKindName(session_->trace().at(10).payload)));

  const json revisions = get(base() + "/events?kinds=graph_revised,solution_improved&limit=5000");
  const Trace& t = session_->trace();
  const std::uint64_t expected = t.count(EventKind::GraphRevised) + t.count(EventKind::SolutionImproved);
  EXPECT_EQ(revisions["events"].size(), expected);
  for (const auto& e : revisions["events"]) {
    EXPECT_TRUE(e["kind"] == "graph_revised" || e["kind"] == "solution_improved");
  }
  const json back = get(base() + "/events?to=100&order=desc&limit=3");
  ASSERT_EQ(back["events"].size(), 3u);
  EXPECT_EQ(back["events"][0]["index"], 99);
  EXPECT_EQ(back["more"], 96);

  for (const auto& [q, param] : std::vector<std::pair<std::string, std::string>>{
           {"kinds=nonsense", "kinds"}, {"from=-1", "from"}, {"limit=999999", "limit"}, {"order=sideways", "order"}}) {
    auto r = getRaw(base() + "/events?" + q);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 400) << q;
    EXPECT_EQ(errorParameter(r), param) << q;
  }
}

TEST_F(ServerTraces, StateAtAStepWithHypothesisPaths) {
  const std::uint64_t last = session_->size() - 1;
  const json s = get(base() + "/state?step=" + std::to_string(last));
  auto direct = session_->stateAt(last);
  ASSERT_TRUE(direct.ok());
  const json expected = stateToJson(*direct);
  EXPECT_EQ(s["step"], expected["step"]);
  EXPECT_EQ(s["contexts"], expected["contexts"]);
  EXPECT_EQ(s["bestSolution"], expected["bestSolution"]);
  EXPECT_FALSE(s["bestSolution"].is_null());
  ASSERT_EQ(s["hypothesisPaths"].size(), 2u);
  for (std::uint32_t h = 0; h < 2; ++h) {
    const auto path = direct->hypothesisPath(h);
    ASSERT_TRUE(path.has_value());
    EXPECT_EQ(s["hypothesisPaths"][h]["prefix"], json(path->prefix));
    EXPECT_EQ(s["hypothesisPaths"][h]["rerouted"], path->rerouted);
    EXPECT_EQ(s["hypothesisPaths"][h]["points"].size(), path->prefix.size() + path->reroute.size());
  }
  EXPECT_EQ(get(base() + "/state?step=last")["step"], last);

  for (const auto& [q, param] : std::vector<std::pair<std::string, std::string>>{
           {"", "step"}, {"step=abc", "step"}, {"step=" + std::to_string(last + 1), "step"}, {"step=1&open=x", "open"}}) {
    auto r = getRaw(base() + "/state?" + q);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 400) << q;
    EXPECT_EQ(errorParameter(r), param) << q << " " << r->body;
  }
}

TEST_F(ServerTraces, NodeDetailsAndPicking) {
  const std::uint64_t step = session_->size() / 2;
  auto state = session_->stateAt(step);
  ASSERT_TRUE(state.ok());
  const NodeId n = state->openList(0, 1).at(0);
  const json node = get(base() + "/nodes/" + std::to_string(n) + "?step=" + std::to_string(step));
  EXPECT_EQ(node["id"], n);
  EXPECT_EQ(node["status"], "open");
  EXPECT_EQ(node["pathTo"], json(state->pathTo(n)));
  auto missing = getRaw(base() + "/nodes/99999999?step=" + std::to_string(step));
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
  EXPECT_EQ(errorParameter(missing), "node");

  // Picking the pixel where the layout puts that node finds it again.
  const std::string view = "&size=800x600&panels=0";
  const json layout = get(base() + "/layout?step=" + std::to_string(step) + view);
  ASSERT_EQ(layout["panels"].size(), 1u);
  const double scale = layout["panels"][0]["scale"], ox = layout["panels"][0]["offset"][0], oy = layout["panels"][0]["offset"][1];
  const double wx = node["world"][0], wy = node["world"][1];
  const double px = ox + wx * scale, py = oy - wy * scale;
  const json pick = get(base() + "/pick?step=" + std::to_string(step) + "&px=" + std::to_string(px) + "&py=" +
                        std::to_string(py) + view);
  ASSERT_FALSE(pick["node"].is_null()) << pick.dump();
  const auto direct = session_->nodeNear(step, Point2{pick["world"][0], pick["world"][1]},
                                         PickOptions{0, std::max(0.5, 12.0 / scale), true});
  ASSERT_TRUE(direct.has_value());
  EXPECT_EQ(pick["node"]["id"], *direct);
  auto outside = getRaw(base() + "/pick?step=1&px=-4&py=3");
  ASSERT_TRUE(outside);
  EXPECT_EQ(outside->status, 400);
  EXPECT_EQ(errorParameter(outside), "px");
}

TEST_F(ServerTraces, NavigationMatchesTheSession) {
  const DebugSession& s = *session_;
  auto nav = [&](const std::string& q) { return get(base() + "/navigate?" + q); };
  auto expect = [](const json& j, std::optional<std::uint64_t> e, const std::string& what) {
    if (e) {
      EXPECT_EQ(j["event"], *e) << what;
    } else {
      EXPECT_TRUE(j["event"].is_null()) << what;
    }
  };
  expect(nav("from=5&op=next"), 6, "next");
  expect(nav("from=0&op=previous"), std::nullopt, "previous of 0");
  expect(nav("from=100&op=next_kind&kind=graph_revised"), s.next(EventKind::GraphRevised, 100), "next revision");
  expect(nav("from=" + std::to_string(s.size() - 1) + "&op=previous_kind&kind=solution_improved"),
         s.previous(EventKind::SolutionImproved, s.size() - 1), "previous solution");
  const auto reroute = s.next(EventKind::RerouteStarted, 0);
  ASSERT_TRUE(reroute.has_value());
  expect(nav("from=" + std::to_string(*reroute) + "&op=step_over"), s.stepOver(*reroute), "step over");
  expect(nav("from=" + std::to_string(*reroute) + "&op=step_into"), s.stepInto(*reroute), "step into");
  const std::uint64_t inside = *s.stepInto(*reroute);
  expect(nav("from=" + std::to_string(inside) + "&op=step_out"), s.stepOut(inside), "step out");
  // Stepping over backwards from just after the reroute lands on its reroute_started.
  const std::uint64_t after = *s.stepOver(*reroute);
  expect(nav("from=" + std::to_string(after) + "&op=step_over_back"), *reroute, "step over back");

  const std::vector<Breakpoint> list{*parseBreakpoint("kind:divergence_found"), *parseBreakpoint("f>1000000")};
  const auto hit = findBreakpoint(s, 0, list, true);
  const json bp = nav("from=0&op=next_breakpoint&breakpoints=kind:divergence_found;f%3E1000000");
  expect(bp, hit ? std::optional(hit->event) : std::nullopt, "breakpoint");
  if (hit) {
    EXPECT_EQ(bp["breakpoint"], hit->breakpoint);
  }

  for (const auto& [q, param] : std::vector<std::pair<std::string, std::string>>{
           {"from=0&op=jump", "op"}, {"op=next", "from"}, {"from=0", "op"}, {"from=0&op=next_kind", "kind"},
           {"from=0&op=next_kind&kind=teleport", "kind"}, {"from=0&op=next_breakpoint&breakpoints=when:later", "breakpoints"},
           {"from=0&op=next_node&node=x", "node"}, {"from=0&op=next_cell&cell=1", "cell"}}) {
    auto r = getRaw(base() + "/navigate?" + q);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 400) << q;
    EXPECT_EQ(errorParameter(r), param) << q << " " << r->body;
  }
}

TEST_F(ServerTraces, BookmarksAreKeptInTheFile) {
  auto r = postJson(base() + "/bookmarks", {{"name", "first revision"}, {"event", 42}});
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 201) << r->body;
  EXPECT_EQ(jsonOf(r)["bookmarks"][0]["event"], 42);
  auto reopened = DebugSession::openFile(options_.tracesDir / (id_ + ".hpstrace"));
  ASSERT_TRUE(reopened.ok());
  EXPECT_EQ(reopened->bookmark("first revision"), 42u);
  auto bad = postJson(base() + "/bookmarks", {{"name", "x"}, {"event", 1u << 30}});
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
  EXPECT_EQ(errorParameter(bad), "event");
}

TEST_F(ServerTraces, DiffOfTwoTraces) {
  const std::string sh = planAndWait("demo-d00_c05", "sh");
  const json d = get("/api/v1/diff?a=" + sh + "&b=" + id_);
  auto a = DebugSession::openFile(options_.tracesDir / (sh + ".hpstrace"));
  ASSERT_TRUE(a.ok());
  auto direct = diffTraces(a->trace(), session_->trace());
  ASSERT_TRUE(direct.ok());
  json expected = diffToJson(*direct);
  EXPECT_EQ(d["commonExpanded"], expected["commonExpanded"]);
  EXPECT_EQ(d["a"]["expansions"], expected["a"]["expansions"]);
  EXPECT_EQ(d["b"]["mode"], "gegrh");
  EXPECT_EQ(d["a"]["trace"], sh);
  auto missing = getRaw("/api/v1/diff?a=" + sh);
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 400);
  EXPECT_EQ(errorParameter(missing), "b");
  auto unknown = getRaw("/api/v1/diff?a=" + sh + "&b=nothing");
  ASSERT_TRUE(unknown);
  EXPECT_EQ(unknown->status, 404);
  EXPECT_EQ(errorParameter(unknown), "b");
  // Traces of different problems cannot be diffed.
  const std::string other = planAndWait("demo-d00_c02", "sh");
  auto different = getRaw("/api/v1/diff?a=" + sh + "&b=" + other);
  ASSERT_TRUE(different);
  EXPECT_EQ(different->status, 400);
}

class ServerSmallUploads : public ServerTest {
 protected:
  ServerSmallUploads() { autoStart_ = false; }
  void SetUp() override {
    ServerTest::SetUp();
    options_.maxUploadBytes = 1u << 20;
    start();
  }
};

TEST_F(ServerSmallUploads, UploadAboveTheCapIs413) {
  auto r = client_->Post("/api/v1/traces", std::string((1u << 20) + 10, 'x'), "application/octet-stream");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 413);
  EXPECT_EQ(errorParameter(r), "body");
  EXPECT_TRUE(jsonOf(client_->Get("/api/v1/traces"))["traces"].empty());
}

}  // namespace
}  // namespace hyposcope::testing
