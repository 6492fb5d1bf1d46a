// The control set generator (docs/search_space.md, "Control set").
//
// Primitives are built for the base headings 0 (1,0), 1 (2,1) and 2 (1,1) and mapped to the other
// thirteen headings through the lattice symmetries: a 90-degree rotation (x,y) -> (-y,x) adds 4 to
// the heading, the mirror (x,y) -> (y,x) maps heading h to 4 - h. Every primitive is either a
// straight along its heading's lattice vector or straight + arc + straight with the arc tangent to
// both the start and the end heading line, and ends exactly on a lattice position.
#include "hyposcope/lattice/control_set.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace hyposcope {
namespace {

constexpr std::array<std::array<int, 2>, kNumHeadings> kHeadingVectors{{{1, 0},
                                                                        {2, 1},
                                                                        {1, 1},
                                                                        {1, 2},
                                                                        {0, 1},
                                                                        {-1, 2},
                                                                        {-1, 1},
                                                                        {-2, 1},
                                                                        {-1, 0},
                                                                        {-2, -1},
                                                                        {-1, -1},
                                                                        {-1, -2},
                                                                        {0, -1},
                                                                        {1, -2},
                                                                        {1, -1},
                                                                        {2, -1}}};

// Half-width of the square window of lattice endpoints searched for each turn is capped so that
// extreme parameters (huge radius, tiny spacing) fail with an error instead of running for long.
constexpr int kMaxSearchWindow = 300;
// Longest straight primitive, in lattice spacings (bounds the acceleration-driven length choice).
constexpr double kMaxStraightSpacings = 20.0;

int wrapHeading(int h) { return ((h % kNumHeadings) + kNumHeadings) % kNumHeadings; }

double wrapAngle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);  // [-pi, pi]
  if (a <= -std::numbers::pi) a += 2.0 * std::numbers::pi;
  return a;
}

// Straight (length straight1), then an arc of the given radius turning by `turn` radians (signed,
// left positive), then straight (length straight2). turn == 0 means a plain straight.
struct PathSpec {
  double theta0 = 0.0;
  double straight1 = 0.0;
  double radius = 0.0;
  double turn = 0.0;
  double straight2 = 0.0;
  [[nodiscard]] double arcLength() const { return turn == 0.0 ? 0.0 : radius * std::abs(turn); }
  [[nodiscard]] double length() const { return straight1 + arcLength() + straight2; }
};

PrimitiveSample poseAt(const PathSpec& p, double s) {
  const double c0 = std::cos(p.theta0);
  const double s0 = std::sin(p.theta0);
  if (p.turn == 0.0 || s < p.straight1) {
    return {s * c0, s * s0, p.theta0, 0.0, s};
  }
  const double sign = p.turn > 0.0 ? 1.0 : -1.0;
  const double kappa = sign / p.radius;
  const double arcLen = p.arcLength();
  const double sa = std::min(s - p.straight1, arcLen);
  // Arc centre is at the left (right) normal of the start direction for a left (right) turn.
  const double ax = p.straight1 * c0;
  const double ay = p.straight1 * s0;
  const double cx = ax - sign * p.radius * s0;
  const double cy = ay + sign * p.radius * c0;
  const double th = p.theta0 + kappa * sa;
  const double px = cx + sign * p.radius * std::sin(th);
  const double py = cy - sign * p.radius * std::cos(th);
  if (s - p.straight1 <= arcLen) return {px, py, th, kappa, s};  // the arc owns both its ends
  const double s2 = s - p.straight1 - arcLen;
  return {px + s2 * std::cos(th), py + s2 * std::sin(th), th, 0.0, s};
}

