#include "hyposcope/scene/figure.hpp"

#include <algorithm>
#include <sstream>

#include "scene/trace_geometry.hpp"

namespace hyposcope {

Rgba modeColor(Mode mode, const Palette& palette) {
  if (mode == Mode::SH) return palette.singleHypothesis;
  if (mode == Mode::VEH) return palette.everyHypothesis;
  return palette.multiHypothesis;
}

Scene comparisonFigure(const Problem& problem, std::span<const ModeRun> runs, const Palette& pal) {
  // The region: every mode's trajectory, start and goal, with a margin (the maps reach far beyond).
  Bounds2 region{problem.start.x, problem.start.y, problem.start.x, problem.start.y};
  auto grow = [&](double x, double y) {
    region = {std::min(region.minX, x), std::min(region.minY, y), std::max(region.maxX, x), std::max(region.maxY, y)};
  };
  grow(problem.goal.x, problem.goal.y);
  for (const ModeRun& run : runs) {
    for (const auto& q : run.result.trajectory) grow(q.x, q.y);
  }
  const double pad = std::max(6.0, 0.15 * std::max(region.maxX - region.minX, region.maxY - region.minY));
  region = {region.minX - pad, region.minY - pad, region.maxX + pad, region.maxY + pad};

  Scene scene;
  static constexpr const char* kTitles[] = {"newest map (primary)", "previous map", "map before that"};
  for (std::size_t h = 0; h < problem.world.size() && h < 3; ++h) {
    Panel panel;
    panel.region = region;
    panel.title = std::string(kTitles[h]) + " - hypothesis " + std::to_string(h);
    panel.layers.push_back(
        {"maps", true, ImageLayer{std::make_shared<const CostMap>(problem.world.at(h)), ColorMap::grey(), 1.0f},
         LayerRole::Map});
    for (std::size_t i = 0; i < runs.size(); ++i) {
      PolylineLayer line;
      line.style = {modeColor(runs[i].mode, pal), std::max(1.5f, 5.0f - 1.5f * static_cast<float>(i)), std::nullopt};
      scene_detail::DirectedPath path;
      scene_detail::appendTrajectory(path, runs[i].result.trajectory);
      const scene_detail::DirectedPieces pieces = scene_detail::splitByDirection(path);
      const std::string name = "paths/" + std::string(modeName(runs[i].mode));
      if (pieces.reverse.empty()) {
        if (path.points.size() >= 2) line.addPolyline(path.points);
        panel.layers.push_back({name, true, std::move(line)});
        continue;
      }
      // Reverse driving: the reverse runs dashed, a cross at each cusp.
      PolylineLayer reverse;
      reverse.style = line.style;
      reverse.style.dash = scene_detail::kReverseDash;
      for (const auto& run : pieces.forward) line.addPolyline(run);
      for (const auto& run : pieces.reverse) reverse.addPolyline(run);
      PointLayer cusps;
      for (const Point2& c : pieces.cusps) cusps.markers.push_back(scene_detail::cuspMarker(c, pal));
      panel.layers.push_back({name, true, std::move(line)});
      panel.layers.push_back({name + "/reverse", true, std::move(reverse)});
      panel.layers.push_back({name + "/cusps", true, std::move(cusps)});
    }
    PolygonLayer goal;
    goal.polygons.push_back(scene_detail::disc(problem.goal.x, problem.goal.y, problem.goal.positionTolerance,
                                               pal.goal.withAlpha(60), pal.goal));
    goal.polygons.back().strokeWidthPx = 1.0f;
    panel.layers.push_back({"start_goal/region", true, std::move(goal)});
    PointLayer start;
    start.markers.push_back({{problem.start.x, problem.start.y}, 4.0f, pal.start, MarkerShape::Circle});
    panel.layers.push_back({"start_goal/start", true, std::move(start)});
    scene.panels.push_back(std::move(panel));
  }
  for (const ModeRun& run : runs) {
    std::ostringstream label;
    label.precision(3);
    label << modeName(run.mode) << " (" << run.result.pathDuration << " s)";
    scene.legend.entries.push_back({modeColor(run.mode, pal), label.str(), LegendKind::Line});
  }
  scene.legend.entries.push_back({pal.start, "start", LegendKind::Marker});
  scene.legend.entries.push_back({pal.goal, "goal", LegendKind::Patch});
  scene.legend.corner = LegendCorner::Auto;  // the goal often sits where TopRight would be
  return scene;
}

}  // namespace hyposcope
