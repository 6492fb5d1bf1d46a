// Speed profiles along one edge: a primitive traversed from speed v0 to speed v1 under the
// vehicle's longitudinal acceleration and deceleration limits, a lateral-acceleration cap from the
// curvature, and a terrain cap from the costliest traversable cell under the edge's swath.
// See docs/search_space.md, "Speed profiles".
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "hyposcope/lattice/control_set.hpp"
#include "hyposcope/problem/params.hpp"

namespace hyposcope {

// Speed allowed over terrain whose costliest traversable cell is maxCost (0..253):
// maxSpeed * (1 - (1 - terrainSpeedFloor) * maxCost / 253).
[[nodiscard]] double terrainSpeedCap(const VehicleParams& vehicle, std::uint8_t maxCost);

// What the profile integration needs from a primitive, precomputed once per (primitive, vehicle).
struct ProfileInputs {
  std::vector<double> ds;            // ds[i] = s[i+1] - s[i]; one fewer than the samples
  std::vector<double> curvatureCap;  // per sample: min(maxSpeed, sqrt(maxLateralAcceleration / |k|))
  double length = 0.0;
  [[nodiscard]] std::size_t samples() const { return curvatureCap.size(); }
};
[[nodiscard]] ProfileInputs makeProfileInputs(const Primitive& primitive, const VehicleParams& vehicle);

struct EdgeKinematics {
  bool feasible = false;
  double duration = std::numeric_limits<double>::infinity();  // s; infinite when infeasible
  double maxSpeed = 0.0;                                      // m/s along the profile
};

// Bidirectional integration. cap_i = min(curvatureCap_i, terrainCap); forward pass from v0 with
// maxAcceleration, backward pass from v1 with maxDeceleration (both clamped to the caps); the
// profile is their pointwise minimum. Infeasible when v0 > cap_0, v1 > cap_end, the forward pass
// ends below v1, or the backward pass starts below v0 (it cannot slow down to v1 in time).
// Between samples v^2 is linear in s (constant acceleration), so the time of a step is
// 2 ds / (v_i + v_{i+1}): the trapezoid rule on the sampled speeds.
[[nodiscard]] EdgeKinematics integrateEdge(const ProfileInputs& in, const VehicleParams& vehicle, double v0,
                                           double v1, double terrainCap);
// The same, also returning the sampled speeds (one per primitive sample). The speeds are filled
// even when the edge is infeasible (the min of the passes), for display.
EdgeKinematics edgeSpeedProfile(const ProfileInputs& in, const VehicleParams& vehicle, double v0, double v1,
                                double terrainCap, std::vector<double>& speeds);

// Comparison slack for the feasibility tests (m/s).
inline constexpr double kSpeedTolerance = 1e-9;

}  // namespace hyposcope