Primitive samplePrimitive(const PathSpec& path, int startHeading, int endHeading, int dx, int dy,
                          double spacing) {
  Primitive prim;
  prim.startHeading = static_cast<std::uint8_t>(startHeading);
  prim.endHeading = static_cast<std::uint8_t>(endHeading);
  prim.dx = dx;
  prim.dy = dy;
  prim.length = path.length();
  prim.maxAbsCurvature = path.turn == 0.0 ? 0.0 : 1.0 / path.radius;
  const int segments = std::max(1, static_cast<int>(std::ceil(prim.length / kMaxSampleSpacing - 1e-9)));
  prim.samples.reserve(static_cast<std::size_t>(segments) + 1);
  for (int i = 0; i <= segments; ++i) {
    const double s = prim.length * static_cast<double>(i) / segments;
    PrimitiveSample p = poseAt(path, s);
    p.heading = wrapAngle(p.heading);
    prim.samples.push_back(p);
  }
  PrimitiveSample& last = prim.samples.back();
  const double ex = dx * spacing;
  const double ey = dy * spacing;
  if (std::hypot(last.x - ex, last.y - ey) > 1e-6 * std::max(1.0, prim.length)) {
    throw std::logic_error("control set: primitive geometry does not reach its lattice endpoint");
  }
  last.x = ex;
  last.y = ey;
  last.s = prim.length;
  last.heading = headingAngle(endHeading);
  return prim;
}

// Applies a lattice symmetry: (x, y) -> (a x + b y, c x + d y) with an orthogonal integer matrix.
Primitive transform(const Primitive& p, int a, int b, int c, int d) {
  const bool reflect = a * d - b * c < 0;
  auto mapHeading = [&](int h) {
    const auto v = kHeadingVectors[static_cast<std::size_t>(h)];
    const std::array<int, 2> w{a * v[0] + b * v[1], c * v[0] + d * v[1]};
    for (int k = 0; k < kNumHeadings; ++k) {
      if (kHeadingVectors[static_cast<std::size_t>(k)] == w) return k;
    }
    throw std::logic_error("control set: symmetry maps a heading off the lattice");
  };
  Primitive q = p;
  q.startHeading = static_cast<std::uint8_t>(mapHeading(p.startHeading));
  q.endHeading = static_cast<std::uint8_t>(mapHeading(p.endHeading));
  q.dx = a * p.dx + b * p.dy;
  q.dy = c * p.dx + d * p.dy;
  for (auto& s : q.samples) {
    const double x = a * s.x + b * s.y;
    const double y = c * s.x + d * s.y;
    const double ux = a * std::cos(s.heading) + b * std::sin(s.heading);
    const double uy = c * std::cos(s.heading) + d * std::sin(s.heading);
    s.x = x;
    s.y = y;
    s.heading = std::atan2(uy, ux);
    if (reflect) s.curvature = -s.curvature;
  }
  q.samples.front().heading = headingAngle(q.startHeading);
  q.samples.back().heading = headingAngle(q.endHeading);
  return q;
}

Primitive rotateQuarter(const Primitive& p, int quarters) {
  Primitive q = p;
  for (int i = 0; i < quarters; ++i) q = transform(q, 0, -1, 1, 0);
  return q;
}

struct TurnCandidate {
  bool found = false;
  int dx = 0, dy = 0;
  PathSpec path;
};

// The shortest turn from startHeading to endHeading ending on a lattice point with an arc radius
// of at least minRadius; the largest tangent arc is used for each endpoint (shortest and gentlest).
TurnCandidate searchTurn(int startHeading, int endHeading, double minRadius, double spacing) {
  const double th0 = headingAngle(startHeading);
  const double th1 = headingAngle(endHeading);
  const double turn = wrapAngle(th1 - th0);
  const double u0x = std::cos(th0), u0y = std::sin(th0);
  const double u1x = std::cos(th1), u1y = std::sin(th1);
  const double cross01 = u0x * u1y - u0y * u1x;
  const double halfTan = std::tan(std::abs(turn) / 2.0);
  const int window = std::min(kMaxSearchWindow, static_cast<int>(std::ceil(3.0 * minRadius / spacing)) + 4);
  TurnCandidate best;
  double bestLength = 0.0;
  for (int j = -window; j <= window; ++j) {
    for (int i = -window; i <= window; ++i) {
      const double px = i * spacing;
      const double py = j * spacing;
      // P = a u0 + b u1: a along the start line to the lines' intersection, b from it to P.
      const double a = (px * u1y - py * u1x) / cross01;
      const double b = (u0x * py - u0y * px) / cross01;
      if (a <= 1e-12 || b <= 1e-12) continue;
      const double t = std::min(a, b);
      const double radius = t / halfTan;
      if (radius < minRadius) continue;
      PathSpec path{th0, a - t, radius, turn, b - t};
      if (path.straight1 < 1e-12) path.straight1 = 0.0;
      if (path.straight2 < 1e-12) path.straight2 = 0.0;
      const double len = path.length();
      const bool better = !best.found || len < bestLength - 1e-9 ||
                          (len < bestLength + 1e-9 && radius > best.path.radius + 1e-9);
      if (better) {
        best = {true, i, j, path};
        bestLength = len;
      }
    }
  }
  return best;
}

