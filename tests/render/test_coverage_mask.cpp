// Search trees and node markers drawn through CPU coverage masks: the coverage is the GL path's
// where it matters (a line's ink per unit length, a marker's area, no dots at joints), the whole
// picture matches the GL path within the golden tolerance, and masks are reused while nothing
// they draw changed.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "hyposcope/render/coverage_mask.hpp"
#include "hyposcope/render/offscreen.hpp"

namespace hyposcope::render {
namespace {

// Pixels: one pixel per world unit, y down from (0, 0) at world (0, 64).
const ViewTransform kUnit{1.0, 0.0, 64.0};

double alphaSum(const std::vector<std::uint8_t>& rgba) {
  double sum = 0;
  for (std::size_t i = 3; i < rgba.size(); i += 4) sum += rgba[i] / 255.0;
  return sum;
}

Layer treeLayer(PolylineLayer lines) { return {"tree", true, std::move(lines), LayerRole::Tree}; }

void finish(CoverageMask& m, Rgba color, std::vector<std::uint8_t>& rgba) {
  std::vector<float> transmit(static_cast<std::size_t>(m.width()) * static_cast<std::size_t>(m.height()), 1.0f);
  m.rasterise(transmit);
  CoverageMask::toRgba(transmit, m.width(), {0, 0, m.width(), m.height()}, color, rgba);
}

TEST(CoverageMask, ALineInksItsWidthPerUnitLengthAtEveryAngle) {
  for (double angle : {0.0, 0.3, std::numbers::pi / 4, 1.1, std::numbers::pi / 2}) {
    PolylineLayer l;
    l.style = {{0, 0, 0, 255}, 1.0f, std::nullopt};
    const Point2 c{32.2, 31.7};
    const double half = 20.0;
    l.addSegment({c.x - half * std::cos(angle), c.y - half * std::sin(angle)},
                 {c.x + half * std::cos(angle), c.y + half * std::sin(angle)});
    CoverageMask m;
    m.begin(0, 0, 64, 64);
    m.add(treeLayer(l), kUnit);
    std::vector<std::uint8_t> rgba;
    finish(m, {0, 0, 0, 255}, rgba);
    // An opaque 1-px line of length 40: 40 of ink along it, and its two round caps
    // (cones of radius 1: pi / 3 together), at every angle.
    EXPECT_NEAR(alphaSum(rgba), 40.0 + std::numbers::pi / 3, 0.15) << "angle " << angle;
  }
}

TEST(CoverageMask, JointsOfAPolylineAddNoDarkerDots) {
  // A translucent polyline with a sharp joint: no pixel darker than one layer of its alpha.
  PolylineLayer l;
  l.style = {{0, 0, 0, 128}, 1.0f, std::nullopt};
  const std::vector<Point2> pts{{10.5, 10.5}, {40.5, 10.5}, {40.5, 40.5}, {12.3, 20.9}};
  l.addPolyline(pts);
  CoverageMask m;
  m.begin(0, 0, 64, 64);
  m.add(treeLayer(l), kUnit);
  std::vector<std::uint8_t> rgba;
  finish(m, {0, 0, 0, 255}, rgba);
  int maxAlpha = 0;
  for (std::size_t i = 3; i < rgba.size(); i += 4) maxAlpha = std::max<int>(maxAlpha, rgba[i]);
  EXPECT_LE(maxAlpha, 129);
  EXPECT_GE(maxAlpha, 126);
  // Two polylines over each other do combine: 1 - (1 - a)^2.
  l.addPolyline(pts);
  m.begin(0, 0, 64, 64);
  m.add(treeLayer(l), kUnit);
  finish(m, {0, 0, 0, 255}, rgba);
  maxAlpha = 0;
  for (std::size_t i = 3; i < rgba.size(); i += 4) maxAlpha = std::max<int>(maxAlpha, rgba[i]);
  EXPECT_NEAR(maxAlpha, 255 * (1 - 0.5 * 0.5), 2);
}

TEST(CoverageMask, MarkersCoverTheirArea) {
  PointLayer p;
  for (MarkerShape shape : {MarkerShape::Square, MarkerShape::Circle}) {
    p.markers = {{{20.3, 40.6}, 2.5f, {0, 0, 255, 255}, shape}};
    CoverageMask m;
    m.begin(0, 0, 64, 64);
    m.add({"nodes", true, p, LayerRole::Nodes}, kUnit);
    std::vector<std::uint8_t> rgba;
    finish(m, {0, 0, 255, 255}, rgba);
    const double area = shape == MarkerShape::Square ? 25.0 : std::numbers::pi * 2.5 * 2.5;
    EXPECT_NEAR(alphaSum(rgba), area, 0.08 * area) << static_cast<int>(shape);
  }
}

TEST(CoverageMask, TheCoveredBoxHoldsEveryCoveredPixel) {
  std::vector<float> transmit(64 * 64, 1.0f);
  EXPECT_TRUE(CoverageMask::coveredBox(transmit, 64).empty());
  PointLayer p;
  p.markers = {{{20.5, 40.5}, 1.5f, {0, 0, 255, 255}, MarkerShape::Square}};
  CoverageMask m;
  m.begin(0, 0, 64, 64);
  m.add({"nodes", true, p, LayerRole::Nodes}, kUnit);
  m.rasterise(transmit);
  const auto box = CoverageMask::coveredBox(transmit, 64);
  // The square spans x 19..22 and y (64 - 40.5) +- 1.5 = 22..25 (its edges antialiased).
  EXPECT_EQ(box.x0, 19);
  EXPECT_EQ(box.x1, 22);
  EXPECT_EQ(box.y0, 22);
  EXPECT_EQ(box.y1, 25);
  std::vector<std::uint8_t> rgba;
  CoverageMask::toRgba(transmit, 64, box, {0, 0, 255, 255}, rgba);
  EXPECT_EQ(rgba.size(), 3u * 3u * 4u);
  EXPECT_NEAR(alphaSum(rgba), 9.0, 0.05) << "the whole marker is inside the box";
}

TEST(CoverageMask, OnlyTreesAndUniformSmallNodeMarkersQualify) {
  PolylineLayer thin;
  thin.style = {{0, 0, 0, 150}, 0.75f, std::nullopt};
  thin.addSegment({0, 0}, {1, 1});
  EXPECT_TRUE(maskStyleOf(treeLayer(thin)).has_value());
  EXPECT_FALSE(maskStyleOf({"x", true, thin, LayerRole::Content}).has_value()) << "not a tree";
  EXPECT_FALSE(maskStyleOf({"x", false, thin, LayerRole::Tree}).has_value()) << "hidden";
  PolylineLayer wide = thin;
  wide.style.widthPx = 3.0f;
  EXPECT_FALSE(maskStyleOf(treeLayer(wide)).has_value());
  PolylineLayer dashed = thin;
  dashed.style.dash = Dash{};
  EXPECT_FALSE(maskStyleOf(treeLayer(dashed)).has_value());
  PointLayer nodes;
  nodes.markers = {{{1, 1}, 1.2f, {0, 160, 255, 170}, MarkerShape::Square}, {{2, 2}, 1.2f, {0, 160, 255, 170}, MarkerShape::Square}};
  EXPECT_TRUE(maskStyleOf({"n", true, nodes, LayerRole::Nodes}).has_value());
  nodes.markers[1].color = {255, 0, 0, 255};
  EXPECT_FALSE(maskStyleOf({"n", true, nodes, LayerRole::Nodes}).has_value()) << "two colours";
  nodes.markers[1].color = nodes.markers[0].color;
  nodes.markers[1].shape = MarkerShape::Cross;
  EXPECT_FALSE(maskStyleOf({"n", true, nodes, LayerRole::Nodes}).has_value()) << "a cross";
}

// A dense tree and OPEN markers over a map: masks on and off draw the same picture.
Scene denseScene(std::uint64_t openId) {
  Scene s;
  Panel p;
  p.region = Bounds2{0, 0, 50, 30};
  PolylineLayer tree;
  tree.style = {{0, 0, 0, 150}, 0.75f, std::nullopt};
  std::uint64_t r = 12345;
  auto rnd = [&] {
    r = r * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(r >> 11) / static_cast<double>(1ULL << 53);
  };
  for (int i = 0; i < 4000; ++i) {
    const Point2 a{rnd() * 50, rnd() * 30};
    std::vector<Point2> pts{a};
    for (int k = 1; k < 6; ++k) pts.push_back({pts.back().x + 0.3 + rnd() * 0.2, pts.back().y + (rnd() - 0.5) * 0.3});
    tree.addPolyline(pts);
  }
  p.layers.push_back({"tree/b0", true, tree, LayerRole::Tree});
  PointLayer open;
  for (int i = 0; i < 1500; ++i) open.markers.push_back({{rnd() * 50, rnd() * 30}, 1.2f, {0, 160, 255, 170}, MarkerShape::Square});
  open.contentId = openId;
  p.layers.push_back({"open/b0", true, open, LayerRole::Nodes});
  s.panels.push_back(std::move(p));
  return s;
}

TEST(CoverageMaskRender, MasksDrawWhatGlLinesAndMarkersDraw) {
  OffscreenOptions gl;
  gl.renderer.treeMasks = false;
  auto a = OffscreenRenderer::create(gl);
  auto b = OffscreenRenderer::create();
  if (!a || !b) GTEST_SKIP() << "EGL/OpenGL unavailable";
  const Scene scene = denseScene(newContentId());
  const RgbaImage x = a->render(scene, 800, 500).value();
  const RgbaImage y = b->render(scene, 800, 500).value();
  EXPECT_EQ(b->lastStats().treeMasksBuilt, 2u);
  EXPECT_GT(b->lastStats().treeSegments, 15000u);
  EXPECT_EQ(b->lastStats().treeMarkers, 1500u);
  EXPECT_EQ(b->lastStats().segments, a->lastStats().segments - b->lastStats().treeSegments) << "the tree left the GL path";
  std::size_t differing = 0;
  double sumA = 0, sumB = 0;
  for (std::size_t i = 0; i < x.pixels.size(); i += 4) {
    int m = 0;
    for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(x.pixels[i + c] - y.pixels[i + c]));
    differing += m > 24;
    sumA += x.pixels[i], sumB += y.pixels[i];
  }
  // The golden tests' tolerance: at most 0.5 % of the pixels off by more than 24 in a channel.
  EXPECT_LT(static_cast<double>(differing), 0.005 * 800 * 500) << differing << " pixels differ";
  EXPECT_NEAR(sumB / sumA, 1.0, 0.01) << "the same ink overall";
}

TEST(CoverageMaskRender, MasksAreReusedUntilWhatTheyDrawChanges) {
  auto r = OffscreenRenderer::create();
  if (!r) GTEST_SKIP() << "EGL/OpenGL unavailable";
  const std::uint64_t id = newContentId();
  Scene scene = denseScene(id);
  (void)r->render(scene, 640, 400).value();
  EXPECT_EQ(r->lastStats().treeMasksBuilt, 2u);
  (void)r->render(scene, 640, 400).value();
  EXPECT_EQ(r->lastStats().treeMasksBuilt, 0u);
  EXPECT_EQ(r->lastStats().treeMasksReused, 2u);
  // New markers under a new id: that mask only is rebuilt.
  std::get<PointLayer>(scene.panels[0].layers[1].content).markers.pop_back();
  std::get<PointLayer>(scene.panels[0].layers[1].content).contentId = newContentId();
  (void)r->render(scene, 640, 400).value();
  EXPECT_EQ(r->lastStats().treeMasksBuilt, 1u);
  // Unnamed markers are never taken from the cache.
  std::get<PointLayer>(scene.panels[0].layers[1].content).contentId = 0;
  (void)r->render(scene, 640, 400).value();
  (void)r->render(scene, 640, 400).value();
  EXPECT_EQ(r->lastStats().treeMasksBuilt, 1u);
  // Another view of the same tree: rebuilt.
  scene.panels[0].region = Bounds2{5, 5, 40, 25};
  (void)r->render(scene, 640, 400).value();
  EXPECT_EQ(r->lastStats().treeMasksBuilt, 2u);
}

// Stepping through a search changes its newest block of nodes: after one rebuild, only the block
// that keeps changing is rasterised again, over the others kept from before, and the picture is
// the one a fresh renderer draws.
TEST(CoverageMaskRender, AChangingBlockIsRasterisedAloneOverTheRest) {
  auto r = OffscreenRenderer::create();
  auto fresh = OffscreenRenderer::create();
  if (!r || !fresh) GTEST_SKIP() << "EGL/OpenGL unavailable";
  Scene scene = denseScene(newContentId());
  PolylineLayer& old = std::get<PolylineLayer>(scene.panels[0].layers[0].content);
  PolylineLayer block = old;  // a second block of the tree, drawn after the first
  scene.panels[0].layers.insert(scene.panels[0].layers.begin() + 1, {"tree/b1", true, block, LayerRole::Tree});
  auto grow = [&](int k) {
    auto& b = std::get<PolylineLayer>(scene.panels[0].layers[1].content);
    b.addSegment({1.0 + k, 2.0}, {3.0 + k, 4.0 + k});  // a new content id
    return b.segmentCount();
  };
  (void)r->render(scene, 640, 400).value();
  const std::size_t all = r->lastStats().treeSegments;
  grow(1);
  (void)r->render(scene, 640, 400).value();  // rebuilds once, keeping b0 as the stable part
  for (int k = 2; k < 5; ++k) {
    const std::size_t b1 = grow(k);
    const RgbaImage a = r->render(scene, 640, 400).value();
    EXPECT_EQ(r->lastStats().treeSegments, b1) << "only the changed block, step " << k;
    EXPECT_LT(b1, all);
    const RgbaImage b = fresh->render(scene, 640, 400).value();
    std::size_t differing = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) differing += std::abs(a.pixels[i] - b.pixels[i]) > 1;
    EXPECT_EQ(differing, 0u) << "step " << k;
  }
  // The stable block changes too: everything is rasterised again.
  std::get<PolylineLayer>(scene.panels[0].layers[0].content).addSegment({5, 5}, {6, 6});
  (void)r->render(scene, 640, 400).value();
  EXPECT_GT(r->lastStats().treeSegments, all);
}

}  // namespace
}  // namespace hyposcope::render
