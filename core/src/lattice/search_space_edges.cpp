// SearchSpace edges: swath collision checks, per-hypothesis kinematics, trajectories.
// The hot path (successors) reads precomputed offsets and allocates nothing beyond `out`.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "hyposcope/lattice/search_space.hpp"
#include "lattice/search_space_impl.hpp"

namespace hyposcope {
namespace {

// Collision and terrain of one primitive's swath placed at a start cell, per hypothesis.
struct SwathCheck {
  bool inside = false;
  std::uint32_t mask = 0;                        // bit h: no blocked cell in h
  std::array<std::uint8_t, kMaxHypotheses> maxCost{};  // costliest traversable cell, where valid
};

SwathCheck checkSwath(const SearchSpaceState& m, const PrimitiveData& d, const LatticeState& s) {
  SwathCheck r;
  if (!m.cellOf(s)) return r;
  const CellIndex c = m.latticeCell(s);
  if (!m.boxInside(c, d.minDx, d.maxDx, d.minDy, d.maxDy)) return r;
  r.inside = true;
  const std::size_t base = m.frame.index(c.x, c.y);
  for (std::size_t h = 0; h < m.effective.size(); ++h) {
    const std::uint8_t* layer = m.effective[h].data() + base;
    // Cheap pre-check: the cells under the path's centre line.
    bool blocked = false;
    for (const std::int32_t off : d.centres) {
      if (layer[off] == kBlockedCost) {
        blocked = true;
        break;
      }
    }
    if (blocked) continue;
    std::uint8_t worst = 0;
    for (const std::int32_t off : d.cells) worst = std::max(worst, layer[off]);
    if (worst == kBlockedCost) continue;
    r.mask |= 1u << h;
    r.maxCost[h] = worst;
  }
  return r;
}

// Kinematics of the edge in a hypothesis whose swath's costliest cell is maxCost.
EdgeKinematics kinematicsIn(const SearchSpaceState& m, const PrimitiveData& d, std::uint8_t v0, std::uint8_t v1,
                            std::uint8_t maxCost) {
  const EdgeKinematics& free = d.freeTerrain[v0 * m.levels() + v1];
  if (!free.feasible || maxCost == 0) return free;
  const VehicleParams& vehicle = m.vehicleFor(d.reverse);
  const double cap = terrainSpeedCap(vehicle, maxCost);
  if (free.maxSpeed <= cap + kSpeedTolerance) return free;
  // The profile under this cap, integrated once per (v0, v1, cost) and kept: in slow or unknown
  // ground every edge needs it, and it was most of the search's time there.
  const std::size_t levels = m.levels();
  if (d.capped.empty()) d.capped.assign(levels * levels * kCappedCosts, std::numeric_limits<double>::quiet_NaN());
  double& slot = d.capped[(v0 * levels + v1) * kCappedCosts + std::min<std::size_t>(maxCost, kCappedCosts - 1)];
  if (std::isnan(slot)) {
    const EdgeKinematics k = integrateEdge(d.profile, vehicle, m.speedOf(v0), m.speedOf(v1), cap);
    slot = k.feasible ? m.edgeCost(d.reverse, v0, k.duration) : kInfiniteCost;
  }
  EdgeKinematics k;
  k.feasible = std::isfinite(slot);
  k.duration = slot;
  return k;
}

void fillEdge(const SearchSpaceState& m, const Primitive& p, const PrimitiveData& d, const SwathCheck& check,
              const LatticeState& s, std::uint8_t v1, EdgeEval& e) {
  e.to = LatticeState{s.x + p.dx, s.y + p.dy, p.endHeading, v1};
  e.primitive = p.id;
  e.duration.fill(kInfiniteCost);
  e.validityMask = 0;
  e.feasibleMask = 0;
  if (!check.inside) {
    e.verdict = EdgeVerdict::OutsideMap;
    return;
  }
  e.validityMask = check.mask;
  if (!d.freeTerrain[s.speed * m.levels() + v1].feasible) {
    e.verdict = EdgeVerdict::Kinodynamic;
    return;
  }
  for (std::size_t h = 0; h < m.effective.size(); ++h) {
    if (((check.mask >> h) & 1u) == 0) continue;
    const EdgeKinematics k = kinematicsIn(m, d, s.speed, v1, check.maxCost[h]);
    if (!k.feasible) continue;
    e.duration[h] = k.duration;
    e.feasibleMask |= 1u << h;
  }
  e.verdict = (check.mask != 0 && e.feasibleMask == 0) ? EdgeVerdict::Kinodynamic : EdgeVerdict::Kept;
}

// checkSwath for one hypothesis only: whether the swath at s is inside the grid and free in h,
// and its costliest cell there.
struct SwathCheckIn {
  bool usable = false;  // inside the grid and collision-free in h
  std::uint8_t maxCost = 0;
};

SwathCheckIn checkSwathIn(const SearchSpaceState& m, const PrimitiveData& d, const LatticeState& s, std::size_t h) {
  SwathCheckIn r;
  if (!m.cellOf(s)) return r;
  const CellIndex c = m.latticeCell(s);
  if (!m.boxInside(c, d.minDx, d.maxDx, d.minDy, d.maxDy)) return r;
  const std::uint8_t* layer = m.effective[h].data() + m.frame.index(c.x, c.y);
  for (const std::int32_t off : d.centres) {
    if (layer[off] == kBlockedCost) return r;
  }
  std::uint8_t worst = 0;
  for (const std::int32_t off : d.cells) worst = std::max(worst, layer[off]);
  if (worst == kBlockedCost) return r;
  r.usable = true;
  r.maxCost = worst;
  return r;
}

}  // namespace

void SearchSpace::successorsIn(const LatticeState& s, std::size_t h, std::vector<LatticeEdge>& out) const {
  const Impl& m = *impl_;
  out.clear();
  if (s.heading >= kNumHeadings || s.speed >= m.levels() || h >= m.effective.size()) return;
  const auto levels = static_cast<std::uint8_t>(m.levels());
  for (const std::uint16_t id : m.controls.idsFrom(s.heading)) {
    const PrimitiveData& d = m.primitives[id];
    if (!m.canStart(d.reverse, s.speed)) continue;  // the other direction (never without reverse motion)
    const SwathCheckIn check = checkSwathIn(m, d, s, h);
    if (!check.usable) continue;
    const Primitive& p = m.controls.at(id);
    for (std::uint8_t v1 = 0; v1 < levels; ++v1) {
      if (!d.freeTerrain[s.speed * m.levels() + v1].feasible) continue;
      const EdgeKinematics k = kinematicsIn(m, d, s.speed, v1, check.maxCost);
      if (!k.feasible) continue;
      out.push_back({s, LatticeState{s.x + p.dx, s.y + p.dy, p.endHeading, v1}, id, k.duration});
    }
  }
}

void SearchSpace::predecessorsIn(const LatticeState& t, std::size_t h, std::vector<LatticeEdge>& out) const {
  const Impl& m = *impl_;
  out.clear();
  if (t.heading >= kNumHeadings || t.speed >= m.levels() || h >= m.effective.size()) return;
  const auto levels = static_cast<std::uint8_t>(m.levels());
  for (const std::uint16_t id : m.controls.idsInto(t.heading)) {
    const Primitive& p = m.controls.at(id);
    const PrimitiveData& d = m.primitives[id];
    if (!m.canEnd(d.reverse, t.speed)) continue;  // t was not reached in this primitive's direction
    LatticeState from{t.x - p.dx, t.y - p.dy, p.startHeading, 0};
    const SwathCheckIn check = checkSwathIn(m, d, from, h);  // the swath does not depend on speed
    if (!check.usable) continue;
    for (std::uint8_t v0 = 0; v0 < levels; ++v0) {
      if (!d.freeTerrain[v0 * m.levels() + t.speed].feasible) continue;
      const EdgeKinematics k = kinematicsIn(m, d, v0, t.speed, check.maxCost);
      if (!k.feasible) continue;
      from.speed = v0;
      out.push_back({from, t, id, k.duration});
    }
  }
}

std::uint8_t SearchSpace::swathMaxCost(const LatticeState& s, std::uint16_t primitive, std::size_t h) const {
  const Impl& m = *impl_;
  const PrimitiveData& d = m.primitives.at(primitive);
  if (h >= m.effective.size() || !m.cellOf(s)) return 0;
  const CellIndex c = m.latticeCell(s);
  if (!m.boxInside(c, d.minDx, d.maxDx, d.minDy, d.maxDy)) return 0;
  const std::uint8_t* layer = m.effective[h].data() + m.frame.index(c.x, c.y);
  std::uint8_t worst = 0;
  for (const std::int32_t off : d.cells) worst = std::max(worst, layer[off]);
  return worst;
}

void SearchSpace::swathCellsAtLeast(const LatticeState& s, std::uint16_t primitive, std::size_t h,
                                    std::uint8_t minCost, std::vector<std::size_t>& out) const {
  const Impl& m = *impl_;
  const PrimitiveData& d = m.primitives.at(primitive);
  if (h >= m.effective.size() || !m.cellOf(s)) return;
  const CellIndex c = m.latticeCell(s);
  if (!m.boxInside(c, d.minDx, d.maxDx, d.minDy, d.maxDy)) return;
  const std::size_t base = m.frame.index(c.x, c.y);
  const std::uint8_t* layer = m.effective[h].data();
  for (const std::int32_t off : d.cells) {
    const auto i = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(base) + off);
    if (layer[i] >= minCost) out.push_back(i);
  }
}

