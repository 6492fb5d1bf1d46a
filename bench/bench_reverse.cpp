// Reverse driving benchmark (issue 17): solve rate and planning time with lattice.reverse off and
// on, side by side in one run, on the bundled datasets (each problem in its own mode) and on
// problems made from indoor maps read in place from ../shared/maps with a small robot.
//
// Method: each problem runs with reverse off and on back to back, the order alternating from
// problem to problem so load drift on the shared machine hits both alike. Planning time is the
// planner's own stats.planningTime. "boxed" counts no_path results whose start is boxed in.
// Map problems: the robot at rest at a random pose whose footprint is free (5 cm clearance),
// facing one of the 16 lattice headings at random; the goal a random cell at least 3 m away in the
// same free component (the robot's disc, inflated, can reach it), so a path exists for a robot
// that may turn on the spot; whether the lattice finds one is what is measured.
//
// Usage: bench_reverse [--time-limit S] [--per-map N] [--per-dataset N] [--maps DIR] [--seed K]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <queue>
#include <string>
#include <vector>

#include "hyposcope/base/build_info.hpp"
#include "hyposcope/base/rng.hpp"
#include "hyposcope/lattice/control_set.hpp"
#include "hyposcope/problem/problem.hpp"
#include "hyposcope/search/planner.hpp"
#include "hyposcope/world/map_io.hpp"

using namespace hyposcope;
namespace fs = std::filesystem;

