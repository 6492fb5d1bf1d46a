// The control set: motion primitives from each of the 16 lattice headings (forward ones first,
// then, with lattice.reverse, the reverse ones). Each primitive is a
// smooth path (arcs and straights) that starts on a lattice position with a lattice heading and
// ends exactly on another lattice position with a lattice heading. Generated once per
// (vehicle, lattice) and owned by the planner that built it: no static tables.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "hyposcope/lattice/lattice_state.hpp"
#include "hyposcope/problem/params.hpp"
#include "hyposcope/base/result.hpp"

namespace hyposcope {

// The 16 headings point along the lattice vectors (1,0), (2,1), (1,1), (1,2), (0,1), (-1,2), ...
// so that straight primitives end on lattice positions. Angles are therefore not uniform.
[[nodiscard]] double headingAngle(int heading);
// The heading index nearest to an angle in radians.
[[nodiscard]] int nearestHeading(double angle);
// The lattice vector (dx, dy) of a heading, e.g. heading 1 -> (2, 1). Heading indices wrap mod 16.
[[nodiscard]] std::array<int, 2> headingVector(int heading);
// Longest distance between consecutive samples of a generated primitive.
inline constexpr double kMaxSampleSpacing = 0.1;  // m

struct PrimitiveSample {
  double x = 0.0;          // m, relative to the start position
  double y = 0.0;          // m
  double heading = 0.0;    // rad, absolute
  double curvature = 0.0;  // 1/m, signed (left positive)
  double s = 0.0;          // m of arc length from the start
};

struct Primitive {
  std::uint16_t id = 0;
  std::uint8_t startHeading = 0;
  std::uint8_t endHeading = 0;
  std::int32_t dx = 0;  // lattice units
  std::int32_t dy = 0;
  double length = 0.0;           // m
  double maxAbsCurvature = 0.0;  // 1/m
  // Driven backwards: the vehicle keeps facing along `heading` while it moves the other way
  // (docs/search_space.md, "Reverse motion"). Reverse primitives exist only with lattice.reverse.
  bool reverse = false;
  std::vector<PrimitiveSample> samples;  // s = 0 .. length, consecutive samples <= 0.1 m apart
};

class ControlSet {
 public:
  // Fails (ErrorKind::Invalid) when the parameters give no primitive for some heading.
  [[nodiscard]] static Result<ControlSet> build(const VehicleParams& vehicle, const LatticeParams& lattice);
  // Builds from given primitives (tests and custom sets); ids are reassigned in order.
  [[nodiscard]] static Result<ControlSet> fromPrimitives(std::vector<Primitive> primitives);

  [[nodiscard]] std::size_t size() const { return primitives_.size(); }
  [[nodiscard]] bool empty() const { return primitives_.empty(); }
  [[nodiscard]] const Primitive& at(std::uint16_t id) const { return primitives_.at(id); }
  [[nodiscard]] std::span<const std::uint16_t> idsFrom(int heading) const { return byHeading_.at(heading); }
  // The primitives that end at `heading`: the inverse control set, for predecessors.
  [[nodiscard]] std::span<const std::uint16_t> idsInto(int heading) const { return byEndHeading_.at(heading); }
  [[nodiscard]] const std::vector<Primitive>& all() const { return primitives_; }

 private:
  std::vector<Primitive> primitives_;
  std::vector<std::vector<std::uint16_t>> byHeading_ = std::vector<std::vector<std::uint16_t>>(kNumHeadings);
  std::vector<std::vector<std::uint16_t>> byEndHeading_ = std::vector<std::vector<std::uint16_t>>(kNumHeadings);
};

}  // namespace hyposcope
