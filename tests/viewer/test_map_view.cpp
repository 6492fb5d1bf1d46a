// The map view's geometry: zooming keeps the world point under the cursor in place, panning moves
// the view by the pixels dragged, every panel shows the same region, and picking a pixel gives
// back the world point drawn there.
#include <gtest/gtest.h>

#include "map_view.hpp"
#include "viewer_fixtures.hpp"

namespace hyposcope::viewer {
namespace {

Scene traceScene(DebugSession& s, const PanelArrangement& a) {
  TraceViewOptions o;
  o.panels = panelSpecs(s.hypothesisCount(), a);
  return *s.scene(s.size() - 1, o).value();
}

TEST(MapView, ZoomKeepsTheAnchorAndPanFollowsTheDrag) {
  DebugSession s = testing::recordedSession(Mode::GEGRH);
  const Scene built = traceScene(s, {});
  ASSERT_EQ(built.panels.size(), 3u);
  MapCamera cam;
  cam.fit(*worldBounds(built));
  LayerVisibility layers;
  const int w = 1500, h = 600;
  Scene shown = arrangeScene(built, cam, layers, w, h);
  auto layout = layoutPanels(shown, w, h);
  ASSERT_EQ(layout.size(), 3u);
  // Synchronised: every panel shows the same world rectangle at the same scale.
  for (const auto& p : layout) EXPECT_NEAR(p.transform.scale, layout[0].transform.scale, 1e-9);
  // The pixel under the cursor in panel 1 stays on the same world point after a zoom there.
  const double px = layout[1].viewport.x + 0.3 * layout[1].viewport.width;
  const double py = layout[1].viewport.y + 0.6 * layout[1].viewport.height;
  const auto before = pickPanel(layout, px, py);
  ASSERT_TRUE(before);
  EXPECT_EQ(before->panel, 1u);
  cam.zoomAt({before->world.x, before->world.y}, 2.5);
  shown = arrangeScene(built, cam, layers, w, h);
  layout = layoutPanels(shown, w, h);
  const auto after = pickPanel(layout, px, py);
  ASSERT_TRUE(after);
  EXPECT_NEAR(after->world.x, before->world.x, 1e-6);
  EXPECT_NEAR(after->world.y, before->world.y, 1e-6);
  // Panning 40 px right and 10 px down moves the world under a pixel by that much.
  const double scale = layout[0].transform.scale;
  cam.pan({40.0, 10.0}, scale);
  shown = arrangeScene(built, cam, layers, w, h);
  layout = layoutPanels(shown, w, h);
  const auto panned = pickPanel(layout, px, py);
  ASSERT_TRUE(panned);
  EXPECT_NEAR(panned->world.x, after->world.x - 40.0 / scale, 1e-6);
  EXPECT_NEAR(panned->world.y, after->world.y + 10.0 / scale, 1e-6);
  EXPECT_TRUE(cam.userMoved());
  // Eigen's affine agrees with the renderer's transform both ways.
  const auto& t = layout[2].transform;
  const Eigen::Vector2d p = toAffine(t) * Eigen::Vector2d(3.0, -2.0);
  EXPECT_NEAR(p.x(), t.toPixel(3.0, -2.0)[0], 1e-9);
  EXPECT_NEAR(p.y(), t.toPixel(3.0, -2.0)[1], 1e-9);
  EXPECT_FALSE(pickPanel(layout, -5.0, -5.0));
}

TEST(MapView, ArrangementsAndLayers) {
  EXPECT_EQ(panelSpecs(3, {}).size(), 3u);
  EXPECT_EQ(panelSpecs(5, {}).size(), 3u);
  EXPECT_EQ(panelSpecs(1, {}).size(), 1u);
  const auto overlay = panelSpecs(3, {true, std::nullopt});
  ASSERT_EQ(overlay.size(), 1u);
  EXPECT_EQ(overlay[0].hypotheses, (std::vector<std::uint32_t>{0, 1, 2}));
  const auto only = panelSpecs(3, {false, 1u});
  ASSERT_EQ(only.size(), 1u);
  EXPECT_EQ(only[0].hypotheses, std::vector<std::uint32_t>{1});
  EXPECT_EQ(panelSpecs(2, {false, 2u}).size(), 1u);

  LayerVisibility v;
  EXPECT_TRUE(v.hiddenNames().empty());
  EXPECT_TRUE(v.set("expansions", false));
  EXPECT_FALSE(v.set("no_such_layer", false));
  EXPECT_EQ(v.hiddenNames(), std::vector<std::string>{"expansions"});
}

TEST(MapView, OverlayOpacityReachesEachHypothesisMap) {
  DebugSession s = testing::recordedSession(Mode::GEGRH);
  const Scene built = traceScene(s, {true, std::nullopt});
  LayerVisibility layers;
  layers.mapOpacity = {1.0f, 0.25f, 0.75f};
  MapCamera cam;
  const Scene shown = arrangeScene(built, cam, layers, 800, 600);
  int maps = 0;
  for (const Layer& l : shown.panels[0].layers) {
    if (const auto* img = std::get_if<ImageLayer>(&l.content)) {
      const int h = l.path.back() - '0';
      EXPECT_FLOAT_EQ(img->opacity, layers.mapOpacity[h]) << l.path;
      ++maps;
    }
  }
  EXPECT_EQ(maps, 3);
}

}  // namespace
}  // namespace hyposcope::viewer
