// `hyposcope render` and `hyposcope figure` end to end: PNG through EGL with the solution green
// where the scene says it is, SVG, and clear errors for bad input or a machine without EGL.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_runner.hpp"
#include "hyposcope/world/png_codec.hpp"
#include "hyposcope/trace/replay.hpp"
#include "hyposcope/scene/trace_scene.hpp"
#include "hyposcope/session/trace_problem.hpp"

namespace hyposcope {
namespace {

using testing::CliRun;

CliRun cli(const std::string& args, const std::string& env = {}) { return testing::runCli(args, "2>&1", env); }

class RenderCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::filesystem::temp_directory_path() / ("hyposcope_render_cli_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    problem_ = std::string(HYPOSCOPE_SOURCE_DIR) + "/datasets/demo/demo-d00_c03.json";
    const CliRun r = cli("plan " + problem_ + " --mode gegrh --time-limit 30 --trace " + trace());
    ASSERT_EQ(r.code, 0) << r.out;
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }
  static std::string trace() { return (dir_ / "gegrh.hpstrace").string(); }
  static std::string out(const char* name) { return (dir_ / name).string(); }
  static inline std::filesystem::path dir_;
  static inline std::string problem_;
};

TEST_F(RenderCli, PngShowsTheSolutionGreenAlongItsPath) {
  const CliRun r = cli("render " + trace() + " --last --panels primary -o " + out("last.png"));
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream f(out("last.png"), std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  auto image = decodePng(bytes, out("last.png"));
  ASSERT_TRUE(image.ok()) << image.error().message;

  // Build the same scene here and predict where the solution lands.
  auto t = Trace::load(trace()).value();
  Replay replay(t);
  auto s = replay.stateAt(t.size() - 1).value();
  auto source = SceneSource::fromProblem(problemForTrace(t.metadata(), trace()).value()).value();
  TraceViewOptions o;
  o.panels = parsePanels("primary", s.hypothesisCount()).value();
  const Scene scene = buildScene(s, source, o).value();
  const auto [w, h] = suggestedImageSize(scene, 1024);
  ASSERT_EQ(image->width, w);
  ASSERT_EQ(image->height, h);
  const auto layout = layoutPanels(scene, w, h);
  const auto line = solutionPolyline(s, source);
  ASSERT_GT(line.size(), 10u);
  int green = 0, checked = 0;
  for (std::size_t i = 2; i + 2 < line.size(); i += 3) {
    const auto px = layout[0].transform.toPixel(line[i]);
    bool hit = false;
    for (int dy = -1; dy <= 1 && !hit; ++dy) {
      for (int dx = -1; dx <= 1 && !hit; ++dx) {
        const int x = static_cast<int>(px[0]) + dx, y = static_cast<int>(px[1]) + dy;
        if (x < 0 || y < 0 || x >= w || y >= h) continue;
        const std::uint8_t* c = &image->pixels[(static_cast<std::size_t>(y) * w + x) * 4];
        hit = c[1] > c[0] + 60 && c[1] > c[2] + 60;
      }
    }
    green += hit;
    ++checked;
  }
  EXPECT_GT(green, checked * 8 / 10) << green << " of " << checked << " solution points are green";
}

TEST_F(RenderCli, SvgAndFigureAndSizes) {
  ASSERT_EQ(cli("render " + trace() + " --step 2000 --size 900x500 -o " + out("s.svg")).code, 0);
  std::ifstream f(out("s.svg"));
  const std::string svg((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  EXPECT_NE(svg.find("viewBox=\"0 0 900 500\""), std::string::npos);
  EXPECT_NE(svg.find("data-layer=\"panel0/search/expansions/b0\""), std::string::npos);
  const CliRun fig = cli("figure " + problem_ + " --modes sh,gegrh --time-limit 5 -o " + out("fig.svg"));
  ASSERT_EQ(fig.code, 0) << fig.out;
  std::ifstream g(out("fig.svg"));
  const std::string figSvg((std::istreambuf_iterator<char>(g)), std::istreambuf_iterator<char>());
  EXPECT_NE(figSvg.find("data-layer=\"paths/sh\""), std::string::npos);
  EXPECT_NE(figSvg.find("data-layer=\"paths/gegrh\""), std::string::npos);
  EXPECT_EQ(cli("figure " + problem_ + " --kind search --modes gegrh --time-limit 5 -o " + out("search.png")).code, 0);
  EXPECT_TRUE(std::filesystem::file_size(out("search.png")) > 1000);
}

TEST_F(RenderCli, BadInputIsRefusedClearly) {
  const CliRun beyond = cli("render " + trace() + " --step 99999999 -o " + out("x.png"));
  EXPECT_EQ(beyond.code, 1);
  EXPECT_NE(beyond.out.find("beyond the trace"), std::string::npos) << beyond.out;
  const CliRun zero = cli("render " + trace() + " --last --size 0x100 -o " + out("x.png"));
  EXPECT_EQ(zero.code, 2);
  EXPECT_NE(zero.out.find("0x100"), std::string::npos) << zero.out;
  const CliRun huge = cli("render " + trace() + " --last --size 100000x100000 -o " + out("x.png"));
  EXPECT_EQ(huge.code, 2);
  EXPECT_NE(huge.out.find("16384"), std::string::npos) << huge.out;
  const CliRun layer = cli("render " + trace() + " --last --layers solution,frobs -o " + out("x.png"));
  EXPECT_EQ(layer.code, 2);
  EXPECT_NE(layer.out.find("unknown layer 'frobs'"), std::string::npos) << layer.out;
  EXPECT_EQ(cli("render " + trace() + " --last --panels 7 -o " + out("x.png")).code, 2);
  EXPECT_EQ(cli("render " + trace() + " --last -o " + out("x.bmp")).code, 2);
  EXPECT_EQ(cli("render " + trace() + " -o " + out("x.png")).code, 2);
  EXPECT_EQ(cli("render --help").code, 0);
  EXPECT_EQ(cli("figure --help").code, 0);
  EXPECT_EQ(cli("figure " + problem_ + " --modes sh,warp -o " + out("x.svg")).code, 2);
  EXPECT_FALSE(std::filesystem::exists(out("x.png")));
}

TEST_F(RenderCli, WithoutAnyEglDevicePngSaysSoAndSvgStillWorks) {
  // GLVND finds no EGL vendor at all when pointed at a vendor file that does not exist.
  const std::string noEgl = "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json";
  const CliRun png = cli("render " + trace() + " --last -o " + out("none.png"), noEgl);
  EXPECT_EQ(png.code, 1);
  EXPECT_NE(png.out.find("no EGL device is available"), std::string::npos) << png.out;
  EXPECT_NE(png.out.find(".svg"), std::string::npos) << "the message points to SVG output";
  const CliRun svg = cli("render " + trace() + " --last -o " + out("none.svg"), noEgl);
  EXPECT_EQ(svg.code, 0) << svg.out;
  EXPECT_GT(std::filesystem::file_size(out("none.svg")), 1000u);
}

}  // namespace
}  // namespace hyposcope
