// Health, version, meta, datasets, problems and maps; errors of unknown paths and parameters; one
// log line per request.
#include <gtest/gtest.h>

#include "hyposcope/base/build_info.hpp"
#include "hyposcope/world/png_codec.hpp"
#include "server/server_fixture.hpp"

namespace hyposcope::testing {
namespace {

using nlohmann::json;
using ServerMeta = ServerTest;

TEST_F(ServerMeta, HealthVersionAndMeta) {
  auto h = client_->Get("/api/v1/health");
  ASSERT_TRUE(h);
  EXPECT_EQ(h->status, 200);
  EXPECT_EQ(h->get_header_value("Content-Type"), "application/json");
  EXPECT_EQ(jsonOf(h)["status"], "ok");
  EXPECT_EQ(jsonOf(h)["render"]["workers"], 2);

  auto v = jsonOf(client_->Get("/api/v1/version"));
  EXPECT_EQ(v["version"], buildInfo().version);
  EXPECT_EQ(v["api"], 1);

  auto m = jsonOf(client_->Get("/api/v1/meta"));
  ASSERT_EQ(m["modes"].size(), 5u);
  EXPECT_EQ(m["modes"][4]["name"], "gegrh");
  EXPECT_EQ(m["layers"].size(), 11u);
  EXPECT_EQ(m["eventKinds"].size(), 13u);
  EXPECT_EQ(m["limits"]["maxImageSide"], 4096);
  EXPECT_FALSE(m["parameters"].empty());
}

TEST_F(ServerMeta, UnknownPathIsAJsonNotFound) {
  auto r = client_->Get("/api/v1/nothing/here");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 404);
  EXPECT_EQ(errorParameter(r), "path");
  auto post = client_->Post("/api/v1/health", "", "application/json");
  ASSERT_TRUE(post);
  EXPECT_EQ(post->status, 404);
  EXPECT_EQ(jsonOf(post)["error"]["status"], 404);
}

TEST_F(ServerMeta, UnknownAndRepeatedParametersAreRefusedByName) {
  auto r = client_->Get("/api/v1/health?verbose=1");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_EQ(errorParameter(r), "verbose");
  auto twice = client_->Get("/api/v1/datasets/demo/problems/demo-d00_c05/figure.svg?modes=sh&modes=veh");
  ASSERT_TRUE(twice);
  EXPECT_EQ(twice->status, 400);
  EXPECT_EQ(errorParameter(twice), "modes");
}

TEST_F(ServerMeta, DatasetsProblemsAndMaps) {
  auto list = jsonOf(client_->Get("/api/v1/datasets"));
  ASSERT_EQ(list["datasets"].size(), 1u);
  EXPECT_EQ(list["datasets"][0]["id"], "demo");
  EXPECT_EQ(list["datasets"][0]["problemCount"], 4);

  auto d = jsonOf(client_->Get("/api/v1/datasets/demo"));
  EXPECT_EQ(d["problems"][3], "demo-d00_c05");

  auto p = jsonOf(client_->Get("/api/v1/datasets/demo/problems/demo-d00_c05"));
  EXPECT_EQ(p["name"], "demo-d00_c05");
  EXPECT_EQ(p["hypotheses"], 3);
  ASSERT_EQ(p["maps"].size(), 3u);
  const std::string mapUrl = p["maps"][1]["png"];

  auto png = client_->Get(mapUrl.c_str());
  ASSERT_TRUE(png);
  EXPECT_EQ(png->status, 200);
  EXPECT_EQ(png->get_header_value("Content-Type"), "image/png");
  const std::vector<std::uint8_t> bytes(png->body.begin(), png->body.end());
  auto image = decodePng(bytes, "map");
  ASSERT_TRUE(image.ok()) << image.error().message;
  EXPECT_EQ(image->width, p["maps"][1]["width"].get<int>());
  EXPECT_EQ(image->height, p["maps"][1]["height"].get<int>());

  // Revalidation answers 304 without a body.
  const std::string etag = png->get_header_value("ETag");
  ASSERT_FALSE(etag.empty());
  auto again = client_->Get(mapUrl.c_str(), {{"If-None-Match", etag}});
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 304);
  EXPECT_TRUE(again->body.empty());
}

TEST_F(ServerMeta, UnknownDatasetProblemAndMapAreNotFound) {
  auto d = client_->Get("/api/v1/datasets/nope");
  ASSERT_TRUE(d);
  EXPECT_EQ(d->status, 404);
  EXPECT_EQ(errorParameter(d), "dataset");
  auto p = client_->Get("/api/v1/datasets/demo/problems/nope");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->status, 404);
  EXPECT_EQ(errorParameter(p), "problem");
  auto m = client_->Get("/api/v1/datasets/demo/problems/demo-d00_c05/maps/7.png");
  ASSERT_TRUE(m);
  EXPECT_EQ(m->status, 404);
  EXPECT_EQ(errorParameter(m), "map");
}

TEST_F(ServerMeta, ComparisonFigureAsSvg) {
  auto r = client_->Get("/api/v1/datasets/demo/problems/demo-d00_c02/figure.svg?modes=sh,gegrh&hypotheses=2&timeLimit=0.3&size=600x300");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(r->get_header_value("Content-Type"), "image/svg+xml");
  EXPECT_NE(r->body.find("<svg"), std::string::npos);
  EXPECT_NE(r->body.find("width=\"600\""), std::string::npos);
  auto bad = client_->Get("/api/v1/datasets/demo/problems/demo-d00_c02/figure.svg?modes=sh,xyz");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
  EXPECT_EQ(errorParameter(bad), "modes");
}

TEST_F(ServerMeta, OneLogLinePerRequest) {
  // SetUp's readiness probe made some; count the ones made here.
  stopServer();
  const std::string before = log_.str();
  const auto linesBefore = std::count(before.begin(), before.end(), '\n');
  start();
  client_->Get("/api/v1/version");
  client_->Get("/api/v1/health?x=1");
  client_->Get("/api/v1/nothing");
  client_->Get("/index.html");
  stopServer();
  const std::string log = log_.str();
  const auto lines = std::count(log.begin(), log.end(), '\n') - linesBefore;
  // start()'s probe is one more request.
  EXPECT_EQ(lines, 5) << log;
  EXPECT_NE(log.find("GET /api/v1/health?x=1 400"), std::string::npos) << log;
  EXPECT_NE(log.find("GET /api/v1/nothing 404"), std::string::npos) << log;
  EXPECT_NE(log.find("127.0.0.1"), std::string::npos) << log;
}

TEST_F(ServerMeta, APortInUseIsRefusedWithAMessage) {
  server::ServerOptions second = options_;
  second.port = port_;
  second.tracesDir = dir_ / "traces2";
  auto s = server::InspectionServer::create(second);
  ASSERT_TRUE(s.ok()) << s.error().message;
  auto port = (*s)->bind();
  ASSERT_FALSE(port.ok()) << "a second server took port " << port_;
  EXPECT_NE(port.error().message.find(std::to_string(port_)), std::string::npos) << port.error().message;
  EXPECT_NE(port.error().message.find("in use"), std::string::npos) << port.error().message;
  // The first one still answers.
  auto r = client_->Get("/api/v1/health");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
}

}  // namespace
}  // namespace hyposcope::testing
