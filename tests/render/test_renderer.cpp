// Off-screen renders of hand-built scenes, checked pixel by pixel at positions predicted with the
// shared layout transform. Runs under EGL on Mesa llvmpipe with no display.
#include <gtest/gtest.h>

#include <cstdlib>
#include <numbers>

#include "hyposcope/render/offscreen.hpp"
#include "render/render_scenes.hpp"

namespace hyposcope::render {
namespace {

using testing::BasicWorld;
using testing::basicScene;
using testing::basicWorld;

Rgba pixel(const RgbaImage& img, double x, double y) {
  const int ix = static_cast<int>(std::floor(x)), iy = static_cast<int>(std::floor(y));
  const std::uint8_t* p = &img.pixels.at((static_cast<std::size_t>(iy) * img.width + ix) * 4);
  return {p[0], p[1], p[2], p[3]};
}

::testing::AssertionResult near(Rgba actual, Rgba expected, int tol) {
  const int d = std::max({std::abs(actual.r - expected.r), std::abs(actual.g - expected.g),
                          std::abs(actual.b - expected.b), std::abs(actual.a - expected.a)});
  if (d <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "got (" << int(actual.r) << "," << int(actual.g) << "," << int(actual.b) << ","
                                       << int(actual.a) << "), expected (" << int(expected.r) << "," << int(expected.g)
                                       << "," << int(expected.b) << "," << int(expected.a) << ") +-" << tol;
}

class RendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto r = OffscreenRenderer::create();
    if (!r) GTEST_SKIP() << "EGL/OpenGL unavailable: " << r.error().describe();
    renderer_.emplace(std::move(r).value());
  }
  RgbaImage render(const Scene& s, int w, int h) {
    auto img = renderer_->render(s, w, h);
    EXPECT_TRUE(img.ok()) << img.error().describe();
    return img.ok() ? std::move(img).value() : RgbaImage{};
  }
  std::optional<OffscreenRenderer> renderer_;
};

TEST_F(RendererTest, ContextIsOpenGl33CoreOnEgl) {
  EXPECT_NE(renderer_->context().description().find("EGL"), std::string::npos);
  EXPECT_FALSE(renderer_->glInfo().version.empty());
  EXPECT_GE(renderer_->glInfo().maxRenderbufferSize, 1024);
  std::printf("[ info ] %s | GL %s | %s | MSAA samples in use: %d (max %d)\n",
              renderer_->context().description().c_str(), renderer_->glInfo().version.c_str(),
              renderer_->glInfo().renderer.c_str(), renderer_->samples(), renderer_->glInfo().maxSamples);
}

TEST_F(RendererTest, ColoursAppearWhereThePrimitivesAre) {
  const BasicWorld w = basicWorld();
  const Palette pal = Palette::paper();
  const Scene scene = basicScene(w, pal);
  const RgbaImage img = render(scene, 256, 256);
  ASSERT_EQ(img.width, 256);
  ASSERT_EQ(img.height, 256);
  const ViewTransform t = layoutPanels(scene, 256, 256)[0].transform;
  ASSERT_DOUBLE_EQ(t.scale, 30.0);  // 240 px for 8 m

  // Along the solution, away from the markers and the expansions: green.
  const auto& sol = w.solution;
  for (std::size_t k = 0; k + 1 < sol.size(); ++k) {
    for (double f : {0.7, 0.8}) {
      const Point2 p{sol[k].x + f * (sol[k + 1].x - sol[k].x), sol[k].y + f * (sol[k + 1].y - sol[k].y)};
      const auto px = t.toPixel(p);
      EXPECT_TRUE(near(pixel(img, px[0], px[1]), pal.solution, 12)) << "segment " << k << " at " << f;
    }
  }
  // Lethal cells: black; free: white; costly: the grey of its cost; unknown: pale blue-grey.
  auto cellPx = [&](CellIndex c) {
    const auto wc = w.map->cellCenter(c.x, c.y);
    return t.toPixel(wc[0], wc[1]);
  };
  for (CellIndex c : {w.lethalA, w.lethalB}) {
    const auto px = cellPx(c);
    EXPECT_TRUE(near(pixel(img, px[0], px[1]), {0, 0, 0, 255}, 8)) << "lethal cell " << c.x << "," << c.y;
  }
  EXPECT_TRUE(near(pixel(img, cellPx(w.freeCell)[0], cellPx(w.freeCell)[1]), {255, 255, 255, 255}, 2));
  EXPECT_TRUE(near(pixel(img, cellPx(w.costlyCell)[0], cellPx(w.costlyCell)[1]), costColor(128, ColorMap::grey()), 2));
  EXPECT_TRUE(near(pixel(img, cellPx(w.unknownCell)[0], cellPx(w.unknownCell)[1]), kUnknownGrey, 2));
  // Markers: the start's fill at its centre, the goal's at its centre.
  const auto s = t.toPixel(w.start), g = t.toPixel(w.goal);
  EXPECT_TRUE(near(pixel(img, s[0], s[1]), pal.start, 12));
  EXPECT_TRUE(near(pixel(img, g[0], g[1]), pal.goal, 12));
  // Expansion segments are dark: the darkest pixel around a segment midpoint is near black.
  const auto& exp = std::get<PolylineLayer>(scene.panels[0].findLayer("expansions")->content);
  int darkest = 255;
  const auto e = exp.polyline(3);  // the outermost segment along the x axis
  const auto m = t.toPixel((e[0].x + e[1].x) / 2, (e[0].y + e[1].y) / 2);
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) darkest = std::min<int>(darkest, pixel(img, m[0] + dx, m[1] + dy).g);
  EXPECT_LT(darkest, 100);  // a 1.5 px line straddling two pixel rows covers each by 3/4
  // The margin outside the viewport is the background.
  EXPECT_TRUE(near(pixel(img, 2, 2), {255, 255, 255, 255}, 0));
  // The panel frame is drawn crisp on the viewport's edge pixels.
  EXPECT_TRUE(near(pixel(img, 128, 8), {68, 68, 68, 255}, 4));
  EXPECT_TRUE(near(pixel(img, 8, 128), {68, 68, 68, 255}, 4));
}