bool SearchSpace::swathTouchesMarked(const LatticeState& s, std::uint16_t primitive,
                                     const std::vector<std::uint8_t>& marks) const {
  const Impl& m = *impl_;
  const PrimitiveData& d = m.primitives.at(primitive);
  if (!m.cellOf(s) || marks.size() != m.frame.cellCount()) return false;
  const CellIndex c = m.latticeCell(s);
  if (!m.boxInside(c, d.minDx, d.maxDx, d.minDy, d.maxDy)) return false;
  const std::uint8_t* mark = marks.data() + m.frame.index(c.x, c.y);
  return std::any_of(d.cells.begin(), d.cells.end(), [&](std::int32_t off) { return mark[off] != 0; });
}

void SearchSpace::markComponent(std::size_t h, const std::vector<std::size_t>& seeds, std::uint8_t minCost,
                                std::vector<std::uint8_t>& marks) const {
  const Impl& m = *impl_;
  if (h >= m.effective.size()) return;
  marks.resize(m.frame.cellCount(), 0);
  const std::uint8_t* layer = m.effective[h].data();
  const int w = m.frame.width;
  const int ht = m.frame.height;
  std::vector<std::size_t> stack;
  for (const std::size_t i : seeds) {
    if (i < marks.size() && layer[i] >= minCost && marks[i] == 0) {
      marks[i] = 1;
      stack.push_back(i);
    }
  }
  while (!stack.empty()) {
    const std::size_t i = stack.back();
    stack.pop_back();
    const int cx = static_cast<int>(i % static_cast<std::size_t>(w));
    const int cy = static_cast<int>(i / static_cast<std::size_t>(w));
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = cx + dx;
        const int ny = cy + dy;
        if (nx < 0 || ny < 0 || nx >= w || ny >= ht) continue;
        const std::size_t j = m.frame.index(nx, ny);
        if (marks[j] != 0 || layer[j] < minCost) continue;
        marks[j] = 1;
        stack.push_back(j);
      }
    }
  }
}

