#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

#include "hyposcope/lattice/control_set.hpp"
#include "hyposcope/lattice/swath.hpp"

namespace hyposcope {
namespace {

// Separating-axis test of the footprint rectangle (grown by `grow` metres on every side) against
// the square of cell (i, j); squares are [i - 0.5, i + 0.5] r. Positive-area overlap.
bool overlaps(const PrimitiveSample& s, double length, double width, double grow, int i, int j, double r) {
  const double hl = 0.5 * length + grow, hw = 0.5 * width + grow;
  const double c = std::cos(s.heading), sn = std::sin(s.heading);
  const std::array<std::array<double, 2>, 4> rect{{{s.x + c * hl - sn * hw, s.y + sn * hl + c * hw},
                                                   {s.x - c * hl - sn * hw, s.y - sn * hl + c * hw},
                                                   {s.x - c * hl + sn * hw, s.y - sn * hl - c * hw},
                                                   {s.x + c * hl + sn * hw, s.y + sn * hl - c * hw}}};
  const std::array<std::array<double, 2>, 4> sq{{{(i - 0.5) * r, (j - 0.5) * r},
                                                 {(i + 0.5) * r, (j - 0.5) * r},
                                                 {(i + 0.5) * r, (j + 0.5) * r},
                                                 {(i - 0.5) * r, (j + 0.5) * r}}};
  const std::array<std::array<double, 2>, 4> axes{{{1, 0}, {0, 1}, {c, sn}, {-sn, c}}};
  for (const auto& ax : axes) {
    double a0 = 1e300, a1 = -1e300, b0 = 1e300, b1 = -1e300;
    for (const auto& p : rect) {
      const double d = p[0] * ax[0] + p[1] * ax[1];
      a0 = std::min(a0, d);
      a1 = std::max(a1, d);
    }
    for (const auto& p : sq) {
      const double d = p[0] * ax[0] + p[1] * ax[1];
      b0 = std::min(b0, d);
      b1 = std::max(b1, d);
    }
    if (!(a1 > b0 && b1 > a0)) return false;
  }
  return true;
}

std::set<CellOffset> bruteForce(const Primitive& p, const VehicleParams& v, double r, double grow) {
  double minX = 1e300, maxX = -1e300, minY = 1e300, maxY = -1e300;
  for (const auto& s : p.samples) {
    minX = std::min(minX, s.x);
    maxX = std::max(maxX, s.x);
    minY = std::min(minY, s.y);
    maxY = std::max(maxY, s.y);
  }
  const double reach = std::hypot(v.length, v.width) / 2.0 + r;
  std::set<CellOffset> cells;
  for (int j = static_cast<int>(std::floor((minY - reach) / r)); j <= static_cast<int>(std::ceil((maxY + reach) / r)); ++j) {
    for (int i = static_cast<int>(std::floor((minX - reach) / r)); i <= static_cast<int>(std::ceil((maxX + reach) / r)); ++i) {
      for (const auto& s : p.samples) {
        if (overlaps(s, v.length, v.width, grow, i, j, r)) {
          cells.insert({i, j});
          break;
        }
      }
    }
  }
  return cells;
}

void expectSwathMatchesBruteForce(const Swath& w, const Primitive& p, const VehicleParams& v, double r) {
  ASSERT_FALSE(w.cells.empty());
  EXPECT_TRUE(std::is_sorted(w.cells.begin(), w.cells.end(), rowMajorLess));
  EXPECT_EQ(std::adjacent_find(w.cells.begin(), w.cells.end()), w.cells.end()) << "duplicates";
  const std::set<CellOffset> got(w.cells.begin(), w.cells.end());
  // Exact ties (an edge exactly on a cell border) may go either way: the swath must contain every
  // cell the slightly shrunk footprint overlaps, and nothing the slightly grown one misses.
  const std::set<CellOffset> inner = bruteForce(p, v, r, -1e-7);
  const std::set<CellOffset> outer = bruteForce(p, v, r, 1e-7);
  for (const auto& c : inner) EXPECT_TRUE(got.count(c)) << "primitive " << p.id << " misses cell " << c.dx << "," << c.dy;
  for (const auto& c : got) EXPECT_TRUE(outer.count(c)) << "primitive " << p.id << " extra cell " << c.dx << "," << c.dy;
  for (const auto& s : p.samples) EXPECT_TRUE(got.count(cellOf(s.x, s.y, r)));
  for (const auto& c : w.cells) {
    EXPECT_GE(c.dx, w.minDx);
    EXPECT_LE(c.dx, w.maxDx);
    EXPECT_GE(c.dy, w.minDy);
    EXPECT_LE(c.dy, w.maxDy);
  }
}

void expectMatchesBruteForce(const Primitive& p, const VehicleParams& v, double r) {
  expectSwathMatchesBruteForce(computeSwath(p, v, r), p, v, r);
}

TEST(Swath, EveryPrimitiveMatchesBruteForceRasterisation) {
  const VehicleParams v;
  const ControlSet cs = ControlSet::build(v, {}).value();
  for (const Primitive& p : cs.all()) expectMatchesBruteForce(p, v, 0.25);
}

TEST(Swath, MatchesAtOtherResolutionsAndFootprints) {
  VehicleParams v;
  v.length = 0.9;
  v.width = 0.3;  // thinner than a cell at 0.5 m
  const ControlSet cs = ControlSet::build(v, {}).value();
  for (double r : {0.1, 0.5, 1.0}) {
    for (const Primitive& p : cs.all()) expectMatchesBruteForce(p, v, r);
  }
}

TEST(Swath, RotatedSwathsAreTheRotatedPrimitivesSwaths) {
  // The search space rasterises headings 0..3 and rotates their swaths for the other headings.
  const VehicleParams v;
  const ControlSet cs = ControlSet::build(v, {}).value();
  std::size_t checked = 0;
  for (const Primitive& p : cs.all()) {
    if (p.startHeading < 4) continue;
    const int quarters = p.startHeading / 4;
    for (std::uint16_t qid : cs.idsFrom(p.startHeading % 4)) {
      const Primitive& q = cs.at(qid);
      if ((q.endHeading + 4 * quarters) % kNumHeadings != p.endHeading || q.length != p.length) continue;
      expectSwathMatchesBruteForce(rotateSwath(computeSwath(q, v, 0.25), quarters), p, v, 0.25);
      ++checked;
    }
  }
  EXPECT_EQ(checked, cs.size() * 3 / 4);
  const Swath base = computeFootprint(0.3, v, 0.25);
  const Swath back = rotateSwath(rotateSwath(base, 3), 1);
  EXPECT_EQ(back.cells, base.cells);
  EXPECT_NE(rotateSwath(base, 1).cells, base.cells);
}

TEST(Swath, FootprintOfAnAxisAlignedVehicleIsItsCellBlock) {
  VehicleParams v;
  v.length = 1.5;   // +-0.75 m: the ends lie in the middle of cells +-3 (0.625 .. 0.875 m)
  v.width = 1.25;   // +-0.625 m: the sides lie exactly on the border of cells 2 and 3
  const Swath f = computeFootprint(0.0, v, 0.25);
  EXPECT_EQ(f.minDx, -3);
  EXPECT_EQ(f.maxDx, 3);
  EXPECT_EQ(f.minDy, -2);  // cells +-3 only touch the rectangle along a line: no area, not swept
  EXPECT_EQ(f.maxDy, 2);
  EXPECT_EQ(f.cells.size(), 7u * 5u);
  const Swath g = computeFootprint(headingAngle(4), v, 0.25);  // rotated by 90 degrees
  EXPECT_EQ(g.minDx, -2);
  EXPECT_EQ(g.maxDy, 3);
  EXPECT_EQ(g.cells.size(), 35u);
}

TEST(Swath, CellOfRoundsToTheNearestCentre) {
  EXPECT_EQ(cellOf(0.0, 0.0, 0.25), (CellOffset{0, 0}));
  EXPECT_EQ(cellOf(0.124, -0.124, 0.25), (CellOffset{0, 0}));
  EXPECT_EQ(cellOf(0.126, -0.126, 0.25), (CellOffset{1, -1}));
  EXPECT_EQ(cellOf(-1.0, 2.0, 0.5), (CellOffset{-2, 4}));
}

}  // namespace
}  // namespace hyposcope