TEST_F(RendererTest, HiddenLayersAreNotDrawn) {
  const BasicWorld w = basicWorld();
  Scene scene = basicScene(w);
  scene.panels[0].findLayer("solution")->visible = false;
  const RgbaImage img = render(scene, 256, 256);
  const ViewTransform t = layoutPanels(scene, 256, 256)[0].transform;
  const auto px = t.toPixel((w.solution[1].x + w.solution[2].x) / 2, (w.solution[1].y + w.solution[2].y) / 2);
  EXPECT_TRUE(near(pixel(img, px[0], px[1]), {255, 255, 255, 255}, 2));
}

TEST_F(RendererTest, RotatedMapsArePlacedByTheirOrigin) {
  auto m = CostMap::create(10, 4, 0.5, {2.0, 1.0, std::numbers::pi / 2}).value();  // 5 m along +y
  m.setCellCost(8, 1, kLethalCost);
  const auto centre = m.cellCenter(8, 1);
  Scene s;
  Panel p;
  p.region = Bounds2{-2, 0, 4, 7};
  p.layers.push_back({"maps", true, ImageLayer{std::make_shared<const CostMap>(m), ColorMap::grey(), 1.0f}});
  p.scaleBar = false;
  s.panels.push_back(p);
  const RgbaImage img = render(s, 200, 200);
  const ViewTransform t = layoutPanels(s, 200, 200)[0].transform;
  const auto px = t.toPixel(centre[0], centre[1]);
  EXPECT_TRUE(near(pixel(img, px[0], px[1]), {0, 0, 0, 255}, 8));
  // The unrotated position of that cell is outside the map: background white.
  const auto wrong = t.toPixel(2.0 + 8.5 * 0.5, 1.0 + 1.5 * 0.5);
  EXPECT_TRUE(near(pixel(img, wrong[0], wrong[1]), {255, 255, 255, 255}, 2));
}