// Length of the long straight: long enough for the largest speed-level step the vehicle may take
// (v_{i+1}^2 - v_i^2) / (2 a), at least two lattice vectors, at most kMaxStraightSpacings.
int longStraightMultiple(const VehicleParams& vehicle, const LatticeParams& lattice, int heading) {
  double target = 0.0;
  double prev = -1.0;
  for (double v : lattice.speedLevels) {
    if (v > vehicle.maxSpeed + 1e-9) break;
    if (prev >= 0.0) target = std::max(target, (v * v - prev * prev) / (2.0 * vehicle.maxAcceleration));
    prev = v;
  }
  const auto vec = kHeadingVectors[static_cast<std::size_t>(heading)];
  const double unit = std::hypot(vec[0], vec[1]) * lattice.spacing;
  target = std::min(target, kMaxStraightSpacings * lattice.spacing);
  return std::max(2, static_cast<int>(std::ceil(target / unit - 1e-9)));
}

Primitive straight(int heading, int multiple, double spacing) {
  const auto v = kHeadingVectors[static_cast<std::size_t>(heading)];
  const double len = std::hypot(v[0], v[1]) * spacing * multiple;
  return samplePrimitive(PathSpec{headingAngle(heading), len, 0.0, 0.0, 0.0}, heading, heading,
                         v[0] * multiple, v[1] * multiple, spacing);
}

Result<Primitive> turnPrimitive(int startHeading, int delta, const VehicleParams& vehicle, double spacing) {
  const int endHeading = wrapHeading(startHeading + delta);
  const TurnCandidate c = searchTurn(startHeading, endHeading, vehicle.minTurningRadius, spacing);
  if (!c.found) {
    return makeError(ErrorKind::Invalid,
                     "control set: no turn from heading " + std::to_string(startHeading) + " to " +
                         std::to_string(endHeading) + " within " + std::to_string(kMaxSearchWindow) +
                         " lattice units for vehicle.min_turning_radius = " +
                         std::to_string(vehicle.minTurningRadius) + " m and lattice.spacing = " +
                         std::to_string(spacing) + " m");
  }
  return samplePrimitive(c.path, startHeading, endHeading, c.dx, c.dy, spacing);
}

// The primitives of one base heading (0, 1 or 2), ordered: straights, then turns by |delta|.
Result<std::vector<Primitive>> basePrimitives(int base, const VehicleParams& vehicle,
                                              const LatticeParams& lattice) {
  std::vector<Primitive> out;
  out.push_back(straight(base, 1, lattice.spacing));
  const int multiple = longStraightMultiple(vehicle, lattice, base);
  if (multiple > 1) out.push_back(straight(base, multiple, lattice.spacing));
  for (int delta : {1, 2}) {
    auto left = turnPrimitive(base, delta, vehicle, lattice.spacing);
    if (!left.ok()) return left.error();
    Primitive right;
    if (base == 0) {
      right = transform(*left, 1, 0, 0, -1);  // reflection about the x axis keeps heading 0
    } else if (base == 2) {
      right = transform(*left, 0, 1, 1, 0);  // the mirror keeps heading 2
    } else {
      auto r = turnPrimitive(base, -delta, vehicle, lattice.spacing);
      if (!r.ok()) return r.error();
      right = std::move(r).value();
    }
    out.push_back(std::move(left).value());
    out.push_back(std::move(right));
  }
  return out;
}

