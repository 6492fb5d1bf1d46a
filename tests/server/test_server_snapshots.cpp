// Snapshots over HTTP: PNG pixels equal to drawing the same scene in process, SVG, ETag and 304,
// a hidden layer changing the picture, refused view parameters naming themselves, and 8 requests
// at once each getting its own step's picture.
#include <gtest/gtest.h>

#include <future>

#include "hyposcope/render/offscreen.hpp"
#include "hyposcope/scene/view_spec.hpp"
#include "hyposcope/session/debug_session.hpp"
#include "hyposcope/world/png_codec.hpp"
#include "server/server_fixture.hpp"

namespace hyposcope::testing {
namespace {

using nlohmann::json;

RgbaImage decoded(const std::string& body) {
  const std::vector<std::uint8_t> bytes(body.begin(), body.end());
  auto image = decodePng(bytes, "snapshot");
  EXPECT_TRUE(image.ok()) << (image.ok() ? "" : image.error().message);
  return image.ok() ? *image : RgbaImage{};
}

class ServerSnapshots : public ServerWithTrace {
 protected:
  void SetUp() override {
    ServerWithTrace::SetUp();
    if (HasFatalFailure()) return;
    auto r = render::OffscreenRenderer::create();
    if (r) renderer_.emplace(std::move(*r));
  }
  httplib::Result snap(const std::string& query, const std::string& format = "png") {
    return client_->Get(("/api/v1/traces/" + id_ + "/snapshot." + format + "?" + query).c_str());
  }
  // The picture of step k drawn here, as the server should draw it.
  RgbaImage expected(std::uint64_t k, const TraceViewOptions& options, int w, int h) {
    auto scene = session_->scene(k, options);
    EXPECT_TRUE(scene.ok());
    auto image = renderer_->render(**scene, w, h);
    EXPECT_TRUE(image.ok());
    return image.ok() ? *image : RgbaImage{};
  }

  std::optional<render::OffscreenRenderer> renderer_;
};

TEST_F(ServerSnapshots, PngIsTheSceneDrawnOffScreen) {
  if (!renderer_) GTEST_SKIP() << "no EGL device here: PNG snapshots cannot be drawn";
  const std::uint64_t last = session_->size() - 1;
  auto r = snap("step=" + std::to_string(last) + "&size=1024x768");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(r->get_header_value("Content-Type"), "image/png");
  const RgbaImage got = decoded(r->body);
  EXPECT_EQ(got.width, 1024);
  EXPECT_EQ(got.height, 768);
  EXPECT_TRUE(got == expected(last, {}, 1024, 768));

  // width alone: the height follows the panels.
  auto w = snap("step=10&width=640");
  ASSERT_TRUE(w);
  ASSERT_EQ(w->status, 200);
  EXPECT_EQ(decoded(w->body).width, 640);
}

TEST_F(ServerSnapshots, EtagCacheControlAndNotModified) {
  auto r = snap("step=100&size=400x300", "svg");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200);
  EXPECT_EQ(r->get_header_value("Content-Type"), "image/svg+xml");
  EXPECT_EQ(r->body.rfind("<?xml", 0) == 0 || r->body.find("<svg") != std::string::npos, true);
  const std::string etag = r->get_header_value("ETag");
  ASSERT_FALSE(etag.empty());
  EXPECT_NE(r->get_header_value("Cache-Control").find("max-age"), std::string::npos);
  auto again = client_->Get(("/api/v1/traces/" + id_ + "/snapshot.svg?step=100&size=400x300").c_str(),
                            {{"If-None-Match", etag}});
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 304);
  // Another step, another tag; the same step again comes from the cache with the same tag.
  auto other = snap("step=101&size=400x300", "svg");
  ASSERT_TRUE(other);
  EXPECT_NE(other->get_header_value("ETag"), etag);
  auto cached = snap("step=100&size=400x300", "svg");
  ASSERT_TRUE(cached);
  EXPECT_EQ(cached->body, r->body);
  EXPECT_GE(jsonOf(client_->Get("/api/v1/health"))["snapshotCache"]["hits"].get<int>(), 1);
  // "last" moves while a plan grows: never cached.
  auto last = snap("step=last&size=200x200", "svg");
  ASSERT_TRUE(last);
  EXPECT_EQ(last->get_header_value("Cache-Control"), "no-store");
}

TEST_F(ServerSnapshots, HiddenLayersChangeThePicture) {
  const std::uint64_t last = session_->size() - 1;
  const std::string step = "step=" + std::to_string(last) + "&size=600x400";
  auto all = snap(step, "svg");
  auto noTree = snap(step + "&hidden=expansions", "svg");
  auto onlyMaps = snap(step + "&layers=maps", "svg");
  ASSERT_TRUE(all && noTree && onlyMaps);
  EXPECT_NE(all->body, noTree->body);
  EXPECT_NE(all->body.find("search/expansions"), std::string::npos);
  EXPECT_EQ(noTree->body.find("search/expansions"), std::string::npos);
  EXPECT_EQ(onlyMaps->body.find("result/solution"), std::string::npos);
  EXPECT_NE(all->body.find("result/solution"), std::string::npos);
  if (renderer_) {
    auto a = snap(step);
    auto b = snap(step + "&hidden=solution");
    ASSERT_TRUE(a && b);
    EXPECT_FALSE(decoded(a->body) == decoded(b->body));
  }
}