TEST_F(RendererTest, DashedLinesHaveGaps) {
  Scene s;
  Panel p;
  p.region = Bounds2{0, 0, 10, 10};
  p.scaleBar = false;
  PolylineLayer l;
  l.style = {{220, 0, 220, 255}, 3.0f, Dash{6, 6}};
  l.addSegment({1, 5}, {9, 5});
  p.layers.push_back({"reroutes", true, l});
  s.panels.push_back(p);
  s.layout.marginPx = 0;
  const RgbaImage img = render(s, 100, 100);  // 10 px/m; the line runs along y = 50 px
  int on = 0, off = 0;
  for (int x = 15; x < 85; ++x) (pixel(img, x + 0.5, 50.0).g < 100 ? on : off)++;
  EXPECT_GT(on, 25);
  EXPECT_GT(off, 25);
}

TEST_F(RendererTest, StatsCountTheSegmentsAndMapUploadsAreCached) {
  const BasicWorld w = basicWorld();
  Scene s = basicScene(w);
  ASSERT_TRUE(renderer_->render(s, 128, 128).ok());
  const std::size_t expansions = std::get<PolylineLayer>(s.panels[0].findLayer("expansions")->content).segmentCount();
  // expansions + 3 solution segments + 4 frame edges (no scale bar, no legend)
  EXPECT_EQ(renderer_->lastStats().segments, expansions + 3 + 4);
  EXPECT_EQ(renderer_->lastStats().markers, 2u);
  EXPECT_EQ(renderer_->lastStats().images, 1u);
  EXPECT_EQ(renderer_->lastStats().textureUploads, 1u);
  ASSERT_TRUE(renderer_->render(s, 128, 128).ok());
  EXPECT_EQ(renderer_->lastStats().textureUploads, 0u) << "the same map object is not uploaded twice";
  std::get<ImageLayer>(s.panels[0].findLayer("maps")->content).colorMap = ColorMap::tinted({255, 0, 0, 255});
  ASSERT_TRUE(renderer_->render(s, 128, 128).ok());
  EXPECT_EQ(renderer_->lastStats().textureUploads, 1u) << "a new colour map is a new texture";
}

TEST_F(RendererTest, TitlesAndLegendDrawText) {
  Scene s = testing::figureScene();
  const RgbaImage img = render(s, 512, 512);
  const auto l = layoutPanels(s, 512, 512);
  // Dark text pixels inside the first panel's title strip.
  int dark = 0;
  const PixelRect& tr = l[0].title;
  for (int y = static_cast<int>(tr.y); y < static_cast<int>(tr.y + tr.height); ++y)
    for (int x = static_cast<int>(tr.x); x < static_cast<int>(tr.x + tr.width); ++x) dark += pixel(img, x, y).r < 80;
  EXPECT_GT(dark, 20);
  const auto leg = legendLayout(s, l);
  ASSERT_TRUE(leg);
  const PixelRect& sw = leg->rows[0].swatch;  // SH line swatch
  EXPECT_TRUE(near(pixel(img, sw.x + sw.width / 2, sw.y + sw.height / 2), Palette::paper().singleHypothesis, 12));
}

TEST_F(RendererTest, RefusesBadSizes) {
  const Scene s = basicScene(basicWorld());
  auto zero = renderer_->render(s, 0, 256);
  ASSERT_FALSE(zero.ok());
  EXPECT_EQ(zero.error().kind, ErrorKind::Invalid);
  auto huge = renderer_->render(s, 100000, 100000);
  ASSERT_FALSE(huge.ok());
  EXPECT_EQ(huge.error().kind, ErrorKind::TooLarge);
  EXPECT_NE(huge.error().message.find("100000x100000"), std::string::npos);
  EXPECT_FALSE(renderer_->render(s, 256, -4).ok());
  // Still usable afterwards.
  EXPECT_TRUE(renderer_->render(s, 64, 64).ok());
}

TEST_F(RendererTest, EmptySceneIsBackgroundOnly) {
  Scene s;
  s.background = {10, 20, 30, 255};
  const RgbaImage img = render(s, 32, 16);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 32; ++x) ASSERT_TRUE(near(pixel(img, x, y), s.background, 0));
}