void SearchSpace::successors(const LatticeState& s, std::vector<EdgeEval>& out) const {
  const Impl& m = *impl_;
  out.clear();
  if (s.heading >= kNumHeadings || s.speed >= m.levels()) return;
  const auto levels = static_cast<std::uint8_t>(m.levels());
  for (const std::uint16_t id : m.controls.idsFrom(s.heading)) {
    const PrimitiveData& d = m.primitives[id];
    const SwathCheck check = checkSwath(m, d, s);
    const Primitive& p = m.controls.at(id);
    if (!m.canStart(d.reverse, s.speed)) continue;  // no reverse edge while moving forward, and vice versa
    for (std::uint8_t v1 = 0; v1 < levels; ++v1) {
      if (!m.compatible(d.reverse, s.speed, v1)) continue;  // always compatible without reverse motion
      fillEdge(m, p, d, check, s, v1, out.emplace_back());
    }
  }
}

EdgeEval SearchSpace::evaluate(const LatticeState& s, std::uint16_t primitive, std::uint8_t endSpeed) const {
  const Impl& m = *impl_;
  const Primitive& p = m.controls.at(primitive);
  if (p.startHeading != s.heading || endSpeed >= m.levels() || s.speed >= m.levels()) {
    throw std::invalid_argument("SearchSpace::evaluate: primitive, heading or speed index does not match");
  }
  const PrimitiveData& d = m.primitives[primitive];
  EdgeEval e;
  fillEdge(m, p, d, checkSwath(m, d, s), s, endSpeed, e);
  return e;
}

void SearchSpace::edgeTrajectory(const LatticeState& from, std::uint16_t primitive, std::uint8_t endSpeed,
                                 std::size_t hypothesis, std::vector<TrajectoryPose>& out) const {
  const Impl& m = *impl_;
  const Primitive& p = m.controls.at(primitive);
  const PrimitiveData& d = m.primitives[primitive];
  if (hypothesis >= m.effective.size() || endSpeed >= m.levels() || from.speed >= m.levels()) {
    throw std::invalid_argument("SearchSpace::edgeTrajectory: hypothesis or speed index out of range");
  }
  const SwathCheck check = checkSwath(m, d, from);
  const std::uint8_t cost = ((check.mask >> hypothesis) & 1u) != 0 ? check.maxCost[hypothesis] : 0;
  std::vector<double> speeds;
  const VehicleParams& vehicle = m.vehicleFor(d.reverse);
  edgeSpeedProfile(d.profile, vehicle, m.speedOf(from.speed), m.speedOf(endSpeed),
                   cost == 0 ? vehicle.maxSpeed : terrainSpeedCap(vehicle, cost), speeds);
  if (d.reverse) {
    for (double& v : speeds) v = -v;  // the direction travels with the trajectory
  }
  const Pose2 origin = pose(from);
  out.clear();
  out.reserve(p.samples.size());
  for (std::size_t i = 0; i < p.samples.size(); ++i) {
    const auto& smp = p.samples[i];
    out.push_back(TrajectoryPose{static_cast<float>(origin.x + smp.x), static_cast<float>(origin.y + smp.y),
                                 static_cast<float>(smp.heading), static_cast<float>(speeds[i])});
  }
}

}  // namespace hyposcope
