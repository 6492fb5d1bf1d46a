#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <tuple>

#include "hyposcope/lattice/control_set.hpp"

namespace hyposcope {
namespace {

double angleDiff(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * std::numbers::pi)); }

ControlSet buildDefault(VehicleParams v = {}, LatticeParams l = {}) {
  auto cs = ControlSet::build(v, l);
  EXPECT_TRUE(cs.ok()) << (cs.ok() ? "" : cs.error().describe());
  return std::move(cs).value();
}

TEST(Headings, AnglesFollowLatticeVectorsAndRoundTrip) {
  EXPECT_NEAR(headingAngle(0), 0.0, 1e-12);
  EXPECT_NEAR(headingAngle(1), std::atan2(1.0, 2.0), 1e-12);
  EXPECT_NEAR(headingAngle(2), std::numbers::pi / 4, 1e-12);
  EXPECT_NEAR(headingAngle(4), std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(std::abs(headingAngle(8)), std::numbers::pi, 1e-12);
  EXPECT_EQ(headingVector(5), (std::array<int, 2>{-1, 2}));
  EXPECT_EQ(headingVector(15), (std::array<int, 2>{2, -1}));
  for (int h = 0; h < kNumHeadings; ++h) {
    EXPECT_EQ(nearestHeading(headingAngle(h)), h);
    EXPECT_EQ(nearestHeading(headingAngle(h) + 2.0 * std::numbers::pi), h);
    EXPECT_EQ(nearestHeading(headingAngle(h) + 0.05), h);
    const auto v = headingVector(h);
    EXPECT_NEAR(headingAngle(h), std::atan2(v[1], v[0]), 1e-12);
  }
  EXPECT_EQ(nearestHeading(0.2), 0);   // 0.2 rad is nearer 0 than atan(1/2) = 0.4636
  EXPECT_EQ(nearestHeading(0.3), 1);
}

TEST(ControlSet, EveryPrimitiveEndsExactlyOnItsLatticeState) {
  const LatticeParams lattice;
  const ControlSet cs = buildDefault();
  for (const Primitive& p : cs.all()) {
    ASSERT_GE(p.samples.size(), 2u);
    const auto& first = p.samples.front();
    const auto& last = p.samples.back();
    EXPECT_EQ(first.x, 0.0);
    EXPECT_EQ(first.y, 0.0);
    EXPECT_LT(angleDiff(first.heading, headingAngle(p.startHeading)), 1e-9) << p.id;
    EXPECT_NEAR(last.x, p.dx * lattice.spacing, 1e-12) << p.id;
    EXPECT_NEAR(last.y, p.dy * lattice.spacing, 1e-12) << p.id;
    EXPECT_LT(angleDiff(last.heading, headingAngle(p.endHeading)), 1e-9) << p.id;
    EXPECT_NEAR(last.s, p.length, 1e-12);
    // The geometry itself reaches the endpoint: the second-to-last sample is one step (chord of an
    // arc of at most 0.1 m, within 1e-4 m of its length) before it.
    const auto& prev = p.samples[p.samples.size() - 2];
    EXPECT_NEAR(std::hypot(last.x - prev.x, last.y - prev.y), last.s - prev.s, 1e-4) << p.id;
  }
}

TEST(ControlSet, SamplesAreDenseContinuousAndWithinTheTurningRadius) {
  VehicleParams v;
  const ControlSet cs = buildDefault(v);
  for (const Primitive& p : cs.all()) {
    double maxK = 0.0;
    for (std::size_t i = 0; i < p.samples.size(); ++i) {
      const auto& s = p.samples[i];
      EXPECT_LE(std::abs(s.curvature), 1.0 / v.minTurningRadius + 1e-12) << p.id;
      maxK = std::max(maxK, std::abs(s.curvature));
      if (i == 0) continue;
      const auto& a = p.samples[i - 1];
      EXPECT_LE(s.s - a.s, kMaxSampleSpacing + 1e-12) << p.id;
      EXPECT_GT(s.s, a.s);
      // Chord never longer than the arc between samples; heading change bounded by curvature.
      EXPECT_LE(std::hypot(s.x - a.x, s.y - a.y), s.s - a.s + 1e-9) << p.id;
      EXPECT_LE(angleDiff(s.heading, a.heading), (s.s - a.s) / v.minTurningRadius + 1e-9) << p.id;
    }
    EXPECT_NEAR(maxK, p.maxAbsCurvature, 1e-12) << p.id;
  }
}

TEST(ControlSet, EveryHeadingHasStraightsAndTurnsByOneAndTwo) {
  const ControlSet cs = buildDefault();
  for (int h = 0; h < kNumHeadings; ++h) {
    std::multiset<int> deltas;
    for (std::uint16_t id : cs.idsFrom(h)) {
      const Primitive& p = cs.at(id);
      EXPECT_EQ(p.startHeading, h);
      EXPECT_EQ(p.id, id);
      int d = (p.endHeading - h + kNumHeadings) % kNumHeadings;
      if (d > kNumHeadings / 2) d -= kNumHeadings;
      deltas.insert(d);
    }
    EXPECT_GE(deltas.count(0), 1u) << h;
    for (int d : {-2, -1, 1, 2}) EXPECT_EQ(deltas.count(d), 1u) << "heading " << h << " delta " << d;
  }
}

TEST(ControlSet, RotationAndMirrorMapTheSetOntoItself) {
  const ControlSet cs = buildDefault();
  using Key = std::tuple<int, int, int, int, long>;  // start, end, dx, dy, length in micrometres
  std::set<Key> keys;
  for (const Primitive& p : cs.all()) keys.insert({p.startHeading, p.endHeading, p.dx, p.dy, std::lround(p.length * 1e6)});
  for (const Primitive& p : cs.all()) {
    const long len = std::lround(p.length * 1e6);
    // 90 degrees: (x, y) -> (-y, x), heading + 4.
    EXPECT_TRUE(keys.count({(p.startHeading + 4) % 16, (p.endHeading + 4) % 16, -p.dy, p.dx, len})) << p.id;
    // Mirror: (x, y) -> (y, x), heading h -> 4 - h.
    EXPECT_TRUE(keys.count({(20 - p.startHeading) % 16, (20 - p.endHeading) % 16, p.dy, p.dx, len})) << p.id;
  }
  // Samples follow the symmetry too: heading 4's first primitive is heading 0's rotated.
  const Primitive& a = cs.at(cs.idsFrom(0)[2]);
  const Primitive& b = cs.at(cs.idsFrom(4)[2]);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    EXPECT_NEAR(b.samples[i].x, -a.samples[i].y, 1e-12);
    EXPECT_NEAR(b.samples[i].y, a.samples[i].x, 1e-12);
    EXPECT_NEAR(b.samples[i].curvature, a.samples[i].curvature, 1e-12);
  }
}