namespace {

struct Options {
  double timeLimit = 1.0;
  int perMap = 30;
  int perDataset = 24;  // problems per bundled dataset, evenly spread over its index
  fs::path maps = fs::path(HYPOSCOPE_SOURCE_DIR) / ".." / "shared" / "maps";
  std::uint64_t seed = 17;
};

struct Outcome {
  bool solved = false;
  bool boxedIn = false;
  double planning = 0.0;
  bool reversed = false;  // the solution drives in reverse somewhere
};

struct Row {
  std::string name;
  std::vector<Outcome> off, on;
};

void enableReverse(Problem& p, double maxReverseSpeed, std::vector<double> levels) {
  p.lattice.reverse = true;
  p.vehicle.maxReverseSpeed = maxReverseSpeed;
  p.lattice.reverseSpeedLevels = std::move(levels);
}

Outcome runOnce(const Problem& p) {
  const SolveResult r = makePlanner(p.planner.mode)->solve(p, StopCondition::after(p.planner.timeLimit), nullptr);
  Outcome o;
  o.solved = hasSolution(r.status);
  o.boxedIn = r.status == SolveStatus::NoPath && r.message.find("boxed in") != std::string::npos;
  o.planning = r.stats.planningTime;
  for (const auto& q : r.trajectory) o.reversed = o.reversed || q.speed < 0.0f;
  return o;
}

// Off and on for one problem, in an order that alternates with `index`.
void runPair(Row& row, const Problem& off, const Problem& on, std::size_t index) {
  if (index % 2 == 0) {
    row.off.push_back(runOnce(off));
    row.on.push_back(runOnce(on));
  } else {
    row.on.push_back(runOnce(on));
    row.off.push_back(runOnce(off));
  }
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void printRow(const Row& r) {
  auto stats = [](const std::vector<Outcome>& o, int& solved, int& boxed, int& reversed, std::vector<double>& all,
                  std::vector<double>& ok) {
    for (const Outcome& x : o) {
      solved += x.solved;
      boxed += x.boxedIn;
      reversed += x.reversed;
      all.push_back(x.planning * 1e3);
      if (x.solved) ok.push_back(x.planning * 1e3);
    }
  };
  int sOff = 0, bOff = 0, rOff = 0, sOn = 0, bOn = 0, rOn = 0;
  std::vector<double> allOff, okOff, allOn, okOn;
  stats(r.off, sOff, bOff, rOff, allOff, okOff);
  stats(r.on, sOn, bOn, rOn, allOn, okOn);
  // Planning time where both solved: the same problems on both sides.
  std::vector<double> bothOff, bothOn;
  for (std::size_t i = 0; i < r.off.size(); ++i) {
    if (r.off[i].solved && r.on[i].solved) {
      bothOff.push_back(r.off[i].planning * 1e3);
      bothOn.push_back(r.on[i].planning * 1e3);
    }
  }
  std::printf("%-22s %4zu | %3d %3d %8.1f | %3d %3d %3d %8.1f | %4zu %8.1f %8.1f %6.2f\n", r.name.c_str(), r.off.size(),
              sOff, bOff, median(allOff), sOn, bOn, rOn, median(allOn), bothOff.size(), median(bothOff), median(bothOn),
              median(bothOn) / median(bothOff));
}

void printHeader() {
  std::printf("%-22s %4s | %-16s | %-20s | %-30s\n", "", "", "reverse off", "reverse on", "solved by both");
  std::printf("%-22s %4s | %3s %3s %8s | %3s %3s %3s %8s | %4s %8s %8s %6s\n", "set", "n", "ok", "box", "med ms", "ok",
              "box", "rev", "med ms", "n", "off ms", "on ms", "on/off");
}

// ---- Bundled datasets: each problem in its own mode, reverse with the default levels.

void benchDatasets(const Options& opt, std::vector<Row>& rows) {
  const fs::path root = fs::path(HYPOSCOPE_SOURCE_DIR) / "datasets";
  for (const char* name : {"demo", "field221", "drift221"}) {
    auto index = readDatasetIndex(root / name);
    if (!index) {
      std::fprintf(stderr, "bench_reverse: %s\n", index.error().describe().c_str());
      continue;
    }
    Row row{name, {}, {}};
    const std::size_t n = index->problems.size();
    const std::size_t take = std::min<std::size_t>(n, static_cast<std::size_t>(std::max(1, opt.perDataset)));
    for (std::size_t k = 0; k < take; ++k) {
      auto p = readProblem(index->problems[k * n / take]);
      if (!p) {
        std::fprintf(stderr, "bench_reverse: %s\n", p.error().describe().c_str());
        continue;
      }
      p->planner.timeLimit = opt.timeLimit;
      Problem on = *p;
      enableReverse(on, p->vehicle.maxReverseSpeed, LatticeParams{}.reverseSpeedLevels);
      runPair(row, *p, on, k);
    }
    rows.push_back(std::move(row));
  }
}

// ---- Indoor maps with a small robot.

VehicleParams smallRobot() {
  VehicleParams v;  // a TurtleBot-sized indoor robot
  v.length = 0.45;
  v.width = 0.4;
  v.maxSpeed = 0.8;
  v.maxAcceleration = 0.5;
  v.maxDeceleration = 1.0;
  v.maxLateralAcceleration = 0.5;
  v.minTurningRadius = 0.4;
  v.maxReverseSpeed = 0.3;
  return v;
}

// Cells the robot's centre may occupy: every cell within `radius` is traversable.
std::vector<std::uint8_t> centreFree(const CostMap& m, double radius) {
  const int r = static_cast<int>(std::ceil(radius / m.resolution()));
  std::vector<std::uint8_t> free(m.cellCount(), 0);
  for (int y = r; y + r < m.height(); ++y) {
    for (int x = r; x + r < m.width(); ++x) {
      bool ok = true;
      for (int dy = -r; dy <= r && ok; ++dy) {
        for (int dx = -r; dx <= r && ok; ++dx) {
          if (dx * dx + dy * dy > r * r) continue;
          ok = m.cellCostUnchecked(x + dx, y + dy) < kLethalCost - 1;
        }
      }
      free[static_cast<std::size_t>(y) * m.width() + x] = ok;
    }
  }
  return free;
}

// The free component of `start` (4-connected over centre-free cells), as cell indices.
std::vector<std::size_t> componentOf(const CostMap& m, const std::vector<std::uint8_t>& free, std::size_t start) {
  std::vector<std::uint8_t> seen(free.size(), 0);
  std::vector<std::size_t> out{start};
  seen[start] = 1;
  for (std::size_t k = 0; k < out.size(); ++k) {
    const int x = static_cast<int>(out[k] % m.width()), y = static_cast<int>(out[k] / m.width());
    const int nx[4] = {x + 1, x - 1, x, x}, ny[4] = {y, y, y + 1, y - 1};
    for (int i = 0; i < 4; ++i) {
      if (!m.inBounds(nx[i], ny[i])) continue;
      const std::size_t j = static_cast<std::size_t>(ny[i]) * m.width() + nx[i];
      if (free[j] && !seen[j]) seen[j] = 1, out.push_back(j);
    }
  }
  return out;
}

bool footprintFree(const CostMap& m, const VehicleParams& v, double x, double y, double heading) {
  const double c = std::cos(heading), s = std::sin(heading);
  const double hl = v.length / 2 + 0.05, hw = v.width / 2 + 0.05;
  for (double a = -hl; a <= hl + 1e-9; a += hl / 5) {
    for (double b = -hw; b <= hw + 1e-9; b += hw / 5) {
      const auto cost = m.costAt(x + a * c - b * s, y + a * s + b * c);
      if (!cost || *cost >= kLethalCost - 1) return false;
    }
  }
  return true;
}

void benchMap(const Options& opt, const fs::path& yaml, std::vector<Row>& rows) {
  auto map = readRosMap(yaml);
  if (!map) {
    std::fprintf(stderr, "bench_reverse: %s\n", map.error().describe().c_str());
    return;
  }
  const VehicleParams v = smallRobot();
  const auto free = centreFree(*map, v.width / 2);
  std::vector<std::size_t> freeCells;
  for (std::size_t i = 0; i < free.size(); ++i) {
    if (free[i]) freeCells.push_back(i);
  }
  Row row{yaml.stem().string(), {}, {}};
  if (freeCells.empty()) return;
  Rng rng(opt.seed ^ std::hash<std::string>{}(row.name));
  int made = 0;
  for (int attempt = 0; made < opt.perMap && attempt < opt.perMap * 50; ++attempt) {
    const std::size_t sc = freeCells[rng.below(freeCells.size())];
    const auto s = map->cellCenter(static_cast<int>(sc % map->width()), static_cast<int>(sc / map->width()));
    const double heading = headingAngle(static_cast<int>(rng.below(kNumHeadings)));
    if (!footprintFree(*map, v, s[0], s[1], heading)) continue;
    const auto comp = componentOf(*map, free, sc);
    const std::size_t gc = comp[rng.below(comp.size())];
    const auto g = map->cellCenter(static_cast<int>(gc % map->width()), static_cast<int>(gc / map->width()));
    if (std::hypot(g[0] - s[0], g[1] - s[1]) < 3.0) continue;
    Problem p;
    p.name = row.name + "-" + std::to_string(made);
    p.mapPaths = {yaml.string()};
    p.world = WorldStack::create({*map}).value();
    p.start = {s[0], s[1], heading, 0.0};
    p.goal.x = g[0];
    p.goal.y = g[1];
    p.goal.positionTolerance = 0.3;
    p.vehicle = v;
    p.lattice.spacing = 0.2;
    p.lattice.speedLevels = {0.2, 0.4, 0.8};
    p.planner.mode = Mode::SH;
    p.planner.timeLimit = opt.timeLimit;
    Problem on = p;
    enableReverse(on, v.maxReverseSpeed, {0.15, 0.3});
    runPair(row, p, on, static_cast<std::size_t>(made));
    ++made;
  }
  rows.push_back(std::move(row));
}

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool more = i + 1 < argc;
    if (a == "--help" || a == "-h") {
      std::printf("usage: bench_reverse [--time-limit S] [--per-map N] [--per-dataset N] [--maps DIR] [--seed K]\n"
                  "Solve rate and planning time with reverse driving off and on, in one run.\n");
      std::exit(0);
    } else if (a == "--time-limit" && more) {
      o.timeLimit = std::atof(argv[++i]);
    } else if (a == "--per-map" && more) {
      o.perMap = std::atoi(argv[++i]);
    } else if (a == "--per-dataset" && more) {
      o.perDataset = std::atoi(argv[++i]);
    } else if (a == "--maps" && more) {
      o.maps = argv[++i];
    } else if (a == "--seed" && more) {
      o.seed = std::strtoull(argv[++i], nullptr, 10);
    } else {
      std::fprintf(stderr, "bench_reverse: unknown or incomplete option '%s' (see --help)\n", a.c_str());
      return false;
    }
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  if (!parse(argc, argv, opt)) return 2;
  const BuildInfo b = buildInfo();
  std::printf("bench_reverse: build %s %s, time limit %.2f s, %d problems per map, %d per dataset\n", b.gitRev.c_str(),
              b.buildType.c_str(), opt.timeLimit, opt.perMap, opt.perDataset);
  std::vector<Row> rows;
  benchDatasets(opt, rows);
  const fs::path ros = opt.maps / "ros";
  for (const char* m : {"nav2_bringup/turtlebot3_world.yaml", "nav2_bringup/depot.yaml", "nav2_bringup/warehouse.yaml",
                        "navigation_stage_willow/willow-full.yaml", "roomba_stage_lse_arena/lse_arena.yaml"}) {
    if (!fs::exists(ros / m)) {
      std::fprintf(stderr, "bench_reverse: %s not found (give --maps DIR); skipped\n", (ros / m).string().c_str());
      continue;
    }
    benchMap(opt, ros / m, rows);
  }
  printHeader();
  Row maps{"all indoor maps", {}, {}};
  for (const Row& r : rows) {
    printRow(r);
    if (r.name != "demo" && r.name != "field221" && r.name != "drift221") {
      maps.off.insert(maps.off.end(), r.off.begin(), r.off.end());
      maps.on.insert(maps.on.end(), r.on.begin(), r.on.end());
    }
  }
  if (!maps.off.empty()) printRow(maps);
  std::printf("ok/box/rev: solved, no_path with the start boxed in, solutions that reverse; med ms: median planning\n"
              "time over all problems; solved by both: medians over the problems both sides solved.\n");
  return 0;
}
