#include "hyposcope/drive/drive_figure.hpp"

#include <algorithm>
#include <cstdio>

namespace hyposcope {

namespace {
// The plans of the first, second and third shown cycle.
constexpr Rgba kCycleColors[] = {{31, 95, 191, 255}, {230, 120, 20, 255}, {170, 40, 160, 255}};

const DriveCycleRecord* recordAt(const DriveResult& r, int cycle) {
  for (const DriveCycleRecord& c : r.cycles) {
    if (c.cycle == cycle) return &c;
  }
  return nullptr;
}
}  // namespace

Scene driveFigure(std::span<const DriveFigureRun> runs, std::span<const int> cycles, const Palette& pal) {
  const std::size_t shown = std::min<std::size_t>(cycles.size(), 3);
  Bounds2 region{1e300, 1e300, -1e300, -1e300};
  auto grow = [&](double x, double y) {
    region = {std::min(region.minX, x), std::min(region.minY, y), std::max(region.maxX, x), std::max(region.maxY, y)};
  };
  for (const DriveFigureRun& run : runs) {
    for (std::size_t i = 0; i < shown; ++i) {
      const DriveCycleRecord* c = recordAt(*run.result, cycles[i]);
      if (!c) continue;
      grow(c->state.x, c->state.y);
      for (const TrajectoryPose& q : c->plan) grow(q.x, q.y);
    }
  }
  if (region.minX > region.maxX) region = {0, 0, 1, 1};
  const double pad = std::max(4.0, 0.08 * std::max(region.maxX - region.minX, region.maxY - region.minY));
  region = {region.minX - pad, region.minY - pad, region.maxX + pad, region.maxY + pad};

  Scene scene;
  for (const DriveFigureRun& run : runs) {
    Panel panel;
    panel.region = region;
    panel.title = std::string(modeName(run.mode)) + " - " + std::string(driveOutcomeName(run.result->outcome)) + ", " +
                  std::to_string(run.result->sideSwitches) + " side switches";
    for (std::size_t i = 0; i < shown; ++i) {
      const DriveCycleRecord* c = recordAt(*run.result, cycles[i]);
      if (!c || !c->newestMap) continue;
      const ColorMap colors = i == 0 ? ColorMap::grey() : ColorMap::tinted(pal.hypothesisTints[std::min<std::size_t>(i, 2)]);
      panel.layers.push_back({"maps/cycle" + std::to_string(cycles[i]), true, ImageLayer{c->newestMap, colors, i == 0 ? 1.0f : 0.55f},
                              LayerRole::Map});
    }
    for (std::size_t i = 0; i < shown; ++i) {
      const DriveCycleRecord* c = recordAt(*run.result, cycles[i]);
      if (!c) continue;
      PolylineLayer line;
      line.style = {kCycleColors[i], std::max(1.5f, 4.0f - 1.0f * static_cast<float>(i)), std::nullopt};
      std::vector<Point2> pts;
      for (const TrajectoryPose& q : c->plan) pts.push_back({q.x, q.y});
      if (pts.size() >= 2) line.addPolyline(pts);
      panel.layers.push_back({"plans/cycle" + std::to_string(cycles[i]), true, std::move(line)});
      PointLayer at;
      at.markers.push_back({{c->state.x, c->state.y}, 4.0f, kCycleColors[i], MarkerShape::Square});
      panel.layers.push_back({"vehicle/cycle" + std::to_string(cycles[i]), true, std::move(at)});
    }
    scene.panels.push_back(std::move(panel));
  }
  for (std::size_t i = 0; i < shown; ++i) {
    double t = 0.0;
    if (!runs.empty()) {
      if (const DriveCycleRecord* c = recordAt(*runs.front().result, cycles[i])) t = c->time;
    }
    char label[64];
    std::snprintf(label, sizeof label, "plan at cycle %d (t = %.1f s)", cycles[i], t);
    scene.legend.entries.push_back({kCycleColors[i], label, LegendKind::Line});
  }
  scene.legend.corner = LegendCorner::Auto;
  return scene;
}

}  // namespace hyposcope
