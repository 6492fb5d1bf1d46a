// SearchSpace: build, lattice states, goal test and heuristic. Edges are in search_space_edges.cpp.
#include "hyposcope/lattice/search_space.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "hyposcope/lattice/heuristic.hpp"
#include "lattice/search_space_impl.hpp"

namespace hyposcope {
namespace {

double angleDiff(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * std::numbers::pi)); }

std::vector<std::int32_t> linearOffsets(const std::vector<CellOffset>& cells, int width) {
  std::vector<std::int32_t> out;
  out.reserve(cells.size());
  for (const auto& c : cells) out.push_back(c.dy * width + c.dx);
  return out;
}

std::uint8_t nearestLevel(const std::vector<double>& levels, double v) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < levels.size(); ++i) {
    if (std::abs(levels[i] - v) < std::abs(levels[best] - v)) best = i;
  }
  return static_cast<std::uint8_t>(best);
}

// The speed index table (SearchSpaceState::speedTable): forward levels, then with reverse motion
// the reverse levels (negative) and the two standstill levels.
void fillSpeedTable(SearchSpaceState& m) {
  m.speedTable = m.lattice.speedLevels;
  m.gears.assign(m.speedTable.size(), Gear::Forward);
  if (!m.lattice.reverse) return;
  for (const double v : m.lattice.reverseSpeedLevels) {
    m.speedTable.push_back(-v);
    m.gears.push_back(Gear::Reverse);
  }
  m.speedTable.insert(m.speedTable.end(), {0.0, 0.0});
  m.gears.insert(m.gears.end(), {Gear::StoppedForward, Gear::StoppedReverse});
}

// The start's speed index: the nearest forward level; with reverse motion standstill when 0 is
// nearer (a vehicle at rest may drive off either way).
std::uint8_t startSpeedIndex(const SearchSpaceState& m, double v) {
  const std::uint8_t forward = nearestLevel(m.lattice.speedLevels, v);
  if (!m.lattice.reverse || std::abs(v) >= std::abs(m.lattice.speedLevels[forward] - v)) return forward;
  return static_cast<std::uint8_t>(m.speedTable.size() - 2);  // StoppedForward
}

// Swaths of headings 0..3 are rasterised; the others are their rotations by 90, 180, 270 degrees
// when the control set has the rotated primitive (always, for ControlSet::build), which saves
// three quarters of the rasterisation.
std::vector<Swath> computeSwaths(const ControlSet& controls, const VehicleParams& vehicle, double resolution) {
  std::vector<Swath> swaths(controls.size());
  std::vector<bool> done(controls.size(), false);
  for (const Primitive& p : controls.all()) {
    if (p.startHeading >= 4) continue;
    swaths[p.id] = computeSwath(p, vehicle, resolution);
    done[p.id] = true;
  }
  for (const Primitive& p : controls.all()) {
    if (done[p.id]) continue;
    const int quarters = p.startHeading / 4;
    for (const std::uint16_t qid : controls.idsFrom(p.startHeading % 4)) {
      const Primitive& q = controls.at(qid);
      std::int32_t dx = q.dx, dy = q.dy;
      for (int i = 0; i < quarters; ++i) dx = -std::exchange(dy, dx);
      const bool same = q.reverse == p.reverse && dx == p.dx && dy == p.dy && (q.endHeading + 4 * quarters) % kNumHeadings == p.endHeading &&
                        q.samples.size() == p.samples.size() && std::abs(q.length - p.length) < 1e-9;
      if (!same) continue;
      swaths[p.id] = rotateSwath(swaths[qid], quarters);
      done[p.id] = true;
      break;
    }
    if (!done[p.id]) swaths[p.id] = computeSwath(p, vehicle, resolution);
  }
  return swaths;
}

// The lattice cells (i, j) whose square can hold a goal state: the goal disc's bounding box in
// lattice steps from the start, clamped to the lattice's index range.
struct GoalCells {
  std::int64_t i0, i1, j0, j1;
};

GoalCells goalCells(double gx, double gy, double tol, double sx, double sy, double spacing) {
  const std::int64_t limit = std::int64_t{1} << 22;
  auto lo = [limit](double v) { return std::max(static_cast<std::int64_t>(std::floor(v)), -limit); };
  auto hi = [limit](double v) { return std::min(static_cast<std::int64_t>(std::ceil(v)), limit); };
  return {lo((gx - tol - sx) / spacing), hi((gx + tol - sx) / spacing), lo((gy - tol - sy) / spacing),
          hi((gy + tol - sy) / spacing)};
}

}  // namespace

