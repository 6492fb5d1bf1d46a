// Hand-built scenes shared by the render tests. Every coordinate is chosen so the tests can name
// pixels that belong to exactly one primitive.
#pragma once

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "hyposcope/scene/scene.hpp"

namespace hyposcope::testing {

// 8 x 8 m, 32 x 32 cells of 0.25 m at the origin.
inline constexpr double kRes = 0.25;

struct BasicWorld {
  std::shared_ptr<const CostMap> map;
  std::vector<Point2> solution{{1, 1}, {3.8, 4.2}, {6.5, 4.6}, {7, 7}};
  Point2 start{1, 1};
  Point2 goal{7, 7};
  CellIndex lethalA{6, 23};   // centre of block A
  CellIndex lethalB{20, 9};   // centre of block B
  CellIndex freeCell{16, 28};
  CellIndex costlyCell{13, 25};  // cost 128
  CellIndex unknownCell{30, 28};
};

inline BasicWorld basicWorld() {
  BasicWorld w;
  auto m = CostMap::create(32, 32, kRes, {0, 0, 0}).value();
  auto fill = [&](int x0, int x1, int y0, int y1, std::uint8_t c) {
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) m.setCellCost(x, y, c);
  };
  fill(4, 9, 20, 27, kLethalCost);    // block A: x 1..2.5, y 5..7
  fill(18, 23, 6, 13, kLethalCost);   // block B: x 4.5..6, y 1.5..3.5
  fill(12, 14, 20, 31, 128);          // a costly band
  fill(29, 31, 26, 31, kUnknownCost); // unknown top-right corner
  w.map = std::make_shared<const CostMap>(std::move(m));
  return w;
}

inline PolylineLayer expansionFan(Point2 centre, const Palette& pal) {
  PolylineLayer l;
  l.style = {pal.expansions, 1.5f, std::nullopt};
  for (int k = 0; k <= 6; ++k) {
    const double a = k * std::numbers::pi / 12.0;
    for (int r = 0; r < 4; ++r) {
      const double r0 = 0.6 * r, r1 = 0.6 * (r + 1);
      l.addSegment({centre.x + r0 * std::cos(a), centre.y + r0 * std::sin(a)},
                   {centre.x + r1 * std::cos(a), centre.y + r1 * std::sin(a)});
    }
  }
  return l;
}

inline Scene basicScene(const BasicWorld& w, const Palette& pal = Palette::paper()) {
  Panel p;
  p.region = w.map->worldBounds();
  p.layers.push_back({"maps", true, ImageLayer{w.map, ColorMap::grey(), 1.0f}});
  p.layers.push_back({"expansions", true, expansionFan(w.start, pal)});
  PolylineLayer sol;
  sol.style = {pal.solution, 4.0f, std::nullopt};
  sol.addPolyline(w.solution);
  p.layers.push_back({"solution", true, sol});
  PointLayer sg;
  sg.markers.push_back({w.start, 6.0f, pal.start, MarkerShape::Circle, {0, 0, 0, 255}, 1.5f});
  sg.markers.push_back({w.goal, 7.0f, pal.goal, MarkerShape::Diamond, {0, 0, 0, 255}, 1.5f});
  p.layers.push_back({"start_goal", true, sg});
  p.scaleBar = false;
  Scene s;
  s.panels.push_back(std::move(p));
  return s;
}

