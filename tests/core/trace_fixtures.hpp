// Deterministic event streams for the trace tests: one event of every kind with awkward values,
// and a synthetic search whose event mix resembles a real one (mostly EdgeGenerated and
// NodeExpanded, occasional reroutes, solutions and revisions). The RNG is our own splitmix64 and
// uses no <random> distributions, so the streams are the same on every platform.
//
// allKindsEvents() and SyntheticSearch(seed) with the default options are frozen: the committed
// samples tests/data/traces/trace_v<N>.hpstrace are compared against them.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <unistd.h>
#include <limits>
#include <string>
#include <vector>

#include "hyposcope/trace/events.hpp"

namespace hyposcope::testing {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::uint64_t below(std::uint64_t n) { return next() % n; }
  double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double range(double lo, double hi) { return lo + (hi - lo) * unit(); }

 private:
  std::uint64_t s_;
};

// One event of each kind, in variant order, with non-trivial and edge values. Without
// `version3Fields`, the fields format version 3 added keep their defaults (the frozen v1 sample).
inline std::vector<Event> allKindsEvents(bool version3Fields = true) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<Event> v;
  auto add = [&](ContextId ctx, double t, EventPayload p) {
    v.push_back(Event{static_cast<std::uint64_t>(v.size()), ctx, t, std::move(p)});
  };
  add(0, 0.0, SearchStarted{Mode::GEGRH, 3, 0, LatticeState{-12, 7, 15, 4}, 2.5, 1.75});
  add(0, 1e-6, IterationStarted{0xFFFFFFFFu, 2.5});
  add(0, 2e-6, NodeExpanded{123456, 17.25, nan});
  add(0, 3e-6, EdgeGenerated{123456, kNoNode, LatticeState{std::numeric_limits<std::int32_t>::min(),
                                                          std::numeric_limits<std::int32_t>::max(), 9, 255},
                             0xFFFF, 0b101, EdgeVerdict::TargetInvalid, -0.0});
  add(0, 4e-6, NodeCostImproved{kNoNode - 1, kNoNode, std::uint16_t(version3Fields ? 0xFFFF : 0), inf, -inf, false, {1.5, inf}});
  add(0, 5e-6, GoalReached{42, std::numeric_limits<double>::denorm_min(),
                           version3Fields ? GoalOutcome::Evaluate : GoalOutcome::Accepted});
  add(0, 6e-6, DivergenceFound{42, 2, kNoNode});
  add(0, 7e-6, RerouteStarted{7, 2, 40, kNoNode, std::numeric_limits<std::int64_t>::min(), 0.125});
  add(7, 8e-6, RerouteFinished{7, true, 12.5, std::numeric_limits<std::uint64_t>::max(),
                               {{1.5f, -2.25f, 3.0f, 0.5f}, {std::numeric_limits<float>::max(), -0.0f, 1e-40f, 4.0f}}});
  add(0, 9e-6, GoalEdgeCostUpdated{42, {10.0, nan, 60.0}, 35.0, 43});
  add(0, 1e-5, GraphRevised{42, 40, 39, {41, 43, 0, kNoNode - 1}});
  add(0, 1.1e-5, SolutionImproved{35.0, 12.75, 2.5, {0, 5, 39, 42}});
  add(0, 1.2e-5, SearchFinished{FinishReason::Cancelled, 99999999999ull, 0.999, 1.0, true});
  // Empty vectors, and a seq jump (seqs need not be consecutive).
  v.push_back(Event{1000, 3, 2.0, RerouteFinished{3, false, 60.0, 0, {}}});
  v.push_back(Event{999, 0, 2.5, GoalEdgeCostUpdated{1, {}, 0.0}});
  v.push_back(Event{1001, 0, nan, GraphRevised{1, 2, kNoNode, {}}});
  v.push_back(Event{1002, 0xFFFFFFFFu, -1.0, SolutionImproved{0.0, 0.0, 1.0, {}}});
  return v;
}