std::optional<std::size_t> SearchSpaceState::cellOf(const LatticeState& s) const {
  const std::int64_t cx = frame.originX + static_cast<std::int64_t>(s.x) * frame.cellsPerSpacing;
  const std::int64_t cy = frame.originY + static_cast<std::int64_t>(s.y) * frame.cellsPerSpacing;
  if (cx < 0 || cy < 0 || cx >= frame.width || cy >= frame.height) return std::nullopt;
  return frame.index(static_cast<int>(cx), static_cast<int>(cy));
}

std::vector<std::uint8_t> SearchSpaceState::freeMask(FreeSpace fs) const {
  // Count, per cell, the hypotheses in which it is free; then threshold.
  std::vector<std::uint8_t> count(frame.cellCount(), 0);
  const std::size_t layers = fs == FreeSpace::Primary ? 1 : effective.size();
  for (std::size_t h = 0; h < layers; ++h) {
    const std::uint8_t* layer = effective[h].data();
    for (std::size_t i = 0; i < count.size(); ++i) count[i] += layer[i] != kBlockedCost ? 1 : 0;
  }
  const std::uint8_t need = fs == FreeSpace::Any ? 1 : static_cast<std::uint8_t>(layers);
  for (auto& c : count) c = c >= need ? 1 : 0;
  return count;
}

double SearchSpaceState::heuristicFromSteps(const LatticeState& s, const std::vector<std::uint32_t>& steps) const {
  const double px = start.x + s.x * lattice.spacing;
  const double py = start.y + s.y * lattice.spacing;
  const double euclid = std::max(0.0, std::hypot(px - goal.x, py - goal.y) - goal.positionTolerance);
  const auto cell = cellOf(s);
  if (steps.empty() || !cell) return euclid / vehicle.maxSpeed;
  return pathLengthLowerBound(euclid, steps[*cell], frame.resolution) / vehicle.maxSpeed;
}

SearchSpace::SearchSpace() : impl_(std::make_unique<Impl>()) {}
SearchSpace::SearchSpace(SearchSpace&&) noexcept = default;
SearchSpace& SearchSpace::operator=(SearchSpace&&) noexcept = default;
SearchSpace::~SearchSpace() = default;

