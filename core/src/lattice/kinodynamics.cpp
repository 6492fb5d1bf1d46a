#include "hyposcope/lattice/kinodynamics.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "hyposcope/world/cost_map.hpp"

namespace hyposcope {

double terrainSpeedCap(const VehicleParams& vehicle, std::uint8_t maxCost) {
  const double c = std::min<double>(maxCost, kMaxTraversableCost);
  return vehicle.maxSpeed * (1.0 - (1.0 - vehicle.terrainSpeedFloor) * c / kMaxTraversableCost);
}

ProfileInputs makeProfileInputs(const Primitive& primitive, const VehicleParams& vehicle) {
  ProfileInputs in;
  const auto& samples = primitive.samples;
  in.curvatureCap.reserve(samples.size());
  for (const auto& s : samples) {
    const double k = std::abs(s.curvature);
    const double lateral = k > 0.0 ? std::sqrt(vehicle.maxLateralAcceleration / k) : vehicle.maxSpeed;
    in.curvatureCap.push_back(std::min(vehicle.maxSpeed, lateral));
  }
  for (std::size_t i = 1; i < samples.size(); ++i) in.ds.push_back(samples[i].s - samples[i - 1].s);
  in.length = samples.empty() ? 0.0 : samples.back().s - samples.front().s;
  return in;
}

namespace {

// back must hold in.samples() doubles; speeds (optional) receives the profile.
EdgeKinematics integrate(const ProfileInputs& in, const VehicleParams& vehicle, double v0, double v1,
                         double terrainCap, double* back, double* speeds) {
  EdgeKinematics r;
  const std::size_t n = in.samples();
  if (n == 0) return r;
  const double twoA = 2.0 * vehicle.maxAcceleration;
  const double twoD = 2.0 * vehicle.maxDeceleration;
  auto cap = [&](std::size_t i) { return std::min(in.curvatureCap[i], terrainCap); };

  bool feasible = v0 <= cap(0) + kSpeedTolerance && v1 <= cap(n - 1) + kSpeedTolerance;
  // Backward pass from v1: the highest speed at each sample from which v1 is still reachable.
  back[n - 1] = std::min(v1, cap(n - 1));
  for (std::size_t i = n - 1; i-- > 0;) {
    back[i] = std::min(cap(i), std::sqrt(back[i + 1] * back[i + 1] + twoD * in.ds[i]));
  }
  if (back[0] < v0 - kSpeedTolerance) feasible = false;

  // Forward pass from v0, combined with the backward pass on the fly.
  double f = std::min(v0, cap(0));
  double prev = std::min(f, back[0]);
  if (speeds != nullptr) speeds[0] = prev;
  double duration = 0.0;
  double maxSpeed = prev;
  for (std::size_t i = 1; i < n; ++i) {
    f = std::min(cap(i), std::sqrt(f * f + twoA * in.ds[i - 1]));
    const double v = std::min(f, back[i]);
    const double sum = prev + v;
    duration += sum > 0.0 ? 2.0 * in.ds[i - 1] / sum : std::numeric_limits<double>::infinity();
    maxSpeed = std::max(maxSpeed, v);
    if (speeds != nullptr) speeds[i] = v;
    prev = v;
  }
  if (f < v1 - kSpeedTolerance) feasible = false;
  if (!feasible || !std::isfinite(duration)) return r;
  r.feasible = true;
  r.duration = duration;
  r.maxSpeed = maxSpeed;
  return r;
}

constexpr std::size_t kStackSamples = 512;

}  // namespace

EdgeKinematics integrateEdge(const ProfileInputs& in, const VehicleParams& vehicle, double v0, double v1,
                             double terrainCap) {
  const std::size_t n = in.samples();
  if (n <= kStackSamples) {
    std::array<double, kStackSamples> back;  // no allocation in the search's hot path
    return integrate(in, vehicle, v0, v1, terrainCap, back.data(), nullptr);
  }
  std::vector<double> back(n);
  return integrate(in, vehicle, v0, v1, terrainCap, back.data(), nullptr);
}

EdgeKinematics edgeSpeedProfile(const ProfileInputs& in, const VehicleParams& vehicle, double v0, double v1,
                                double terrainCap, std::vector<double>& speeds) {
  const std::size_t n = in.samples();
  std::vector<double> back(n);
  speeds.assign(n, 0.0);
  if (n == 0) return {};
  return integrate(in, vehicle, v0, v1, terrainCap, back.data(), speeds.data());
}

}  // namespace hyposcope