struct SyntheticOptions {
  std::uint32_t hypotheses = 3;
  std::uint32_t expansionsPerSolution = 1500;
  std::uint32_t rerouteExpansions = 120;
  // As the planner emits them: an expansion's edges and cost updates take its time (the default,
  // false, keeps the frozen streams: a clock tick per edge).
  bool edgesShareTime = false;
  // Fill the fields format version 3 added (goal outcome, the cost update's primitive); the
  // frozen v1 and v2 samples leave them at their defaults, as those versions stored nothing.
  bool version3Fields = true;
};

// An endless stream of plausible search events; next() returns them in seq order.
class SyntheticSearch {
 public:
  explicit SyntheticSearch(std::uint64_t seed, SyntheticOptions o = {}) : rng_(seed), o_(o) {}

  Event next() {
    if (queue_.empty()) refill();
    Event e = std::move(queue_.front());
    queue_.pop_front();
    return e;
  }
  std::vector<Event> take(std::size_t n) {
    std::vector<Event> v;
    v.reserve(n);
    while (v.size() < n) v.push_back(next());
    return v;
  }
  // The first n events followed by a SearchFinished.
  std::vector<Event> run(std::size_t n) {
    auto v = take(n);
    v.push_back(Event{seq_++, 0, time_, SearchFinished{FinishReason::TimeLimit, expanded_, time_, epsilon_, solved_}});
    return v;
  }

 private:
  // Times come from a nanosecond clock, as the planner's emitter takes them (ns / 1e9).
  void emit(ContextId ctx, EventPayload p) { queue_.push_back(Event{seq_++, ctx, time_, std::move(p)}); }
  void tick(std::uint64_t lo, std::uint64_t hi) {
    timeNs_ += lo + rng_.below(hi - lo);
    time_ = static_cast<double>(timeNs_) / 1e9;
  }
  // Edge costs repeat: a primitive at a speed pair over a terrain class always costs the same.
  double edgeCost(std::uint16_t primitive, std::uint8_t speed, std::uint64_t terrain) const {
    return (0.5 + 0.11 * (primitive % 8) + 0.07 * (primitive / 8)) / (0.5 + 0.8 * speed) * (1.0 + 0.25 * terrain);
  }

  void expand(ContextId ctx, std::uint32_t& nodes) {
    tick(4000, 14000);
    const NodeId n = nodes > 64 ? nodes - 1 - static_cast<NodeId>(rng_.below(64)) : static_cast<NodeId>(rng_.below(nodes));
    const double g = 0.8 * std::sqrt(static_cast<double>(n)) + rng_.range(0.0, 0.5);
    const double h = std::max(0.0, 80.0 - g + rng_.range(-2.0, 2.0));
    emit(ctx, NodeExpanded{n, g, h});
    ++expanded_;
    const LatticeState base{static_cast<std::int32_t>(n % 200), static_cast<std::int32_t>(n / 200 % 200),
                            static_cast<std::uint8_t>(n % 16), static_cast<std::uint8_t>(n % 5)};
    const int edges = 8 + static_cast<int>(rng_.below(5));
    for (int k = 0; k < edges; ++k) {
      if (!o_.edgesShareTime) tick(200, 900);
      const std::uint64_t r = rng_.below(100);
      const EdgeVerdict verdict = r < 40   ? EdgeVerdict::Kept
                                  : r < 75 ? EdgeVerdict::NotImproving
                                  : r < 85 ? EdgeVerdict::InvalidInMode
                                  : r < 96 ? EdgeVerdict::Kinodynamic
                                  : r < 99 ? EdgeVerdict::OutsideMap
                                           : EdgeVerdict::TargetInvalid;
      const std::uint32_t all = (1u << o_.hypotheses) - 1;
      const std::uint32_t mask = verdict == EdgeVerdict::InvalidInMode ? static_cast<std::uint32_t>(rng_.below(all))
                                 : rng_.below(10) == 0                ? static_cast<std::uint32_t>(rng_.below(all + 1))
                                                                      : all;
      const bool newNode = verdict == EdgeVerdict::Kept && rng_.below(3) != 0;
      const NodeId to = verdict == EdgeVerdict::OutsideMap || verdict == EdgeVerdict::Kinodynamic
                            ? kNoNode
                            : (newNode ? nodes++ : static_cast<NodeId>(rng_.below(nodes)));
      const LatticeState s{base.x + static_cast<std::int32_t>(rng_.below(7)) - 3,
                           base.y + static_cast<std::int32_t>(rng_.below(7)) - 3,
                           static_cast<std::uint8_t>(rng_.below(16)), static_cast<std::uint8_t>(rng_.below(5))};
      const auto primitive = static_cast<std::uint16_t>(rng_.below(24));
      const double cost = edgeCost(primitive, s.speed, rng_.below(4));
      emit(ctx, EdgeGenerated{n, to, s, primitive, mask, verdict, cost});
      if (verdict == EdgeVerdict::Kept) {
        emit(ctx, NodeCostImproved{to, n, o_.version3Fields ? primitive : std::uint16_t(0), g + cost, std::max(0.0, h - cost * 0.9), rng_.below(20) != 0, {}});
      }
    }
  }

