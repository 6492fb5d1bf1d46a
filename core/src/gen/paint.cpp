#include "paint.hpp"

#include <algorithm>
#include <cmath>

#include "hyposcope/base/rng.hpp"

namespace hyposcope::gen {

void paintTerrain(CostMap& map, double amplitude, std::uint64_t seed) {
  Rng rng = Rng::derive(seed, 0x7E77A1);
  struct Wave {
    double kx, ky, phase, weight;
  };
  Wave waves[4];
  double total = 0.0;
  for (auto& w : waves) {
    const double wavelength = rng.uniform(12.0, 40.0);
    const double angle = rng.uniform(0.0, 6.283185307179586);
    w = {std::cos(angle) * 6.283185307179586 / wavelength,
         std::sin(angle) * 6.283185307179586 / wavelength, rng.uniform(0.0, 6.283185307179586),
         rng.uniform(0.5, 1.0)};
    total += w.weight;
  }
  const double r = map.resolution();
  for (int cy = 0; cy < map.height(); ++cy) {
    for (int cx = 0; cx < map.width(); ++cx) {
      const double x = (cx + 0.5) * r;
      const double y = (cy + 0.5) * r;
      double v = 0.0;
      for (const auto& w : waves) v += w.weight * std::sin(w.kx * x + w.ky * y + w.phase);
      // Only the upper half of the wave field costs anything: open ground stays mostly free.
      const double c = std::max(0.0, v / total) * amplitude;
      map.mutableData()[static_cast<std::size_t>(cy) * map.width() + cx] =
          static_cast<std::uint8_t>(std::lround(c));
    }
  }
}

void paintDisc(CostMap& map, double lx, double ly, double radius, std::uint8_t cost) {
  const double r = map.resolution();
  const int x0 = std::max(0, static_cast<int>(std::floor((lx - radius) / r)));
  const int x1 = std::min(map.width() - 1, static_cast<int>(std::floor((lx + radius) / r)));
  const int y0 = std::max(0, static_cast<int>(std::floor((ly - radius) / r)));
  const int y1 = std::min(map.height() - 1, static_cast<int>(std::floor((ly + radius) / r)));
  const double r2 = radius * radius;
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      const double px = (cx + 0.5) * r - lx;
      const double py = (cy + 0.5) * r - ly;
      if (px * px + py * py > r2) continue;
      auto& cell = map.mutableData()[static_cast<std::size_t>(cy) * map.width() + cx];
      if (cell == kUnknownCost || cell == kLethalCost) continue;
      cell = std::max(cell, cost);
    }
  }
}

std::vector<std::pair<std::size_t, std::uint8_t>> cellsWithin(const CostMap& map, double lx,
                                                              double ly, double radius) {
  std::vector<std::pair<std::size_t, std::uint8_t>> out;
  if (!(radius > 0.0)) return out;
  const double r = map.resolution();
  const int x0 = std::max(0, static_cast<int>(std::floor((lx - radius) / r)));
  const int x1 = std::min(map.width() - 1, static_cast<int>(std::floor((lx + radius) / r)));
  const int y0 = std::max(0, static_cast<int>(std::floor((ly - radius) / r)));
  const int y1 = std::min(map.height() - 1, static_cast<int>(std::floor((ly + radius) / r)));
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      const double px = (cx + 0.5) * r - lx;
      const double py = (cy + 0.5) * r - ly;
      if (px * px + py * py > radius * radius) continue;
      const std::size_t i = static_cast<std::size_t>(cy) * map.width() + cx;
      out.emplace_back(i, map.data()[i]);
    }
  }
  return out;
}

namespace {

double wrapAngle(double a) {
  while (a > M_PI) a -= 2 * M_PI;
  while (a < -M_PI) a += 2 * M_PI;
  return a;
}

}  // namespace

void maskToSensor(CostMap& map, const PerceptionParams& p, const Pose2& robot) {
  const double r = map.resolution();
  const double range2 = p.sensorRange * p.sensorRange;
  for (int cy = 0; cy < map.height(); ++cy) {
    for (int cx = 0; cx < map.width(); ++cx) {
      const double dx = (cx + 0.5) * r - robot.x;
      const double dy = (cy + 0.5) * r - robot.y;
      const double d2 = dx * dx + dy * dy;
      bool visible = d2 <= range2;
      if (visible && d2 > 4.0)
        visible = std::abs(wrapAngle(std::atan2(dy, dx) - robot.yaw)) <= p.fieldOfView / 2;
      if (!visible)
        map.mutableData()[static_cast<std::size_t>(cy) * map.width() + cx] = kUnknownCost;
    }
  }
}

}  // namespace hyposcope::gen