// Three hypotheses side by side plus an overlay panel, with titles, a legend and scale bars: the
// kind of figure the paper shows.
inline Scene figureScene(const Palette& pal = Palette::paper()) {
  std::vector<std::shared_ptr<const CostMap>> maps;
  for (int h = 0; h < 3; ++h) {
    auto m = CostMap::create(40, 40, 0.25, {0, 0, 0}).value();
    for (int y = 0; y < 40; ++y)
      for (int x = 0; x < 40; ++x) {
        const bool wall = x >= 18 && x <= 21 && (y < 14 + 4 * h || y > 24 + 4 * h);
        const bool blob = std::hypot(x - (8 + 6 * h), y - 30) < 4.0;
        if (wall || blob) m.setCellCost(x, y, kLethalCost);
        else if (x >= 16 && x <= 23 && (y < 16 + 4 * h || y > 22 + 4 * h)) m.setCellCost(x, y, 160);
      }
    maps.push_back(std::make_shared<const CostMap>(std::move(m)));
  }
  const std::vector<Point2> sh{{1, 5}, {4, 5}, {5.2, 5.0}, {6, 5.2}, {9, 8}};
  const std::vector<Point2> mh{{1, 5}, {3.5, 4.6}, {5.0, 4.9}, {6.5, 5.4}, {9, 8}};
  Scene s;
  for (int h = 0; h < 3; ++h) {
    Panel p;
    p.title = h == 0 ? "H0 primary" : "H" + std::to_string(h);
    p.layers.push_back({"maps", true, ImageLayer{maps[static_cast<std::size_t>(h)], ColorMap::grey(), 1.0f}});
    PolylineLayer sol;
    sol.style = {h == 0 ? pal.solution : pal.secondaryReroute, 3.0f, h == 0 ? std::nullopt : std::optional<Dash>(Dash{6, 4})};
    sol.addPolyline(mh);
    p.layers.push_back({"solution", true, sol});
    PointLayer sg;
    sg.markers.push_back({{1, 5}, 5.0f, pal.start, MarkerShape::Circle, {0, 0, 0, 255}, 1.0f});
    sg.markers.push_back({{9, 8}, 6.0f, pal.goal, MarkerShape::Diamond, {0, 0, 0, 255}, 1.0f});
    sg.markers.push_back({{5.0, 4.9}, 5.0f, pal.divergence, MarkerShape::Cross});
    sg.markers.push_back({{6.5, 5.4}, 4.0f, pal.invalid, MarkerShape::Square});
    p.layers.push_back({"start_goal", true, sg});
    s.panels.push_back(std::move(p));
  }
  Panel overlay;
  overlay.title = "overlay";
  for (int h = 0; h < 3; ++h) {
    overlay.layers.push_back({"maps", true, ImageLayer{maps[static_cast<std::size_t>(h)],
                                                       ColorMap::tinted(pal.hypothesisTint(static_cast<std::size_t>(h))), 0.6f}});
  }
  PolylineLayer shLine, mhLine;
  shLine.style = {pal.singleHypothesis, 3.0f, std::nullopt};
  shLine.addPolyline(sh);
  mhLine.style = {pal.multiHypothesis, 3.0f, std::nullopt};
  mhLine.addPolyline(mh);
  overlay.layers.push_back({"sh_path", true, shLine});
  overlay.layers.push_back({"mh_path", true, mhLine});
  PolygonLayer fp;
  fp.polygons.push_back({{{0.6, 4.7}, {1.6, 4.7}, {1.8, 5.0}, {1.6, 5.3}, {0.6, 5.3}}, Rgba{0, 0, 0, 60}, {0, 0, 0, 255}, 1.0f});
  overlay.layers.push_back({"footprint", true, fp});
  TextLayer labels;
  labels.labels.push_back({{9, 8}, "goal", {0, 0, 0, 255}, 8.0f, TextAlign::Right, -8.0f, 0.0f});
  overlay.layers.push_back({"labels", true, labels});
  s.panels.push_back(std::move(overlay));
  s.layout.columns = 2;
  s.legend.corner = LegendCorner::BottomRight;
  s.legend.entries = {{pal.singleHypothesis, "SH", LegendKind::Line},
                      {pal.multiHypothesis, "MH", LegendKind::Line},
                      {pal.hypothesisTint(0), "H0", LegendKind::Patch},
                      {pal.hypothesisTint(1), "H1", LegendKind::Patch},
                      {pal.hypothesisTint(2), "H2", LegendKind::Patch}};
  return s;
}

}  // namespace hyposcope::testing