TEST_F(RendererTest, TwoRenderersCoexist) {
  auto other = OffscreenRenderer::create();
  ASSERT_TRUE(other.ok()) << other.error().describe();
  const Scene s = basicScene(basicWorld());
  auto a = renderer_->render(s, 96, 96);
  auto b = other->render(s, 96, 96);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->pixels, b->pixels);
  other = OffscreenRenderer::create();  // destroying one keeps the other working
  EXPECT_TRUE(renderer_->render(s, 96, 96).ok());
}

// An all-lethal (black) map with the scale bar on: the bar and its label sit on the white backing
// box, so they stay visible where the map is black.
TEST_F(RendererTest, ScaleBarStaysVisibleOverALethalMap) {
  auto m = CostMap::create(40, 40, 0.25, {0, 0, 0}).value();
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) m.setCellCost(x, y, kLethalCost);
  Scene s;
  Panel p;
  p.region = m.worldBounds();
  p.layers.push_back({"maps", true, ImageLayer{std::make_shared<const CostMap>(std::move(m)), ColorMap::grey(), 1.0f}});
  s.panels.push_back(p);
  const RgbaImage img = render(s, 256, 256);
  const ScaleBarLayout sb = scaleBarLayout(layoutPanels(s, 256, 256)[0], s.layout.textPx);
  ASSERT_GT(sb.to[0] - sb.from[0], 20.0);
  const double midX = (sb.from[0] + sb.to[0]) / 2;
  // The bar: black, 2 px thick.
  for (double x : {sb.from[0] + 6, midX, sb.to[0] - 6}) {
    EXPECT_TRUE(near(pixel(img, x, sb.from[1]), {0, 0, 0, 255}, 40)) << "bar at x " << x;
  }
  // Around it, inside the box: the box's white over black, light enough to read the bar on.
  const Rgba box{kScaleBarBoxColor.a, kScaleBarBoxColor.a, kScaleBarBoxColor.a, 255};
  EXPECT_TRUE(near(pixel(img, midX, sb.from[1] - 3.5), box, 6)) << "between bar and label";
  EXPECT_TRUE(near(pixel(img, midX, sb.from[1] + 2.5), box, 6)) << "below the bar";
  EXPECT_TRUE(near(pixel(img, sb.box.x + 1.5, sb.from[1] - 2), box, 6)) << "left of the end tick";
  // The label: dark glyph pixels and light background pixels inside its text box.
  int dark = 0, light = 0;
  const double w = textWidthPx(sb.label, s.layout.textPx), h = textHeightPx(s.layout.textPx);
  for (int y = static_cast<int>(sb.labelTopLeft[1]); y < static_cast<int>(sb.labelTopLeft[1] + h); ++y)
    for (int x = static_cast<int>(sb.labelTopLeft[0]); x < static_cast<int>(sb.labelTopLeft[0] + w); ++x) {
      const int g = pixel(img, x, y).g;
      dark += g < 60;
      light += g > 180;
    }
  EXPECT_GT(dark, 10) << sb.label;
  EXPECT_GT(light, 40) << sb.label;
  // Outside the box the map stays black, and without a scale bar the same pixels are black too.
  EXPECT_TRUE(near(pixel(img, sb.box.x + sb.box.width + 3, sb.from[1] - 3.5), {0, 0, 0, 255}, 4));
  s.panels[0].scaleBar = false;
  const RgbaImage bare = render(s, 256, 256);
  EXPECT_TRUE(near(pixel(bare, midX, sb.from[1] - 3.5), {0, 0, 0, 255}, 4));
}