  void refill() {
    if (seq_ == 0) {
      emit(0, SearchStarted{Mode::GEGRH, o_.hypotheses, 0, LatticeState{0, 0, 0, 0}, epsilon_, 5.0});
      emit(0, IterationStarted{iteration_++, epsilon_});
      return;
    }
    if (++sinceSolution_ < o_.expansionsPerSolution) {
      expand(0, mainNodes_);
      return;
    }
    sinceSolution_ = 0;
    const NodeId goal = mainNodes_ - 1;
    const double g = 0.8 * std::sqrt(static_cast<double>(goal));
    emit(0, GoalReached{goal, g, o_.version3Fields ? GoalOutcome::Evaluate : GoalOutcome::Accepted});
    emit(0, DivergenceFound{goal, 1, goal / 2});
    const ContextId ctx = nextContext_++;
    emit(0, RerouteStarted{ctx, 1, goal / 2, kNoNode, 20000, 0.25});
    std::uint32_t rerouteNodes = 1;
    for (std::uint32_t i = 0; i < o_.rerouteExpansions; ++i) expand(ctx, rerouteNodes);
    std::vector<TrajectoryPose> traj;
    for (int i = 0; i < 40; ++i) {
      traj.push_back({static_cast<float>(i * 0.5), static_cast<float>(rng_.range(-1, 1)),
                      static_cast<float>(rng_.range(-3.1, 3.1)), static_cast<float>(rng_.range(0, 4))});
    }
    const bool ok = rng_.below(4) != 0;
    emit(0, RerouteFinished{ctx, ok, ok ? g * 1.1 : 60.0, o_.rerouteExpansions, traj});
    std::vector<double> costs(o_.hypotheses, g);
    costs[1] = ok ? g * 1.1 : 60.0;
    double mean = 0;
    for (double c : costs) mean += c / static_cast<double>(costs.size());
    emit(0, GoalEdgeCostUpdated{goal, costs, mean, goal + 1});
    std::vector<NodeId> removed;
    for (int i = 0; i < 50; ++i) removed.push_back(goal / 2 + 1 + static_cast<NodeId>(rng_.below(std::max<NodeId>(1, goal / 2))));
    emit(0, GraphRevised{goal, goal / 2, goal / 2 - 1, removed});
    std::vector<NodeId> path;
    for (NodeId n = 0; n < goal; n += std::max<NodeId>(1, goal / 60)) path.push_back(n);
    path.push_back(goal);
    solved_ = true;
    emit(0, SolutionImproved{mean, g, epsilon_, path});
    epsilon_ = std::max(1.0, epsilon_ - 0.25);
    emit(0, IterationStarted{iteration_++, epsilon_});
  }

  SplitMix64 rng_;
  SyntheticOptions o_;
  std::deque<Event> queue_;
  std::uint64_t seq_ = 0;
  double time_ = 0.0;
  std::uint64_t timeNs_ = 0;
  double epsilon_ = 2.5;
  std::uint32_t iteration_ = 0;
  std::uint32_t mainNodes_ = 1;
  std::uint32_t sinceSolution_ = 0;
  ContextId nextContext_ = 1;
  std::uint64_t expanded_ = 0;
  bool solved_ = false;
};