TEST_F(ServerSnapshots, BadViewParametersAreNamed) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"step=1&size=5000x10", "size"},     {"step=1&size=10", "size"},
      {"step=1&width=0", "width"},         {"step=1&size=10x10&width=10", "width"},
      {"step=1&layers=clouds", "layers"},  {"step=1&hidden=legend", "hidden"},
      {"step=1&panels=7", "panels"},       {"step=1&region=1,2,3", "region"},
      {"step=1&region=5,5,1,1", "region"}, {"step=1&palette=neon", "palette"},
      {"size=10x10", "step"},              {"step=99999999", "step"},
      {"step=1&zoom=2", "zoom"},           {"step=1&width=300&fit=fill", "fit"},
      {"step=1&size=10x10&fit=cover", "fit"},
  };
  for (const auto& [q, param] : cases) {
    auto r = snap(q);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 400) << q;
    EXPECT_EQ(errorParameter(r), param) << q << " " << r->body;
  }
}

TEST_F(ServerSnapshots, FitFillMakesTheMapsFillTheirPanelsAtTheAskedSize) {
  const std::uint64_t last = session_->size() - 1;
  const std::string base = "/api/v1/traces/" + id_ + "/layout?step=" + std::to_string(last) + "&size=1200x600";
  const json contain = jsonOf(client_->Get((base + "&panels=0").c_str()));
  const json fill = jsonOf(client_->Get((base + "&panels=0&fit=fill").c_str()));
  ASSERT_EQ(contain["panels"].size(), 1u);
  ASSERT_EQ(fill["panels"].size(), 1u);
  const json c = contain["panels"][0]["viewport"], f = fill["panels"][0]["viewport"];
  // The map area is the cell less its margins and title: contain leaves a band on one side.
  const double areaW = 1200 - 2 * 8, areaH = 600 - 2 * 8 - 18;
  EXPECT_NEAR(f[2].get<double>(), areaW, 1e-6);
  EXPECT_NEAR(f[3].get<double>(), areaH, 1e-6);
  EXPECT_TRUE(c[2].get<double>() < areaW - 1 || c[3].get<double>() < areaH - 1) << contain.dump();
  // The region shown grew about its centre.
  const json cr = contain["panels"][0]["region"], fr = fill["panels"][0]["region"];
  EXPECT_NEAR(cr[0].get<double>() + cr[2].get<double>(), fr[0].get<double>() + fr[2].get<double>(), 1e-6);
  EXPECT_NEAR(cr[1].get<double>() + cr[3].get<double>(), fr[1].get<double>() + fr[3].get<double>(), 1e-6);
  EXPECT_LE(fr[0].get<double>(), cr[0].get<double>());
  EXPECT_LE(fr[1].get<double>(), cr[1].get<double>());

  if (!renderer_) GTEST_SKIP() << "no EGL device here: PNG snapshots cannot be drawn";
  auto png = snap("step=" + std::to_string(last) + "&size=640x640&fit=fill");
  ASSERT_TRUE(png);
  ASSERT_EQ(png->status, 200) << png->body;
  auto scene = session_->scene(last, {});
  ASSERT_TRUE(scene.ok());
  Scene filled = **scene;
  filled.layout.fillArea = true;
  auto drawn = renderer_->render(filled, 640, 640);
  ASSERT_TRUE(drawn.ok());
  EXPECT_TRUE(decoded(png->body) == *drawn);
  EXPECT_FALSE(decoded(png->body) == expected(last, {}, 640, 640));
}

TEST_F(ServerSnapshots, EightConcurrentSnapshotsEachShowTheirStep) {
  if (!renderer_) GTEST_SKIP() << "no EGL device here: PNG snapshots cannot be drawn";
  const std::uint64_t n = session_->size();
  std::vector<std::uint64_t> steps;
  for (int i = 0; i < 8; ++i) steps.push_back((n - 1) * static_cast<std::uint64_t>(i + 1) / 8);
  std::vector<std::future<std::string>> replies;
  for (std::uint64_t k : steps) {
    replies.push_back(std::async(std::launch::async, [this, k] {
      httplib::Client c("127.0.0.1", port_);
      c.set_read_timeout(60, 0);
      auto r = c.Get(("/api/v1/traces/" + id_ + "/snapshot.png?size=640x480&panels=0,1&step=" + std::to_string(k)).c_str());
      return r && r->status == 200 ? r->body : std::string();
    }));
  }
  TraceViewOptions options;
  options.panels = *parsePanels("0,1", 2);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const std::string body = replies[i].get();
    ASSERT_FALSE(body.empty()) << "step " << steps[i];
    EXPECT_TRUE(decoded(body) == expected(steps[i], options, 640, 480)) << "step " << steps[i];
  }
}

}  // namespace
}  // namespace hyposcope::testing