Result<SearchSpace> SearchSpace::build(const Problem& problem) {
  if (auto r = validate(problem.vehicle); !r.ok()) return r.error();
  if (auto r = validate(problem.lattice); !r.ok()) return r.error();
  if (auto r = validate(problem.planner); !r.ok()) return r.error();
  if (problem.world.size() == 0) return makeError(ErrorKind::Invalid, "search space: the world stack is empty");
  if (!(problem.vehicle.maxSpeed > 0.0) || problem.lattice.speedLevels.front() > problem.vehicle.maxSpeed + 1e-9) {
    return makeError(ErrorKind::Invalid, "search space: the top speed is zero (vehicle.max_speed = " +
                                             std::to_string(problem.vehicle.maxSpeed) +
                                             " m/s is below every lattice speed level)");
  }
  if (problem.lattice.reverse && problem.vehicle.maxReverseSpeed > problem.vehicle.maxSpeed) {
    return makeError(ErrorKind::Invalid, "search space: vehicle.max_reverse_speed = " +
                                             std::to_string(problem.vehicle.maxReverseSpeed) +
                                             " m/s exceeds vehicle.max_speed (the heuristic's top speed)");
  }
  if (problem.lattice.reverse && problem.lattice.reverseSpeedLevels.front() > problem.vehicle.maxReverseSpeed + 1e-9) {
    return makeError(ErrorKind::Invalid, "search space: every lattice.reverse_speed_levels is above "
                                         "vehicle.max_reverse_speed = " +
                                             std::to_string(problem.vehicle.maxReverseSpeed) + " m/s");
  }
  const auto& st = problem.start;
  if (!std::isfinite(st.x) || !std::isfinite(st.y) || !std::isfinite(st.heading) || !std::isfinite(st.speed)) {
    return makeError(ErrorKind::Invalid, "search space: the start has a non-finite value");
  }
  const auto& g = problem.goal;
  if (!std::isfinite(g.x) || !std::isfinite(g.y) || !std::isfinite(g.positionTolerance) || g.positionTolerance < 0.0) {
    return makeError(ErrorKind::Invalid, "search space: the goal needs a finite position and tolerance >= 0");
  }
  auto controls = ControlSet::build(problem.vehicle, problem.lattice);
  if (!controls.ok()) return controls.error();
  auto grid = PlanningGrid::build(problem.world, st.x, st.y, problem.lattice.spacing);
  if (!grid.ok()) return grid.error();

  SearchSpace space;
  Impl& m = *space.impl_;
  m.vehicle = problem.vehicle;
  m.reverseVehicle = problem.vehicle;
  m.reverseVehicle.maxSpeed = std::min(problem.vehicle.maxSpeed, problem.vehicle.maxReverseSpeed);
  m.lattice = problem.lattice;
  fillSpeedTable(m);
  m.planner = problem.planner;
  m.goal = problem.goal;
  m.start = problem.start;
  m.controls = std::move(controls).value();
  m.frame = grid->frame();
  for (std::size_t h = 0; h < grid->numHypotheses(); ++h) {
    m.effective.push_back(effectiveCosts(grid->costs(h), m.planner.unknownPolicy, m.planner.unknownCost));
  }
  m.hypothesisSteps.resize(m.effective.size());

  const int width = m.frame.width;
  m.swathTable.resolution = m.frame.resolution;
  m.swathTable.swaths = computeSwaths(m.controls, m.vehicle, m.frame.resolution);
  m.primitives.reserve(m.controls.size());
  const std::size_t levels = m.levels();
  for (const Primitive& p : m.controls.all()) {
    const Swath& w = m.swathTable.swaths[p.id];
    PrimitiveData d;
    d.cells = linearOffsets(w.cells, width);
    d.centres = linearOffsets(w.centres, width);
    d.minDx = w.minDx;
    d.maxDx = w.maxDx;
    d.minDy = w.minDy;
    d.maxDy = w.maxDy;
    d.reverse = p.reverse;
    const VehicleParams& vehicle = m.vehicleFor(p.reverse);
    d.profile = makeProfileInputs(p, vehicle);
    d.freeTerrain.reserve(levels * levels);
    for (std::size_t a = 0; a < levels; ++a) {
      for (std::size_t b = 0; b < levels; ++b) {
        EdgeKinematics k;  // infeasible: a direction this primitive cannot start or end in
        if (m.compatible(p.reverse, a, b)) k = integrateEdge(d.profile, vehicle, m.speedOf(a), m.speedOf(b), vehicle.maxSpeed);
        if (k.feasible) k.duration = m.edgeCost(p.reverse, a, k.duration);
        d.freeTerrain.push_back(k);
      }
    }
    m.primitives.push_back(std::move(d));
  }
  for (int h = 0; h < kNumHeadings; ++h) {
    const Swath f = computeFootprint(headingAngle(h), m.vehicle, m.frame.resolution);
    auto& fd = m.footprints[static_cast<std::size_t>(h)];
    fd.cells = linearOffsets(f.cells, width);
    fd.minDx = f.minDx;
    fd.maxDx = f.maxDx;
    fd.minDy = f.minDy;
    fd.maxDy = f.maxDy;
  }
  m.startState = LatticeState{0, 0, static_cast<std::uint8_t>(nearestHeading(st.heading)), startSpeedIndex(m, st.speed)};
  return space;
}

std::size_t SearchSpace::numHypotheses() const { return impl_->effective.size(); }
const ControlSet& SearchSpace::controlSet() const { return impl_->controls; }
const LatticeParams& SearchSpace::lattice() const { return impl_->lattice; }
const VehicleParams& SearchSpace::vehicle() const { return impl_->vehicle; }
const GridFrame& SearchSpace::gridFrame() const { return impl_->frame; }
LatticeState SearchSpace::startState() const { return impl_->startState; }

std::uint32_t SearchSpace::stateValidityMask(const LatticeState& s) const {
  const Impl& m = *impl_;
  if (s.heading >= kNumHeadings || !m.cellOf(s)) return 0;
  const FootprintData& f = m.footprints[s.heading];
  const CellIndex c = m.latticeCell(s);
  if (!m.boxInside(c, f.minDx, f.maxDx, f.minDy, f.maxDy)) return 0;
  const std::size_t base = m.frame.index(c.x, c.y);
  std::uint32_t mask = 0;
  for (std::size_t h = 0; h < m.effective.size(); ++h) {
    const std::uint8_t* layer = m.effective[h].data() + base;
    const bool blocked = std::any_of(f.cells.begin(), f.cells.end(),
                                     [&](std::int32_t off) { return layer[off] == kBlockedCost; });
    if (!blocked) mask |= 1u << h;
  }
  return mask;
}