TEST_F(RendererTest, LineBuffersAreBuiltOncePerLayerContentAndSurviveViewChanges) {
  const BasicWorld w = basicWorld();
  Scene s = basicScene(w);  // two polyline layers: expansions and solution
  ASSERT_TRUE(renderer_->render(s, 128, 128).ok());
  EXPECT_EQ(renderer_->lastStats().lineBuffersBuilt, 2u);
  EXPECT_EQ(renderer_->lastStats().lineBuffersReused, 0u);
  EXPECT_GT(renderer_->lastStats().buildMs, 0.0);
  ASSERT_TRUE(renderer_->render(s, 128, 128).ok());
  EXPECT_EQ(renderer_->lastStats().lineBuffersBuilt, 0u);
  EXPECT_EQ(renderer_->lastStats().lineBuffersReused, 2u);
  // A copy of the scene, another size and another region: the same buffers, and the pixels follow
  // the new transform (the solution is green where the zoomed view puts it).
  Scene zoomed = s;
  zoomed.panels[0].region = Bounds2{2, 3, 6, 5};
  const RgbaImage img = render(zoomed, 200, 100);
  EXPECT_EQ(renderer_->lastStats().lineBuffersBuilt, 0u);
  EXPECT_EQ(renderer_->lastStats().lineBuffersReused, 2u);
  const ViewTransform t = layoutPanels(zoomed, 200, 100)[0].transform;
  const Point2 onPath{w.solution[1].x + 0.5 * (w.solution[2].x - w.solution[1].x),
                      w.solution[1].y + 0.5 * (w.solution[2].y - w.solution[1].y)};
  const auto px = t.toPixel(onPath);
  EXPECT_TRUE(near(pixel(img, px[0], px[1]), Palette::paper().solution, 12));
  // New content in one layer: that layer alone is rebuilt.
  std::get<PolylineLayer>(zoomed.panels[0].findLayer("expansions")->content).addSegment({2, 4}, {3, 4});
  ASSERT_TRUE(renderer_->render(zoomed, 200, 100).ok());
  EXPECT_EQ(renderer_->lastStats().lineBuffersBuilt, 1u);
  EXPECT_EQ(renderer_->lastStats().lineBuffersReused, 1u);
  // Two panels showing copies of one layer share its buffer. (The old expansions' buffer went
  // with the last frame, which did not draw it: buffers live while frames use them.)
  Scene two = s;
  two.panels.push_back(two.panels[0]);
  ASSERT_TRUE(renderer_->render(two, 256, 128).ok());
  EXPECT_EQ(renderer_->lastStats().lineBuffersBuilt, 1u);
  EXPECT_EQ(renderer_->lastStats().lineBuffersReused, 3u);
}

// A snapshot of another step is a new scene with new layers: their records go into the buffers
// of the layers that left, and the picture is the one a fresh renderer draws.
TEST_F(RendererTest, NewLayersReuseTheBuffersOfLayersThatLeft) {
  auto fan = [](int n, double phase) {
    Scene s;
    Panel p;
    p.region = Bounds2{-6, -6, 6, 6};
    PolylineLayer l;
    l.style = {{20, 40, 160, 200}, 1.5f, std::nullopt};
    for (int k = 0; k < n; ++k) {
      const double a = phase + 2 * std::numbers::pi * k / n;
      l.addPolyline(std::vector<Point2>{{0, 0}, {2 * std::cos(a), 2 * std::sin(a)}, {5 * std::cos(a + 0.3), 5 * std::sin(a + 0.3)}});
    }
    p.layers.push_back({"expansions", true, std::move(l)});
    s.panels.push_back(std::move(p));
    return s;
  };
  ASSERT_TRUE(renderer_->render(fan(100, 0.0), 160, 160).ok());
  EXPECT_EQ(renderer_->lastStats().lineBuffersRecycled, 0u);
  const Scene next = fan(80, 0.05);  // fewer segments: fits the old buffer
  const RgbaImage img = render(next, 160, 160);
  EXPECT_EQ(renderer_->lastStats().lineBuffersBuilt, 1u);
  EXPECT_EQ(renderer_->lastStats().lineBuffersRecycled, 1u);
  auto fresh = OffscreenRenderer::create();
  ASSERT_TRUE(fresh.ok());
  auto expected = fresh->render(next, 160, 160);
  ASSERT_TRUE(expected.ok());
  EXPECT_EQ(fresh->lastStats().lineBuffersRecycled, 0u);
  EXPECT_EQ(img.pixels, expected->pixels) << "stale records from the old buffer must not show";
  // Much more content than the spare holds: a new buffer.
  ASSERT_TRUE(renderer_->render(fan(400, 0.1), 160, 160).ok());
  EXPECT_EQ(renderer_->lastStats().lineBuffersRecycled, 0u);
}