// The same path driven backwards: positions as p's, the vehicle facing opposite to p's direction
// of travel all along. p from heading h + 8 becomes a reverse primitive from heading h.
Primitive reversed(const Primitive& p) {
  Primitive q = p;
  q.reverse = true;
  q.startHeading = static_cast<std::uint8_t>(wrapHeading(p.startHeading + kNumHeadings / 2));
  q.endHeading = static_cast<std::uint8_t>(wrapHeading(p.endHeading + kNumHeadings / 2));
  for (auto& s : q.samples) s.heading = wrapAngle(s.heading + std::numbers::pi);
  q.samples.front().heading = headingAngle(q.startHeading);
  q.samples.back().heading = headingAngle(q.endHeading);
  return q;
}

// Reverse motion reuses the short straight and the turns; the long straight exists for the
// forward speed steps, which reverse speeds (at most max_reverse_speed) do not need.
bool reversible(const Primitive& p) {
  const auto v = kHeadingVectors[static_cast<std::size_t>(p.startHeading)];
  return p.startHeading != p.endHeading || (p.dx == v[0] && p.dy == v[1]);
}

}  // namespace

double headingAngle(int heading) {
  // The 16 angles, computed once: searches ask for them at every pose.
  static const std::array<double, kNumHeadings> angles = [] {
    std::array<double, kNumHeadings> a{};
    for (std::size_t h = 0; h < a.size(); ++h) {
      a[h] = std::atan2(static_cast<double>(kHeadingVectors[h][1]), static_cast<double>(kHeadingVectors[h][0]));
    }
    return a;
  }();
  return angles[static_cast<std::size_t>(wrapHeading(heading))];
}

int nearestHeading(double angle) {
  if (!std::isfinite(angle)) return 0;
  int best = 0;
  double bestDiff = 10.0;
  for (int h = 0; h < kNumHeadings; ++h) {
    const double d = std::abs(wrapAngle(angle - headingAngle(h)));
    if (d < bestDiff - 1e-12) {
      bestDiff = d;
      best = h;
    }
  }
  return best;
}

std::array<int, 2> headingVector(int heading) {
  return kHeadingVectors[static_cast<std::size_t>(wrapHeading(heading))];
}

Result<ControlSet> ControlSet::build(const VehicleParams& vehicle, const LatticeParams& lattice) {
  if (auto r = validate(vehicle); !r.ok()) return r.error();
  if (auto r = validate(lattice); !r.ok()) return r.error();
  std::array<std::vector<Primitive>, 3> base;
  for (int b = 0; b < 3; ++b) {
    auto prims = basePrimitives(b, vehicle, lattice);
    if (!prims.ok()) return prims.error();
    base[static_cast<std::size_t>(b)] = std::move(prims).value();
  }
  std::vector<Primitive> all;
  for (int h = 0; h < kNumHeadings; ++h) {
    const int quarter = h / 4;
    const int r = h % 4;
    for (const Primitive& p : base[static_cast<std::size_t>(r == 3 ? 1 : r)]) {
      all.push_back(rotateQuarter(r == 3 ? transform(p, 0, 1, 1, 0) : p, quarter));
    }
  }
  if (lattice.reverse) {
    const std::size_t forward = all.size();
    for (std::size_t i = 0; i < forward; ++i) {
      if (reversible(all[i])) all.push_back(reversed(all[i]));
    }
  }
  return fromPrimitives(std::move(all));
}

Result<ControlSet> ControlSet::fromPrimitives(std::vector<Primitive> primitives) {
  if (primitives.empty()) return makeError(ErrorKind::Invalid, "control set: no primitives");
  if (primitives.size() > 0xFFFFu) {
    return makeError(ErrorKind::TooLarge, "control set: more than 65535 primitives");
  }
  ControlSet set;
  for (std::size_t i = 0; i < primitives.size(); ++i) {
    Primitive& p = primitives[i];
    if (p.startHeading >= kNumHeadings || p.endHeading >= kNumHeadings) {
      return makeError(ErrorKind::Invalid, "control set: primitive " + std::to_string(i) + " has a heading outside 0..15");
    }
    if (p.samples.empty()) {
      return makeError(ErrorKind::Invalid, "control set: primitive " + std::to_string(i) + " has no samples");
    }
    p.id = static_cast<std::uint16_t>(i);
    set.byHeading_[p.startHeading].push_back(p.id);
    set.byEndHeading_[p.endHeading].push_back(p.id);
  }
  set.primitives_ = std::move(primitives);
  return set;
}

}  // namespace hyposcope