bool SearchSpace::isGoal(const LatticeState& s) const {
  const Impl& m = *impl_;
  const Pose2 p = pose(s);
  if (std::hypot(p.x - m.goal.x, p.y - m.goal.y) > m.goal.positionTolerance + 1e-9) return false;
  if (!m.goal.heading) return true;
  return angleDiff(p.yaw, *m.goal.heading) <= m.goal.headingTolerance + 1e-9;
}

std::vector<LatticeState> SearchSpace::goalStates() const {
  const Impl& m = *impl_;
  const GoalCells g = goalCells(m.goal.x, m.goal.y, m.goal.positionTolerance, m.start.x, m.start.y, m.lattice.spacing);
  std::vector<LatticeState> out;
  for (std::int64_t j = g.j0; j <= g.j1; ++j) {
    for (std::int64_t i = g.i0; i <= g.i1; ++i) {
      for (int h = 0; h < kNumHeadings; ++h) {
        LatticeState s{static_cast<std::int32_t>(i), static_cast<std::int32_t>(j), static_cast<std::uint8_t>(h), 0};
        if (!isGoal(s)) continue;
        for (std::size_t v = 0; v < m.levels(); ++v) {
          s.speed = static_cast<std::uint8_t>(v);
          out.push_back(s);
        }
      }
    }
  }
  return out;
}

bool SearchSpace::goalReachableInPrimary() const {
  const Impl& m = *impl_;
  const GoalCells g = goalCells(m.goal.x, m.goal.y, m.goal.positionTolerance, m.start.x, m.start.y, m.lattice.spacing);
  for (std::int64_t j = g.j0; j <= g.j1; ++j) {
    for (std::int64_t i = g.i0; i <= g.i1; ++i) {
      for (int h = 0; h < kNumHeadings; ++h) {
        const LatticeState s{static_cast<std::int32_t>(i), static_cast<std::int32_t>(j),
                             static_cast<std::uint8_t>(h), 0};
        if (isGoal(s) && (stateValidityMask(s) & 1u) != 0) return true;
      }
    }
  }
  return false;
}

void SearchSpace::prepareHeuristic(FreeSpace freeSpace) {
  Impl& m = *impl_;
  auto& table = m.freeSpaceSteps[static_cast<std::size_t>(freeSpace)];
  if (!table.empty()) return;
  table = goalStepDistances(m.frame, m.freeMask(freeSpace), m.goal.x, m.goal.y, m.goal.positionTolerance);
}

double SearchSpace::heuristic(const LatticeState& s, FreeSpace freeSpace) const {
  return impl_->heuristicFromSteps(s, impl_->freeSpaceSteps[static_cast<std::size_t>(freeSpace)]);
}

void SearchSpace::prepareHeuristicFor(std::size_t hypothesis) {
  Impl& m = *impl_;
  auto& table = m.hypothesisSteps.at(hypothesis);
  if (!table.empty()) return;
  const auto& layer = m.effective[hypothesis];
  std::vector<std::uint8_t> free(layer.size());
  for (std::size_t i = 0; i < layer.size(); ++i) free[i] = layer[i] != kBlockedCost;
  table = goalStepDistances(m.frame, free, m.goal.x, m.goal.y, m.goal.positionTolerance);
}

double SearchSpace::heuristicIn(const LatticeState& s, std::size_t hypothesis) const {
  return impl_->heuristicFromSteps(s, impl_->hypothesisSteps.at(hypothesis));
}

Pose2 SearchSpace::pose(const LatticeState& s) const {
  const Impl& m = *impl_;
  return {m.start.x + s.x * m.lattice.spacing, m.start.y + s.y * m.lattice.spacing, headingAngle(s.heading)};
}

double SearchSpace::speed(const LatticeState& s) const { return impl_->speedTable.at(s.speed); }

std::size_t SearchSpace::speedLevelCount() const { return impl_->levels(); }

bool SearchSpace::reversing(const LatticeState& s) const {
  const Gear g = impl_->gears.at(s.speed);
  return g == Gear::Reverse || g == Gear::StoppedReverse;
}

}  // namespace hyposcope