// A style change is not new content, but must show: colour and width come from the style at draw
// time, not from the cached buffer.
TEST_F(RendererTest, CachedLayersFollowStyleChanges) {
  Scene s;
  Panel p;
  p.region = Bounds2{0, 0, 10, 10};
  p.scaleBar = false;
  PolylineLayer l;
  l.style = {{255, 0, 0, 255}, 2.0f, std::nullopt};
  l.addSegment({1, 5}, {9, 5});
  p.layers.push_back({"line", true, l});
  s.panels.push_back(p);
  s.layout.marginPx = 0;
  RgbaImage img = render(s, 100, 100);  // 10 px/m: the line runs along y = 50 px
  EXPECT_TRUE(near(pixel(img, 50, 49.5), {255, 0, 0, 255}, 4));
  EXPECT_TRUE(near(pixel(img, 50, 46.5), {255, 255, 255, 255}, 4));
  auto& line = std::get<PolylineLayer>(s.panels[0].findLayer("line")->content);
  line.style.color = {0, 0, 255, 255};
  line.style.widthPx = 8.0f;
  img = render(s, 100, 100);
  EXPECT_EQ(renderer_->lastStats().lineBuffersReused, 1u);
  EXPECT_TRUE(near(pixel(img, 50, 49.5), {0, 0, 255, 255}, 4));
  EXPECT_TRUE(near(pixel(img, 50, 46.5), {0, 0, 255, 255}, 4)) << "8 px wide now";
}

// Pixels darkened by one opaque black segment of length L and width w with square caps: the
// exact pixel coverage adds up to the rectangle's area (L + w) w at any angle and sub-pixel
// offset, and nothing of the antialiased edge is cut off by the primitive the segment is
// rasterised with. (A plain 1-px box filter misses by up to 8 % at 45 degrees.)
double inkOfSegment(OffscreenRenderer& r, double angleDeg, float widthPx, double lengthPx, double offset) {
  Scene s;
  Panel p;
  p.region = Bounds2{0, 0, 100, 100};
  p.scaleBar = false;
  PolylineLayer l;
  l.style = {{0, 0, 0, 255}, widthPx, std::nullopt};
  const double a = angleDeg * std::numbers::pi / 180, h = lengthPx / 2;
  const Point2 c{50 + offset, 50 + 0.4 * offset};
  l.addSegment({c.x - h * std::cos(a), c.y - h * std::sin(a)}, {c.x + h * std::cos(a), c.y + h * std::sin(a)});
  p.layers.push_back({"line", true, l});
  s.panels.push_back(p);
  s.layout.marginPx = 0;
  auto img = r.render(s, 100, 100);  // 1 px per metre
  if (!img) return -1.0;
  double ink = 0.0;
  for (int y = 2; y < 98; ++y)  // away from the 1-px panel frame
    for (int x = 2; x < 98; ++x) ink += (255.0 - pixel(*img, x, y).r) / 255.0;
  return ink;
}

TEST(LineTechniques, CoverageAddsUpToTheSegmentsAreaAtEveryAngle) {
  struct Setup {
    LineTechnique tech;
    int samples;
  };
  // MSAA changes nothing for lines (their footprint's edges have zero coverage), but runs the
  // wide lines through the multisample rasteriser, which draws them as rectangles.
  for (const Setup& setup : {Setup{LineTechnique::WideLines, 0}, Setup{LineTechnique::Quads, 0},
                             Setup{LineTechnique::WideLines, 4}}) {
    const LineTechnique tech = setup.tech;
    OffscreenOptions o;
    o.renderer.lines = tech;
    o.samples = setup.samples;
    auto r = OffscreenRenderer::create(o);
    if (!r) GTEST_SKIP() << "EGL/OpenGL unavailable: " << r.error().describe();
    if (tech == LineTechnique::WideLines && r->glInfo().maxLineWidth < 2.8285f * 4.0f + 2.001f) {
      std::printf("[ info ] wide lines of %g px unsupported here; quads only\n", 2.8285 * 4.0 + 2.001);
      continue;
    }
    for (float width : {1.0f, 2.5f, 8.0f}) {
      for (double angle : {0.0, 7.0, 22.5, 30.0, 45.0, 60.0, 89.0, 135.0, 200.0}) {
        for (double offset : {0.0, 0.3, 0.5, 0.75}) {
          const double ink = inkOfSegment(*r, angle, width, 40.0, offset);
          const double area = (40.0 + width) * width;
          EXPECT_NEAR(ink, area, 0.01 * area) << (tech == LineTechnique::Quads ? "quads" : "wide lines") << ", "
                                              << r->samples() << " samples, width " << width << ", angle " << angle
                                              << ", offset " << offset;
        }
      }
    }
  }
}

