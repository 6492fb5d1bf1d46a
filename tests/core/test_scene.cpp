#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "hyposcope/scene/scene.hpp"

namespace hyposcope {
namespace {

std::shared_ptr<const CostMap> makeMap(int w, int h, double res, Pose2 origin) {
  auto m = CostMap::create(w, h, res, origin).value();
  return std::make_shared<const CostMap>(std::move(m));
}

TEST(Scene, PolylineLayerStoresPolylinesFlat) {
  PolylineLayer l;
  l.style.color = {1, 2, 3, 255};
  l.addPolyline(std::vector<Point2>{{0, 0}, {1, 0}, {1, 1}});
  l.addSegment({2, 2}, {3, 3});
  l.addPolyline(std::vector<Point2>{{5, 5}}, Rgba{9, 9, 9, 255});
  ASSERT_EQ(l.polylineCount(), 3u);
  EXPECT_EQ(l.segmentCount(), 3u);  // 2 + 1 + 0
  EXPECT_EQ(l.polyline(0).size(), 3u);
  EXPECT_EQ(l.polyline(1)[1], (Point2{3, 3}));
  EXPECT_EQ(l.polyline(2).size(), 1u);
  EXPECT_EQ(l.color(0), (Rgba{1, 2, 3, 255}));
  EXPECT_EQ(l.color(2), (Rgba{9, 9, 9, 255}));
  EXPECT_THROW((void)l.polyline(3), std::out_of_range);
}

TEST(Scene, PolylineLayerContentIdNamesItsContent) {
  PolylineLayer a;
  EXPECT_EQ(a.contentId(), 0u) << "empty";
  a.addSegment({0, 0}, {1, 0});
  const std::uint64_t first = a.contentId();
  EXPECT_NE(first, 0u);
  a.style.widthPx = 3.0f;  // style is not content
  EXPECT_EQ(a.contentId(), first);
  a.addSegment({1, 0}, {2, 0});
  EXPECT_NE(a.contentId(), first) << "every addition is new content";
  a.addPolyline(std::vector<Point2>{{0, 0}, {0, 1}}, Rgba{1, 2, 3, 255});
  const PolylineLayer copy = a;
  EXPECT_EQ(copy.contentId(), a.contentId()) << "a copy holds the same content";
  PolylineLayer b;
  b.addSegment({0, 0}, {1, 0});  // the same points as a's first state, a different layer
  EXPECT_NE(b.contentId(), first);
  EXPECT_NE(b.contentId(), a.contentId());
  PolylineLayer moved = std::move(a);
  EXPECT_EQ(moved.contentId(), copy.contentId());
  EXPECT_EQ(a.contentId(), 0u);  // NOLINT(bugprone-use-after-move): the moved-from state is specified
  EXPECT_EQ(a.polylineCount(), 0u);  // NOLINT(bugprone-use-after-move)
  EXPECT_EQ(a.points().size(), 0u);  // NOLINT(bugprone-use-after-move)
  b = std::move(moved);
  EXPECT_EQ(b.contentId(), copy.contentId());
  EXPECT_EQ(b.polylineCount(), 3u);
  EXPECT_TRUE(b.hasPerPolylineColors());
  EXPECT_EQ(moved.contentId(), 0u);  // NOLINT(bugprone-use-after-move)
}

TEST(Scene, PrimitiveCountsPerLayerKind) {
  PolylineLayer pl;
  for (int i = 0; i < 7; ++i) pl.addSegment({0, 0}, {1.0 * i, 1});
  PointLayer pts;
  pts.markers.resize(3);
  PolygonLayer polys;
  polys.polygons.resize(2);
  TextLayer text;
  text.labels.resize(4);
  EXPECT_EQ(primitiveCount(Layer{"expansions", true, pl}), 7u);
  EXPECT_EQ(primitiveCount(Layer{"start_goal", true, pts}), 3u);
  EXPECT_EQ(primitiveCount(Layer{"footprint", true, polys}), 2u);
  EXPECT_EQ(primitiveCount(Layer{"labels", true, text}), 4u);
  EXPECT_EQ(primitiveCount(Layer{"maps", true, ImageLayer{makeMap(4, 4, 1, {}), {}, 1}}), 1u);
  EXPECT_EQ(primitiveCount(Layer{"maps", true, ImageLayer{}}), 0u);
}

TEST(Scene, WorldBoundsUnionVisibleLayersOnly) {
  Panel p;
  p.layers.push_back({"maps", true, ImageLayer{makeMap(10, 5, 0.5, {2, 3, 0}), {}, 1}});  // [2,7]x[3,5.5]
  PointLayer pts;
  pts.markers.push_back({{-1, 4}});
  p.layers.push_back({"start_goal", true, pts});
  PointLayer far;
  far.markers.push_back({{100, 100}});
  p.layers.push_back({"hidden", false, far});
  const auto b = worldBounds(p);
  ASSERT_TRUE(b);
  EXPECT_DOUBLE_EQ(b->minX, -1);
  EXPECT_DOUBLE_EQ(b->minY, 3);
  EXPECT_DOUBLE_EQ(b->maxX, 7);
  EXPECT_DOUBLE_EQ(b->maxY, 5.5);
  EXPECT_FALSE(worldBounds(Panel{}));

  Scene s;
  s.panels.push_back(p);
  Panel q;
  PolylineLayer line;
  line.addSegment({0, -10}, {1, 0});
  q.layers.push_back({"solution", true, line});
  s.panels.push_back(q);
  const auto sb = worldBounds(s);
  ASSERT_TRUE(sb);
  EXPECT_DOUBLE_EQ(sb->minY, -10);
  EXPECT_DOUBLE_EQ(sb->maxX, 7);
}

TEST(Scene, FitRegionKeepsAspectAndCentres) {
  // A 20 x 10 m region in a 200 x 200 px viewport at (10, 10): 10 px/m, centred vertically.
  const ViewTransform t = fitRegion({0, 0, 20, 10}, {10, 10, 200, 200});
  EXPECT_DOUBLE_EQ(t.scale, 10.0);
  const auto tl = t.toPixel(0, 10);  // world top-left
  const auto br = t.toPixel(20, 0);
  EXPECT_DOUBLE_EQ(tl[0], 10.0);
  EXPECT_DOUBLE_EQ(tl[1], 60.0);
  EXPECT_DOUBLE_EQ(br[0], 210.0);
  EXPECT_DOUBLE_EQ(br[1], 160.0);
  const Point2 back = t.toWorld(110.0, 110.0);
  EXPECT_NEAR(back.x, 10.0, 1e-12);
  EXPECT_NEAR(back.y, 5.0, 1e-12);
}

TEST(Scene, LayoutPanelsSideBySideWithTitlesAndMargins) {
  Scene s;
  s.layout.marginPx = 10;
  s.layout.titlePx = 20;
  for (int i = 0; i < 3; ++i) {
    Panel p;
    p.title = "H" + std::to_string(i);
    p.region = Bounds2{0, 0, 10, 10};
    s.panels.push_back(p);
  }
  const auto l = layoutPanels(s, 600, 220);
  ASSERT_EQ(l.size(), 3u);
  // Each cell 200 x 220; map area 180 x 180 after margins and title -> 18 px/m.
  for (int i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(l[i].cell.x, 200.0 * i);
    EXPECT_DOUBLE_EQ(l[i].transform.scale, 18.0);
    EXPECT_DOUBLE_EQ(l[i].viewport.x, 200.0 * i + 10);
    EXPECT_DOUBLE_EQ(l[i].viewport.y, 30.0);
    EXPECT_DOUBLE_EQ(l[i].viewport.width, 180.0);
    EXPECT_DOUBLE_EQ(l[i].title.height, 20.0);
  }
  s.layout.columns = 2;
  const auto g = layoutPanels(s, 400, 440);
  EXPECT_DOUBLE_EQ(g[2].cell.x, 0.0);
  EXPECT_DOUBLE_EQ(g[2].cell.y, 220.0);
  EXPECT_TRUE(layoutPanels(Scene{}, 100, 100).empty());
}

TEST(Scene, LayoutWithoutRegionUsesContentBounds) {
  Scene s;
  Panel p;
  p.layers.push_back({"maps", true, ImageLayer{makeMap(100, 50, 0.1, {-5, 0, 0}), {}, 1}});
  s.panels.push_back(p);
  s.layout.marginPx = 0;
  const auto l = layoutPanels(s, 200, 200);
  EXPECT_DOUBLE_EQ(l[0].region.minX, -5.0);
  EXPECT_DOUBLE_EQ(l[0].region.maxX, 5.0);
  EXPECT_DOUBLE_EQ(l[0].transform.scale, 20.0);
  EXPECT_DOUBLE_EQ(l[0].viewport.y, 50.0);
  EXPECT_DOUBLE_EQ(l[0].viewport.height, 100.0);
}

TEST(Scene, FillAreaGrowsTheRegionToTheMapAreaAboutItsCentre) {
  Scene s;
  Panel p;
  p.layers.push_back({"maps", true, ImageLayer{makeMap(100, 50, 0.1, {-5, 0, 0}), {}, 1}});
  s.panels.push_back(p);
  s.layout.marginPx = 0;
  s.layout.fillArea = true;
  // A 10 m x 5 m map in a 200 x 200 area: the region grows to 10 x 10 about (0, 2.5).
  const auto l = layoutPanels(s, 200, 200);
  EXPECT_DOUBLE_EQ(l[0].region.minX, -5.0);
  EXPECT_DOUBLE_EQ(l[0].region.maxX, 5.0);
  EXPECT_DOUBLE_EQ(l[0].region.minY, -2.5);
  EXPECT_DOUBLE_EQ(l[0].region.maxY, 7.5);
  EXPECT_DOUBLE_EQ(l[0].transform.scale, 20.0);
  EXPECT_DOUBLE_EQ(l[0].viewport.y, 0.0);
  EXPECT_DOUBLE_EQ(l[0].viewport.height, 200.0);
  // A wide area grows the width instead; the scale is the one that shows the whole map.
  const auto wide = layoutPanels(s, 400, 100);
  EXPECT_DOUBLE_EQ(wide[0].region.minX, -10.0);
  EXPECT_DOUBLE_EQ(wide[0].region.maxX, 10.0);
  EXPECT_DOUBLE_EQ(wide[0].region.minY, 0.0);
  EXPECT_DOUBLE_EQ(wide[0].viewport.width, 400.0);
  EXPECT_DOUBLE_EQ(wide[0].transform.scale, 20.0);
  // A region already at the area's aspect is kept as it is.
  const auto again = grownToAspect(wide[0].region, {0, 0, 400, 100});
  EXPECT_DOUBLE_EQ(again.minX, -10.0);
  EXPECT_DOUBLE_EQ(again.maxY, 5.0);
}

TEST(Scene, ImageSizeLimits) {
  EXPECT_TRUE(checkImageSize(1, 1).ok());
  EXPECT_TRUE(checkImageSize(kMaxImageSide, kMaxImageSide).ok());
  EXPECT_EQ(checkImageSize(0, 10).error().kind, ErrorKind::Invalid);
  EXPECT_EQ(checkImageSize(10, -3).error().kind, ErrorKind::Invalid);
  EXPECT_EQ(checkImageSize(100000, 10).error().kind, ErrorKind::TooLarge);
  EXPECT_NE(checkImageSize(100000, 10).error().message.find("100000x10"), std::string::npos);
}

TEST(Scene, GreyColorMapOrdersFreeCostlyLethalUnknown) {
  const ColorMap g = ColorMap::grey();
  EXPECT_EQ(costColor(kFreeCost, g), (Rgba{255, 255, 255, 255}));
  EXPECT_EQ(costColor(kLethalCost, g), (Rgba{0, 0, 0, 255}));
  EXPECT_EQ(costColor(kUnknownCost, g), kUnknownGrey);
  int prev = 256;
  for (int c = 1; c <= kMaxTraversableCost; ++c) {
    const Rgba col = costColor(static_cast<std::uint8_t>(c), g);
    EXPECT_EQ(col.r, col.g);
    EXPECT_LE(col.r, prev);
    EXPECT_GT(col.r, 60) << "costly cells must stay distinguishable from lethal";
    EXPECT_LT(col.r, 255) << "costly cells must be distinguishable from free";
    prev = col.r;
  }
}

TEST(Scene, TintColorMapIsTransparentWhereFree) {
  const Rgba red{220, 0, 0, 255};
  const ColorMap t = ColorMap::tinted(red);
  EXPECT_EQ(costColor(kFreeCost, t).a, 0);
  EXPECT_EQ(costColor(kUnknownCost, t).a, 0);
  EXPECT_EQ(costColor(kLethalCost, t), red);
  EXPECT_LT(costColor(10, t).a, costColor(200, t).a);
}

TEST(Scene, ColorizeFlipsRowsSoTheImageIsNorthUp) {
  auto m = CostMap::create(3, 2, 1.0, {}).value();
  m.setCellCost(0, 0, kLethalCost);   // bottom-left in the world
  m.setCellCost(2, 1, kUnknownCost);  // top-right
  const RgbaImage img = colorizeCostMap(m, ColorMap::grey(), 0.5f);
  ASSERT_EQ(img.width, 3);
  ASSERT_EQ(img.height, 2);
  auto px = [&](int x, int y) { return &img.pixels[(static_cast<std::size_t>(y) * 3 + x) * 4]; };
  EXPECT_EQ(px(0, 1)[0], 0);    // image bottom-left: lethal black
  EXPECT_EQ(px(2, 0)[0], kUnknownGrey.r);
  EXPECT_EQ(px(1, 0)[0], 255);
  EXPECT_EQ(px(1, 0)[3], 128);  // opacity 0.5
}

TEST(Scene, PalettesDifferWhereTheyShould) {
  const Palette p = Palette::paper();
  EXPECT_EQ(p.expansions, (Rgba{0, 0, 0, 255}));
  EXPECT_GT(p.solution.g, p.solution.r);                // green
  EXPECT_GT(p.primarySolution.r, p.primarySolution.g);  // red
  EXPECT_EQ(p.secondaryReroute.r, p.secondaryReroute.b);  // magenta
  EXPECT_GT(p.multiHypothesis.b, p.multiHypothesis.r);  // blue
  const Palette cb = Palette::colorBlindSafe();
  EXPECT_EQ(cb.solution, (Rgba{0, 158, 115, 255}));  // Okabe-Ito bluish green
  EXPECT_NE(cb.singleHypothesis, cb.multiHypothesis);
  EXPECT_EQ(p.hypothesisTint(3), p.hypothesisTint(0));
}

TEST(Scene, ScaleBarPicksOneTwoFiveLengths) {
  PanelLayout pl;
  pl.viewport = {0, 0, 500, 500};
  pl.transform.scale = 10.0;  // 500 px = 50 m; a fifth is 10 m
  auto sb = scaleBarLayout(pl);
  EXPECT_DOUBLE_EQ(sb.lengthM, 10.0);
  EXPECT_EQ(sb.label, "10 m");
  EXPECT_DOUBLE_EQ(sb.to[0] - sb.from[0], 100.0);
  pl.transform.scale = 0.04;  // a fifth = 2500 m -> 2 km
  sb = scaleBarLayout(pl);
  EXPECT_EQ(sb.label, "2 km");
  pl.transform.scale = 300.0;  // a fifth = 0.333 m -> 0.2 m
  EXPECT_EQ(scaleBarLayout(pl).label, "0.2 m");
}

TEST(Scene, ScaleBarBoxHoldsTheBarAndItsLabelInsideTheViewport) {
  PanelLayout pl;
  pl.viewport = {20, 30, 400, 300};
  pl.transform.scale = 10.0;
  for (float textPx : {8.0f, 12.0f, 24.0f}) {
    const ScaleBarLayout sb = scaleBarLayout(pl, textPx);
    const PixelRect& b = sb.box;
    // The bar (2 px thick) and its 4 px end ticks.
    EXPECT_TRUE(b.contains(sb.from[0] - 1, sb.from[1] + 1)) << textPx;
    EXPECT_TRUE(b.contains(sb.to[0] + 1, sb.to[1] + 1)) << textPx;
    EXPECT_TRUE(b.contains(sb.from[0], sb.from[1] - 5)) << textPx;
    // The label's text box.
    const double w = textWidthPx(sb.label, textPx), h = textHeightPx(textPx);
    EXPECT_DOUBLE_EQ(sb.labelTopLeft[1] + h + 6, sb.from[1]) << "label 6 px above the bar";
    EXPECT_TRUE(b.contains(sb.labelTopLeft[0], sb.labelTopLeft[1])) << textPx;
    EXPECT_TRUE(b.contains(sb.labelTopLeft[0] + w, sb.labelTopLeft[1] + h)) << textPx;
    // Inside the map area, bottom-left.
    EXPECT_TRUE(pl.viewport.contains(b.x, b.y) && pl.viewport.contains(b.x + b.width, b.y + b.height)) << textPx;
    EXPECT_LT(b.width, pl.viewport.width / 2);
  }
  // A label wider than the bar widens the box.
  pl.viewport = {0, 0, 60, 60};
  pl.transform.scale = 1000.0;  // a fifth of 60 px = 12 mm -> "0.01 m", wider than its 10 px bar
  const ScaleBarLayout sb = scaleBarLayout(pl, 12.0f);
  EXPECT_GT(textWidthPx(sb.label, 12.0f), sb.to[0] - sb.from[0]);
  EXPECT_TRUE(sb.box.contains(sb.labelTopLeft[0] + textWidthPx(sb.label, 12.0f), sb.labelTopLeft[1]));
  EXPECT_EQ(kScaleBarBoxColor.r, 255);
  EXPECT_GT(kScaleBarBoxColor.a, 127);
  EXPECT_LT(kScaleBarBoxColor.a, 255);
}

TEST(Scene, LegendSitsInsideTheLastPanel) {
  Scene s;
  Panel p;
  p.region = Bounds2{0, 0, 10, 10};
  s.panels = {p, p};
  s.legend.entries = {{{0, 170, 0, 255}, "solution", LegendKind::Line},
                      {{0, 0, 0, 255}, "expansions", LegendKind::Line}};
  const auto panels = layoutPanels(s, 400, 200);
  const auto l = legendLayout(s, panels);
  ASSERT_TRUE(l);
  ASSERT_EQ(l->rows.size(), 2u);
  EXPECT_TRUE(panels[1].viewport.contains(l->box.x, l->box.y));
  EXPECT_TRUE(panels[1].viewport.contains(l->box.x + l->box.width, l->box.y + l->box.height));
  EXPECT_GT(l->rows[1].swatch.y, l->rows[0].swatch.y);
  const PixelRect& vp = panels[1].viewport;
  EXPECT_DOUBLE_EQ(l->box.x + l->box.width, vp.x + vp.width - 6.0);  // top right by default
  EXPECT_DOUBLE_EQ(l->box.y, vp.y + 6.0);
  s.legend.corner = LegendCorner::BottomLeft;
  const auto bl = legendLayout(s, panels);
  EXPECT_DOUBLE_EQ(bl->box.x, vp.x + 6.0);
  EXPECT_DOUBLE_EQ(bl->box.y + bl->box.height, vp.y + vp.height - 6.0);
  EXPECT_TRUE(panels[1].viewport.contains(bl->box.x + bl->box.width, bl->box.y + bl->box.height));
  s.legend.visible = false;
  EXPECT_FALSE(legendLayout(s, panels));
}

TEST(Scene, AutoLegendAvoidsTheLinesAndMarkers) {
  Scene s;
  Panel p;
  p.region = Bounds2{0, 0, 10, 10};
  s.panels = {p};
  s.legend.entries = {{{0, 170, 0, 255}, "solution", LegendKind::Line}};
  s.legend.corner = LegendCorner::Auto;
  const auto panels = layoutPanels(s, 200, 200);
  const PixelRect& vp = panels[0].viewport;
  auto corner = [&](const Scene& scene) {
    const auto l = legendLayout(scene, panels).value();
    const bool right = l.box.x - vp.x > vp.x + vp.width - (l.box.x + l.box.width);
    const bool bottom = l.box.y - vp.y > vp.y + vp.height - (l.box.y + l.box.height);
    return std::string(bottom ? "bottom" : "top") + (right ? "-right" : "-left");
  };
  // A straight line of n + 1 evenly spaced points from a to b, as a layer.
  auto line = [](Point2 a, Point2 b, int n) {
    PolylineLayer layer;
    std::vector<Point2> pts;
    for (int i = 0; i <= n; ++i) pts.push_back({a.x + (b.x - a.x) * i / n, a.y + (b.y - a.y) * i / n});
    layer.addPolyline(pts);
    return layer;
  };
  EXPECT_EQ(corner(s), "top-right") << "an empty panel keeps the first corner";
  // A marker (the goal) in the top right corner moves the legend to the top left.
  PointLayer goal;
  goal.markers.push_back({{9.5, 9.5}, 6.0f});
  s.panels[0].layers.push_back({"start_goal", true, goal});
  EXPECT_EQ(corner(s), "top-left");
  // A path along the top edge moves it to the bottom right (bottom left holds the scale bar).
  s.panels[0].layers.push_back({"solution", true, line({0.0, 9.5}, {10.0, 9.5}, 100)});
  EXPECT_EQ(corner(s), "bottom-right");
  // A search tree (its role, not its name) does not count: it fills the map wherever the legend goes.
  Scene tree = s;
  tree.panels[0].layers.push_back({"expansions", true, line({0.0, 0.5}, {10.0, 0.5}, 100), LayerRole::Tree});
  EXPECT_EQ(corner(tree), "bottom-right");
  tree.panels[0].layers.back().role = LayerRole::Content;
  EXPECT_NE(corner(tree), "bottom-right") << "the same line as content is avoided";
  // A dense path in the bottom right leaves the top left, which covers less of the top path;
  // without a scale bar the empty bottom left wins.
  s.panels[0].layers.push_back({"solution", true, line({8.0, 0.5}, {10.0, 0.5}, 200)});
  EXPECT_EQ(corner(s), "top-left");
  s.panels[0].scaleBar = false;
  EXPECT_EQ(corner(s), "bottom-left");
}

TEST(Scene, LabelAlignment) {
  ViewTransform t{1.0, 0.0, 100.0};
  TextLabel lab;
  lab.anchor = {50, 50};  // pixel (50, 50)
  lab.text = "abcd";
  lab.sizePx = 8;
  const double w = textWidthPx("abcd", 8), h = textHeightPx(8);
  ASSERT_GT(w, 0.0);
  // Left-aligned from the anchor, centred vertically on it.
  EXPECT_DOUBLE_EQ(labelTopLeft(lab, t)[0], 50.0);
  EXPECT_DOUBLE_EQ(labelTopLeft(lab, t)[1], 50.0 - h / 2);
  lab.align = TextAlign::Center;
  EXPECT_DOUBLE_EQ(labelTopLeft(lab, t)[0], 50.0 - w / 2);
  lab.align = TextAlign::Right;
  EXPECT_DOUBLE_EQ(labelTopLeft(lab, t)[0], 50.0 - w);
}

}  // namespace
}  // namespace hyposcope