// Field-by-field equality; doubles and floats compare by bit pattern (so NaN equals NaN).
inline bool bitsEqual(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
inline bool bitsEqual(float a, float b) { return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b); }
inline bool bitsEqual(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!bitsEqual(a[i], b[i])) return false;
  }
  return true;
}
inline bool bitsEqual(const std::vector<TrajectoryPose>& a, const std::vector<TrajectoryPose>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!bitsEqual(a[i].x, b[i].x) || !bitsEqual(a[i].y, b[i].y) || !bitsEqual(a[i].heading, b[i].heading) ||
        !bitsEqual(a[i].speed, b[i].speed)) {
      return false;
    }
  }
  return true;
}

inline bool sameEvent(const Event& a, const Event& b) {
  if (a.seq != b.seq || a.context != b.context || !bitsEqual(a.time, b.time)) return false;
  if (a.payload.index() != b.payload.index()) return false;
  return std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        const T& y = std::get<T>(b.payload);
        if constexpr (std::is_same_v<T, SearchStarted>) {
          return x.mode == y.mode && x.hypotheses == y.hypotheses && x.startNode == y.startNode && x.start == y.start &&
                 bitsEqual(x.epsilon, y.epsilon) && bitsEqual(x.timeLimit, y.timeLimit);
        } else if constexpr (std::is_same_v<T, IterationStarted>) {
          return x.iteration == y.iteration && bitsEqual(x.epsilon, y.epsilon);
        } else if constexpr (std::is_same_v<T, NodeExpanded>) {
          return x.node == y.node && bitsEqual(x.g, y.g) && bitsEqual(x.h, y.h);
        } else if constexpr (std::is_same_v<T, EdgeGenerated>) {
          return x.from == y.from && x.to == y.to && x.toState == y.toState && x.primitive == y.primitive &&
                 x.validityMask == y.validityMask && x.verdict == y.verdict && bitsEqual(x.cost, y.cost);
        } else if constexpr (std::is_same_v<T, NodeCostImproved>) {
          return x.node == y.node && x.parent == y.parent && x.primitive == y.primitive && bitsEqual(x.g, y.g) &&
                 bitsEqual(x.h, y.h) && x.inOpen == y.inOpen && bitsEqual(x.perHypothesis, y.perHypothesis);
        } else if constexpr (std::is_same_v<T, GoalReached>) {
          return x.node == y.node && bitsEqual(x.g, y.g) && x.outcome == y.outcome;
        } else if constexpr (std::is_same_v<T, DivergenceFound>) {
          return x.goalNode == y.goalNode && x.hypothesis == y.hypothesis && x.divergenceNode == y.divergenceNode;
        } else if constexpr (std::is_same_v<T, RerouteStarted>) {
          return x.rerouteContext == y.rerouteContext && x.hypothesis == y.hypothesis && x.from == y.from &&
                 x.target == y.target && x.maxExpansions == y.maxExpansions && bitsEqual(x.timeBudget, y.timeBudget);
        } else if constexpr (std::is_same_v<T, RerouteFinished>) {
          return x.rerouteContext == y.rerouteContext && x.success == y.success && bitsEqual(x.cost, y.cost) &&
                 x.expansions == y.expansions && bitsEqual(x.trajectory, y.trajectory);
        } else if constexpr (std::is_same_v<T, GoalEdgeCostUpdated>) {
          return x.goalNode == y.goalNode && bitsEqual(x.perHypothesisCost, y.perHypothesisCost) &&
                 bitsEqual(x.cost, y.cost);
        } else if constexpr (std::is_same_v<T, GraphRevised>) {
          return x.goalNode == y.goalNode && x.divergenceNode == y.divergenceNode && x.newParent == y.newParent &&
                 x.removed == y.removed;
        } else if constexpr (std::is_same_v<T, SolutionImproved>) {
          return bitsEqual(x.cost, y.cost) && bitsEqual(x.primaryDuration, y.primaryDuration) &&
                 bitsEqual(x.epsilon, y.epsilon) && x.path == y.path;
        } else {
          static_assert(std::is_same_v<T, SearchFinished>, "sameEvent: handle the new event kind");
          return x.reason == y.reason && x.expansions == y.expansions && bitsEqual(x.planningTime, y.planningTime) &&
                 bitsEqual(x.epsilon, y.epsilon) && x.solved == y.solved;
        }
      },
      a.payload);
}