// A curve sampled every few pixels, translucent or opaque: along its middle every pixel has the
// same colour. Square caps at the joints would overlap (darker dots where translucent), butt ends
// with antialiased edges would each cover a joint pixel in part (lighter seams); mitres split the
// joint pixels between the two segments.
TEST(LineTechniques, PolylineJointsLeaveNoDotsOrSeams) {
  for (LineTechnique tech : {LineTechnique::Auto, LineTechnique::Quads}) {
    OffscreenOptions o;
    o.renderer.lines = tech;
    auto r = OffscreenRenderer::create(o);
    if (!r) GTEST_SKIP() << "EGL/OpenGL unavailable: " << r.error().describe();
    for (std::uint8_t alpha : {std::uint8_t{110}, std::uint8_t{255}}) {
      Scene s;
      Panel p;
      p.region = Bounds2{0, 0, 200, 200};
      p.scaleBar = false;
      PolylineLayer arc;
      arc.style = {{0, 0, 0, alpha}, 3.0f, std::nullopt};
      std::vector<Point2> pts;
      for (int k = 0; k <= 40; ++k) {  // radius 80 px, a point every 3.1 px, turning 2.2 degrees each
        const double a = 0.2 + 1.2 * k / 40.0;
        pts.push_back({20 + 80 * std::cos(a), 20 + 80 * std::sin(a)});
      }
      arc.addPolyline(pts);
      p.layers.push_back({"arc", true, arc});
      s.panels.push_back(p);
      s.layout.marginPx = 0;
      auto img = r->render(s, 200, 200);  // 1 px per metre
      ASSERT_TRUE(img.ok());
      const ViewTransform t = layoutPanels(s, 200, 200)[0].transform;
      int lo = 255, hi = 0;
      for (int k = 0; k <= 400; ++k) {  // the pixel under the arc's centre line, 0.3 px apart
        const double a = 0.25 + 1.1 * k / 400.0;
        const auto px = t.toPixel(20 + 80 * std::cos(a), 20 + 80 * std::sin(a));
        const int g = pixel(*img, px[0], px[1]).g;
        lo = std::min(lo, g);
        hi = std::max(hi, g);
      }
      const int expected = 255 - alpha;  // full coverage in the middle of a 3-px line
      EXPECT_NEAR(lo, expected, 4) << "alpha " << int(alpha);
      EXPECT_NEAR(hi, expected, 4) << "alpha " << int(alpha);
    }
  }
}

TEST(LineTechniques, WideLinesAndQuadsDrawTheSamePixels) {
  OffscreenOptions lines, quads;
  lines.renderer.lines = LineTechnique::WideLines;
  quads.renderer.lines = LineTechnique::Quads;
  auto a = OffscreenRenderer::create(lines);
  auto b = OffscreenRenderer::create(quads);
  if (!a || !b) GTEST_SKIP() << "EGL/OpenGL unavailable";
  if (a->glInfo().maxLineWidth < 20.0f) GTEST_SKIP() << "no wide GL lines here";
  for (const Scene& s : {testing::basicScene(testing::basicWorld()), testing::figureScene()}) {
    auto ia = a->render(s, 320, 320);
    auto ib = b->render(s, 320, 320);
    ASSERT_TRUE(ia.ok() && ib.ok());
    std::size_t differing = 0;
    int maxDiff = 0;
    for (std::size_t i = 0; i < ia->pixels.size(); ++i) {
      const int d = std::abs(ia->pixels[i] - ib->pixels[i]);
      maxDiff = std::max(maxDiff, d);
      differing += d > 8;
    }
    EXPECT_LE(differing, ia->pixels.size() / 2000) << "max channel difference " << maxDiff;
  }
}

}  // namespace
}  // namespace hyposcope::render
