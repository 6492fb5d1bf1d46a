// Golden-image comparisons. The references live in tests/data/golden/ (see its README.md);
// run with HYPOSCOPE_UPDATE_GOLDENS=1 to rewrite them after an intended change.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "hyposcope/render/offscreen.hpp"
#include "hyposcope/scene/svg_writer.hpp"
#include "render/render_scenes.hpp"

namespace hyposcope::render {
namespace {

// A pixel differs when any channel is off by more than kChannelTolerance; a render matches when
// at most kMaxDifferingFraction of its pixels differ. The slack absorbs llvmpipe/driver changes in
// edge rasterisation and MSAA resolve; a moved, missing or recoloured primitive exceeds it.
constexpr int kChannelTolerance = 24;
constexpr double kMaxDifferingFraction = 0.005;

const std::filesystem::path kGoldenDir = std::filesystem::path(HYPOSCOPE_SOURCE_DIR) / "tests/data/golden";
const std::filesystem::path kOutDir = std::filesystem::path(HYPOSCOPE_BINARY_DIR) / "tests/render_out";

struct Diff {
  std::size_t differing = 0;
  int maxChannel = 0;
};

Diff compare(const RgbaImage& a, const RgbaImage& b) {
  Diff d;
  for (std::size_t i = 0; i < a.pixels.size(); i += 4) {
    int m = 0;
    for (int c = 0; c < 4; ++c) m = std::max(m, std::abs(a.pixels[i + c] - b.pixels[i + c]));
    d.maxChannel = std::max(d.maxChannel, m);
    d.differing += m > kChannelTolerance;
  }
  return d;
}

bool updating() {
  const char* v = std::getenv("HYPOSCOPE_UPDATE_GOLDENS");
  return v && std::string(v) == "1";
}

class GoldenTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto r = OffscreenRenderer::create();
    if (!r) GTEST_SKIP() << "EGL/OpenGL unavailable: " << r.error().describe();
    renderer_.emplace(std::move(r).value());
  }

  void check(const std::string& name, const Scene& scene, int w, int h) {
    auto img = renderer_->render(scene, w, h);
    ASSERT_TRUE(img.ok()) << img.error().describe();
    std::filesystem::create_directories(kOutDir);
    const auto actualFile = kOutDir / (name + ".png");
    ASSERT_TRUE(writePngFile(*img, actualFile).ok());
    // The same scene as SVG next to it, to compare the two back ends by eye.
    EXPECT_TRUE(writeSvgFile(scene, {w, h, true}, kOutDir / (name + ".svg")).ok());
    const auto goldenFile = kGoldenDir / (name + ".png");
    if (updating()) {
      ASSERT_TRUE(writePngFile(*img, goldenFile).ok());
      std::printf("[ golden ] rewrote %s\n", goldenFile.c_str());
      return;
    }
    std::ifstream in(goldenFile, std::ios::binary);
    ASSERT_TRUE(in) << goldenFile << " is missing; create it with HYPOSCOPE_UPDATE_GOLDENS=1 (see "
                    << (kGoldenDir / "README.md") << ")";
    const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), {}};
    auto golden = decodePng(bytes, goldenFile.string());
    ASSERT_TRUE(golden.ok()) << golden.error().describe();
    ASSERT_EQ(golden->width, img->width);
    ASSERT_EQ(golden->height, img->height);
    const Diff d = compare(*img, *golden);
    const double fraction = static_cast<double>(d.differing) / (static_cast<double>(w) * h);
    EXPECT_LE(fraction, kMaxDifferingFraction)
        << name << ": " << d.differing << " pixels (" << 100 * fraction << "%) differ by more than "
        << kChannelTolerance << " (max " << d.maxChannel << "); actual render in " << actualFile;
  }

  std::optional<OffscreenRenderer> renderer_;
};

TEST_F(GoldenTest, BasicScene256) { check("basic_256", testing::basicScene(testing::basicWorld()), 256, 256); }

TEST_F(GoldenTest, FigureScene640x640) { check("figure_640", testing::figureScene(), 640, 640); }

TEST_F(GoldenTest, ColorBlindPalette) {
  check("figure_okabe_ito_640", testing::figureScene(Palette::colorBlindSafe()), 640, 640);
}

TEST(GoldenCompare, TheComparisonCanFail) {
  RgbaImage a{10, 10, std::vector<std::uint8_t>(400, 255)};
  RgbaImage b = a;
  EXPECT_EQ(compare(a, b).differing, 0u);
  b.pixels[0] = 255 - kChannelTolerance;  // within tolerance
  EXPECT_EQ(compare(a, b).differing, 0u);
  b.pixels[4] = 255 - kChannelTolerance - 1;
  EXPECT_EQ(compare(a, b).differing, 1u);
}

}  // namespace
}  // namespace hyposcope::render