// Index of the first differing event, or -1 when the lists are equal.
inline long firstDifference(const std::vector<Event>& a, const std::vector<Event>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (!sameEvent(a[i], b[i])) return static_cast<long>(i);
  }
  return a.size() == b.size() ? -1 : static_cast<long>(n);
}

// The frozen content of tests/data/traces/trace_v1.hpstrace: every kind with edge values, then a
// synthetic search (seqs shifted past the first part). Never change it; a new format version gets
// its own sample and its own frozen list.
inline std::vector<Event> sampleV1Events() {
  auto v = allKindsEvents(false);
  SyntheticSearch search(20240601, SyntheticOptions{3, 400, 60, false, false});
  for (Event e : search.run(1500)) {
    e.seq += 2000;
    v.push_back(std::move(e));
  }
  return v;
}
inline constexpr std::uint32_t kSampleV1ChunkEvents = 256;
inline const char* kSampleV1Metadata =
    R"({"format":"hyposcope-trace-metadata","version":1,"problem":{"name":"sample_v1"},"mode":"gegrh"})";

// The frozen content of tests/data/traces/trace_v2.hpstrace: the v1 sample's events, then a
// synthetic search timed as the planner times it (an expansion's edges share its time, so most
// records take version 2's short forms), with seqs shifted past the rest. Never change it.
inline std::vector<Event> sampleV2Events() {
  auto v = sampleV1Events();
  SyntheticSearch search(20261214, SyntheticOptions{3, 300, 40, true, false});
  for (Event e : search.run(1500)) {
    e.seq += 10000;
    v.push_back(std::move(e));
  }
  return v;
}

// The frozen content of tests/data/traces/trace_v3.hpstrace: the v2 sample's events, then one
// event of each kind and a synthetic search with the fields version 3 added, seqs shifted past
// the rest. Never change it.
inline constexpr std::uint32_t kSampleV3ChunkEvents = 200;
inline constexpr std::size_t kSampleV3ChunkBytes = 4096;
inline std::vector<Event> sampleV3Events() {
  auto v = sampleV2Events();
  std::uint64_t seq = 20000;
  for (Event e : allKindsEvents(true)) {
    e.seq = seq++;
    v.push_back(std::move(e));
  }
  SyntheticSearch search(20261221, SyntheticOptions{3, 300, 40, true, true});
  for (Event e : search.run(1500)) {
    e.seq += 30000;
    v.push_back(std::move(e));
  }
  return v;
}
inline const char* kSampleV3Metadata =
    R"({"format":"hyposcope-trace-metadata","version":1,"problem":{"name":"sample_v3"},"mode":"gegrh"})";
inline constexpr std::uint32_t kSampleV2ChunkEvents = 200;
inline constexpr std::size_t kSampleV2ChunkBytes = 4096;
inline const char* kSampleV2Metadata =
    R"({"format":"hyposcope-trace-metadata","version":1,"problem":{"name":"sample_v2"},"mode":"gegrh"})";

// A fresh path under the system temp directory, unique per process and name. The directory is
// removed when the test process exits normally.
inline std::filesystem::path tempTracePath(const std::string& name) {
  struct TempDir {
    std::filesystem::path path = std::filesystem::temp_directory_path() /
                                 ("hyposcope_trace_tests_" + std::to_string(::getpid()));
    const pid_t owner = ::getpid();
    ~TempDir() {
      std::error_code ec;
      if (::getpid() == owner) std::filesystem::remove_all(path, ec);
    }
  };
  static const TempDir dir;
  std::filesystem::create_directories(dir.path);
  auto p = dir.path / (name + ".hpstrace");
  std::filesystem::remove(p);
  return p;
}

inline std::vector<std::uint8_t> readBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void writeBytes(const std::filesystem::path& p, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace hyposcope::testing