TEST(ControlSet, TurnsAreTheShortestFeasibleOnes) {
  // Heading 0 -> 2 on a 1 m lattice with R >= 2 m: (1, 1) lies on the end heading's line through
  // the start (no room for an arc), so the shortest is (2, 1): the lines meet 1 m ahead, and the
  // largest tangent arc there has R = 1 m / tan(22.5 deg) = 2.414 m.
  const ControlSet cs = buildDefault();
  bool found = false;
  for (std::uint16_t id : cs.idsFrom(0)) {
    const Primitive& p = cs.at(id);
    if (p.endHeading != 2) continue;
    found = true;
    EXPECT_EQ(p.dx, 2);
    EXPECT_EQ(p.dy, 1);
    EXPECT_NEAR(1.0 / p.maxAbsCurvature, 1.0 / std::tan(std::numbers::pi / 8), 1e-9);
  }
  EXPECT_TRUE(found);
  // A tighter radius allows a shorter or equal turn; a wider one never a shorter.
  VehicleParams tight;
  tight.minTurningRadius = 0.5;
  VehicleParams wide;
  wide.minTurningRadius = 6.0;
  const ControlSet t = buildDefault(tight);
  const ControlSet w = buildDefault(wide);
  const ControlSet d = buildDefault();
  for (std::size_t i = 0; i < d.size(); ++i) {
    EXPECT_LE(t.at(static_cast<std::uint16_t>(i)).length, d.at(static_cast<std::uint16_t>(i)).length + 1e-9);
    EXPECT_GE(w.at(static_cast<std::uint16_t>(i)).length, d.at(static_cast<std::uint16_t>(i)).length - 1e-9);
    EXPECT_LE(w.at(static_cast<std::uint16_t>(i)).maxAbsCurvature, 1.0 / 6.0 + 1e-12);
  }
}

TEST(ControlSet, OtherSpacingsStillEndOnTheLattice) {
  LatticeParams l;
  l.spacing = 0.4;
  const ControlSet cs = buildDefault({}, l);
  for (const Primitive& p : cs.all()) {
    EXPECT_NEAR(p.samples.back().x, p.dx * 0.4, 1e-12);
    EXPECT_NEAR(p.samples.back().y, p.dy * 0.4, 1e-12);
  }
  EXPECT_EQ(cs.size(), 6u * kNumHeadings);
}

TEST(ControlSet, InvalidParametersAndEmptySetsAreErrors) {
  VehicleParams v;
  v.minTurningRadius = -1.0;
  EXPECT_EQ(ControlSet::build(v, {}).error().kind, ErrorKind::Invalid);
  LatticeParams l;
  l.spacing = 0.0;
  EXPECT_EQ(ControlSet::build({}, l).error().kind, ErrorKind::Invalid);
  // A radius far beyond the endpoint search window yields no turn: reported, not an empty set.
  VehicleParams huge;
  huge.minTurningRadius = 100.0;
  LatticeParams fine;
  fine.spacing = 0.05;
  const auto r = ControlSet::build(huge, fine);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::Invalid);
  EXPECT_NE(r.error().message.find("min_turning_radius"), std::string::npos);
  EXPECT_FALSE(ControlSet::fromPrimitives({}).ok());
}

TEST(ControlSet, FromPrimitivesReassignsIdsAndIndexesByHeading) {
  Primitive a;
  a.id = 77;
  a.startHeading = 3;
  a.endHeading = 3;
  a.samples.push_back({});
  Primitive b = a;
  b.startHeading = 0;
  auto cs = ControlSet::fromPrimitives({a, b, a});
  ASSERT_TRUE(cs.ok());
  EXPECT_EQ(cs->at(0).id, 0);
  EXPECT_EQ(cs->at(2).id, 2);
  ASSERT_EQ(cs->idsFrom(3).size(), 2u);
  EXPECT_EQ(cs->idsFrom(3)[1], 2);
  EXPECT_EQ(cs->idsFrom(0)[0], 1);
  EXPECT_TRUE(cs->idsFrom(5).empty());
  Primitive bad = a;
  bad.startHeading = 16;
  EXPECT_FALSE(ControlSet::fromPrimitives({bad}).ok());
}

}  // namespace
}  // namespace hyposcope
