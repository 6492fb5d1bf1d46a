// The importers: a ROS map and a Moving AI map + scenarios, written by the test, become datasets
// through the grid perception model; bad input gives errors that name the file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "temp_dir_test.hpp"
#include "gen/route.hpp"
#include "hyposcope/gen/generator.hpp"
#include "hyposcope/world/map_io.hpp"
#include "hyposcope/base/rng.hpp"
#include "hyposcope/lattice/search_space.hpp"

namespace hyposcope {
namespace {

namespace fs = std::filesystem;

using hyposcope::testing::slurp;

using hyposcope::testing::spit;

class Import : public hyposcope::testing::TempDirTest {
 protected:
  Import() : TempDirTest("import") {}
};

// A 60 m x 40 m ROS map at 0.25 m/cell (map_saver pixels: 254 free, 0 occupied, 205 unknown):
// a border wall, an inner wall across the middle with a 4 m gap, two boulders and an unmapped
// corner. Written by hand as a binary PGM, not by the library's writer.
fs::path writeRosFixture(const fs::path& dir) {
  const int w = 240;
  const int h = 160;
  std::vector<std::uint8_t> px(static_cast<std::size_t>(w) * h, 254);
  auto set = [&](int x, int y, std::uint8_t v) { px[static_cast<std::size_t>(y) * w + x] = v; };
  for (int x = 0; x < w; ++x) {
    for (int t = 0; t < 2; ++t) {
      set(x, t, 0);
      set(x, h - 1 - t, 0);
    }
  }
  for (int y = 0; y < h; ++y) {
    for (int t = 0; t < 2; ++t) {
      set(t, y, 0);
      set(w - 1 - t, y, 0);
    }
  }
  for (int y = 0; y < h; ++y) {  // inner wall at x = 30 m, gap at image rows 40..55 (4 m)
    if (y >= 40 && y < 56) continue;
    for (int x = 119; x < 121; ++x) set(x, y, 0);
  }
  for (int y = 100; y < 112; ++y) {
    for (int x = 50; x < 62; ++x) set(x, y, 0);  // a 3 m boulder
    for (int x = 170; x < 178; ++x) set(x, y, 0);
  }
  for (int y = 140; y < 158; ++y) {
    for (int x = 200; x < 238; ++x) set(x, y, 205);  // unmapped
  }
  std::ofstream pgm(dir / "yard.pgm", std::ios::binary);
  pgm << "P5\n" << w << " " << h << "\n255\n";
  pgm.write(reinterpret_cast<const char*>(px.data()), static_cast<std::streamsize>(px.size()));
  pgm.close();
  spit(dir / "yard.yaml",
       "image: yard.pgm\nresolution: 0.25\norigin: [-5.0, 2.0, 0.0]\nnegate: 0\n"
       "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  return dir / "yard.yaml";
}

// A 40 x 30 Moving AI map (used at 1 m/cell): open ground, a block of trees in the middle and a
// walled pen at the right that no route can enter.
const char* kMovingAiMap =
    "type octile\nheight 30\nwidth 40\nmap\n"
    "........................................\n"
    "........................................\n"
    "........................................\n"
    "........................................\n"
    "........................................\n"
    "...........................@@@@@@@@@@@@.\n"
    "...........................@..........@.\n"
    "...........................@..........@.\n"
    "...........................@..........@.\n"
    "...........................@..........@.\n"
    "...............TTTT........@..........@.\n"
    "...............TTTT........@..........@.\n"
    "...............TTTT........@..........@.\n"
    "...............TTTT........@@@@@@@@@@@@.\n"
    "...............TTTT.....................\n"
    "...............TTTT.....................\n"
    "...............TTTT.....................\n"
    "...............TTTT.....................\n"
    "........................................\n"
    "........................................\n"
    "........................................\n"
    "........................................\n"
    "........................................\n"
    "........................................\n"
    "........................................\n"
    "........................................\n"
    "........................................\n"
    "........................................\n"
    "........................................\n"
    "........................................\n";

GeneratorParams smallImport() {
  GeneratorParams g = importParams();
  g.name = "test";
  g.seed = 7;
  g.perception.sensorRange = 20.0;
  g.drive.goalAheadMin = 12.0;
  g.drive.goalAheadMax = 18.0;
  return g;
}

std::set<std::string> filesUnder(const fs::path& root) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.is_regular_file()) out.insert(fs::relative(e.path(), root).string());
  }
  return out;
}

TEST_F(Import, RosMapDriveGivesValidDisagreeingProblemsDeterministically) {
  const fs::path yaml = writeRosFixture(dir_);
  ImportSource src;
  src.map = yaml;
  auto report = generateFromMap(smallImport(), src, dir_ / "a");
  ASSERT_TRUE(report.ok()) << report.error().message;
  EXPECT_GT(report->routeLength, 40.0)
      << "from a seeded cell to the farthest one in a 60 x 40 m yard";
  ASSERT_GE(report->index.problems.size(), 5u);
  EXPECT_EQ(report->skipped, 0);
  auto truth = readRosMap(yaml);
  ASSERT_TRUE(truth.ok());
  for (const auto& file : report->index.problems) {
    auto p = readProblem(file);
    ASSERT_TRUE(p.ok()) << p.error().message;
    ASSERT_EQ(p->world.size(), 3u);
    auto space = SearchSpace::build(*p);
    ASSERT_TRUE(space.ok());
    EXPECT_TRUE(space->stateValidityMask(space->startState()) & 1u) << file;
    EXPECT_TRUE(space->goalReachableInPrimary()) << file;
    // The maps keep the truth's grid: size and resolution; the origin moved only by drift.
    for (const CostMap& m : p->world.maps()) {
      EXPECT_EQ(m.width(), truth->width());
      EXPECT_EQ(m.resolution(), 0.25);
      EXPECT_LT(std::hypot(m.origin().x + 5.0, m.origin().y - 2.0), 8.0);
    }
    // Successive maps disagree on lethal cells seen by both.
    const CostMap& a = p->world.at(0);
    const CostMap& b = p->world.at(1);
    std::size_t both = 0, differ = 0;
    for (std::size_t i = 0; i < a.cellCount(); ++i) {
      if (a.data()[i] == kUnknownCost || b.data()[i] == kUnknownCost) continue;
      const bool la = a.data()[i] == kLethalCost;
      const bool lb = b.data()[i] == kLethalCost;
      both += la || lb;
      differ += la != lb;
    }
    EXPECT_GT(both, 100u) << file;
    EXPECT_GT(differ, 0u) << file;
    // Beyond the sensor range from the start everything is unknown.
    for (int cy = 0; cy < a.height(); cy += 7) {
      for (int cx = 0; cx < a.width(); cx += 7) {
        const auto c = a.cellCenter(cx, cy);
        if (std::hypot(c[0] - p->start.x, c[1] - p->start.y) > 21.0) {
          ASSERT_EQ(a.cellCostUnchecked(cx, cy), kUnknownCost) << cx << "," << cy;
        }
      }
    }
  }
  // Same input, same bytes; generator.json records the source.
  ASSERT_TRUE(generateFromMap(smallImport(), src, dir_ / "b").ok());
  const auto files = filesUnder(dir_ / "a");
  ASSERT_EQ(files, filesUnder(dir_ / "b"));
  for (const auto& f : files) EXPECT_EQ(slurp(dir_ / "a" / f), slurp(dir_ / "b" / f)) << f;
  EXPECT_NE(slurp(dir_ / "a" / "generator.json").find(yaml.string()), std::string::npos);
}

TEST_F(Import, PerceptionWithoutNoiseIsTheTruthInsideTheSensor) {
  auto truth = readRosMap(writeRosFixture(dir_));
  ASSERT_TRUE(truth.ok());
  const GridTruth gt = GridTruth::build(*truth, 2.0);
  PerceptionParams p;
  p.obstacleDetection = 1.0;
  p.vegetationLethal = 0.0;
  p.phantomRate = 0.0;
  p.radiusSigma = 0.0;
  p.freePhantomDensity = 0.0;
  p.footprintClear = 0.0;
  p.sensorRange = 25.0;
  const Pose2 robot{20.0, 20.0, 0.3};
  const CostMap m = perceiveGrid(gt, p, robot, {}, 11, 0);
  ASSERT_EQ(m.cellCount(), truth->cellCount());
  EXPECT_EQ(m.origin(), truth->origin());
  std::size_t seen = 0;
  for (int cy = 0; cy < m.height(); ++cy) {
    for (int cx = 0; cx < m.width(); ++cx) {
      const std::uint8_t c = m.cellCostUnchecked(cx, cy);
      if (c == kUnknownCost && truth->cellCostUnchecked(cx, cy) != kUnknownCost)
        continue;  // not sensed
      ++seen;
      ASSERT_EQ(c, truth->cellCostUnchecked(cx, cy)) << cx << "," << cy;
    }
  }
  EXPECT_GT(seen, 10000u);
}

TEST_F(Import, ObstaclePiecesFlickerButNeverVanishByErosion) {
  auto truth = readRosMap(writeRosFixture(dir_));
  ASSERT_TRUE(truth.ok());
  const GridTruth gt = GridTruth::build(*truth, 2.0);
  // The 40 m border walls and the inner wall are split into pieces at most 2 m (8 cells) across.
  ASSERT_GT(gt.obstacles().size(), 50u);
  for (const auto& piece : gt.obstacles()) {
    int x0 = 1 << 30, x1 = -1, y0 = 1 << 30, y1 = -1;
    for (std::uint32_t i : piece.cells) {
      x0 = std::min(x0, static_cast<int>(i % truth->width()));
      x1 = std::max(x1, static_cast<int>(i % truth->width()));
      y0 = std::min(y0, static_cast<int>(i / truth->width()));
      y1 = std::max(y1, static_cast<int>(i / truth->width()));
    }
    ASSERT_LE(x1 - x0, 7);
    ASSERT_LE(y1 - y0, 7);
    ASSERT_FALSE(piece.boundary.empty());
  }
  PerceptionParams p;
  p.obstacleDetection = 1.0;
  p.radiusSigma = 0.6;  // large: erosion often exceeds a wall's half thickness
  p.sensorRange = 1000.0;
  p.fieldOfView = 6.2832;
  int eroded = 0;
  for (int cycle = 0; cycle < 10; ++cycle) {
    const CostMap m = perceiveGrid(gt, p, {30.0, 20.0, 0.0}, {}, 3, cycle);
    for (const auto& piece : gt.obstacles()) {
      bool core = false;
      bool lost = false;
      for (std::size_t j = 0; j < piece.cells.size(); ++j) {
        const bool lethal = m.data()[piece.cells[j]] == kLethalCost;
        if (piece.depth[j] == piece.maxDepth) core = core || lethal;
        lost = lost || !lethal;
      }
      ASSERT_TRUE(core) << "a detected piece keeps its core";
      eroded += lost;
    }
  }
  EXPECT_GT(eroded, 0) << "erosion does remove outline cells";
  // With detection below 1 some pieces are missed in some cycles, differently per cycle.
  p.obstacleDetection = 0.7;
  p.radiusSigma = 0.0;
  const CostMap a = perceiveGrid(gt, p, {30.0, 20.0, 0.0}, {}, 3, 0);
  const CostMap b = perceiveGrid(gt, p, {30.0, 20.0, 0.0}, {}, 3, 1);
  EXPECT_NE(a, b);
  EXPECT_EQ(a, perceiveGrid(gt, p, {30.0, 20.0, 0.0}, {}, 3, 0));
}

TEST_F(Import, ClearanceMatchesBruteForce) {
  CostMap m = CostMap::create(37, 23, 0.5, {1.0, -2.0, 0.0}).value();
  Rng rng(5);
  for (auto& c : m.mutableData())
    c = rng.chance(0.08) ? kLethalCost : (rng.chance(0.05) ? kUnknownCost : 0);
  const auto grid = gen::DrivableGrid::build(m, 0.9);
  for (int y = 0; y < m.height(); ++y) {
    for (int x = 0; x < m.width(); ++x) {
      // Nearest obstacle cell centre, the grid's edge counting as a ring of obstacle cells.
      double best = std::min({x + 1.0, y + 1.0, double(m.width() - x), double(m.height() - y)});
      for (int v = 0; v < m.height(); ++v) {
        for (int u = 0; u < m.width(); ++u) {
          const auto c = m.cellCostUnchecked(u, v);
          if (c == kLethalCost || c == kUnknownCost)
            best = std::min(best, std::hypot(u - x, v - y));
        }
      }
      const double expected = std::max(0.0, best * 0.5 - 0.25);
      ASSERT_NEAR(grid.clearance(x, y), expected, 1e-5) << x << "," << y;
      ASSERT_EQ(grid.drivable(x, y), expected >= 0.9);
    }
  }
}

TEST_F(Import, MovingAiScenarioRowsBecomeProblemsOrAreCountedAsSkipped) {
  spit(dir_ / "field.map", kMovingAiMap);
  // Rows: (x, y from the top). 1 and 4 are fine; 2 starts in the trees; 3 ends inside the pen.
  spit(dir_ / "field.map.scen",
       "version 1\n"
       "0\tfield.map\t40\t30\t3\t25\t36\t25\t33.0\n"
       "0\tfield.map\t40\t30\t16\t12\t36\t25\t20.0\n"
       "0\tfield.map\t40\t30\t3\t25\t33\t9\t31.0\n"
       "0\tfield.map\t40\t30\t5\t3\t8\t27\t24.0\n");
  ImportSource src;
  src.map = dir_ / "field.map";
  src.scen = dir_ / "field.map.scen";
  GeneratorParams params = smallImport();
  auto report = generateFromMap(params, src, dir_ / "out");
  ASSERT_TRUE(report.ok()) << report.error().message;
  EXPECT_EQ(report->scenarios, 4);
  EXPECT_EQ(report->skipped, 2);
  ASSERT_EQ(report->index.problems.size(), 2u);
  ASSERT_EQ(report->skipReasons.size(), 2u);
  EXPECT_NE(report->skipReasons[0].find("row 2: start"), std::string::npos)
      << report->skipReasons[0];
  EXPECT_NE(report->skipReasons[1].find("row 3: the goal cannot be reached"), std::string::npos)
      << report->skipReasons[1];
  struct Expect {
    double sx, sy, gx, gy;
  };
  // Cell centres in the map frame (1 m cells, y up): row y from the top is CostMap row 29 - y.
  const Expect expected[] = {{3.5, 4.5, 36.5, 4.5}, {5.5, 26.5, 8.5, 2.5}};
  for (std::size_t i = 0; i < 2; ++i) {
    auto p = readProblem(report->index.problems[i]);
    ASSERT_TRUE(p.ok()) << p.error().message;
    EXPECT_EQ(p->world.size(), 3u);
    const Expect& e = expected[i];
    // Start and goal are the scenario's cells, moved only by the primary map's drift.
    EXPECT_LT(std::hypot(p->start.x - e.sx, p->start.y - e.sy), 2.0) << p->name;
    const double gs = std::hypot(p->goal.x - e.gx, p->goal.y - e.gy);
    EXPECT_LT(gs, 2.0 + 0.05 * std::hypot(e.gx - e.sx, e.gy - e.sy)) << p->name;
    // The start faces along the route: with open ground between, roughly toward the goal.
    const double toGoal = std::atan2(e.gy - e.sy, e.gx - e.sx);
    EXPECT_GT(std::cos(p->start.heading - toGoal), 0.8) << p->name;
    auto space = SearchSpace::build(*p);
    ASSERT_TRUE(space.ok());
    EXPECT_TRUE(space->stateValidityMask(space->startState()) & 1u);
  }
  EXPECT_NE(report->index.problems[0].filename().string().find("test-s0000"), std::string::npos);
  EXPECT_NE(report->index.problems[1].filename().string().find("test-s0003"), std::string::npos);

  // --limit 1 keeps the first problem only.
  src.limit = 1;
  auto limited = generateFromMap(params, src, dir_ / "limited");
  ASSERT_TRUE(limited.ok());
  EXPECT_EQ(limited->index.problems.size(), 1u);
  EXPECT_EQ(slurp(limited->index.problems[0]), slurp(report->index.problems[0]));
}

TEST_F(Import, BadInputIsAnErrorNamingTheFile) {
  ImportSource src;
  const GeneratorParams params = smallImport();
  auto expectError = [&](const ImportSource& s, const std::string& needle) {
    auto r = generateFromMap(params, s, dir_ / "out");
    ASSERT_FALSE(r.ok()) << "expected an error mentioning '" << needle << "'";
    EXPECT_NE(r.error().message.find(needle), std::string::npos) << r.error().message;
  };
  src.map = dir_ / "missing.yaml";
  expectError(src, "missing.yaml");
  src.map = dir_ / "map.tiff";
  spit(src.map, "x");
  expectError(src, "unknown map extension");
  spit(dir_ / "broken.yaml", "image: nothing.pgm\nresolution: -1\norigin: [0, 0, 0]\n");
  src.map = dir_ / "broken.yaml";
  expectError(src, "resolution");
  spit(dir_ / "bad.map", "type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n");
  src.map = dir_ / "bad.map";
  expectError(src, "bad.map:6");

  // A map where nothing has room for the vehicle.
  spit(dir_ / "narrow.map", "type octile\nheight 3\nwidth 5\nmap\n@@@@@\n.....\n@@@@@\n");
  src.map = dir_ / "narrow.map";
  expectError(src, "clearance");
  // Room, but no route long enough for a goal 12 m ahead.
  spit(dir_ / "small.map",
       "type octile\nheight 8\nwidth 8\nmap\n........\n........\n........\n........\n"
       "........\n........\n........\n........\n");
  src.map = dir_ / "small.map";
  expectError(src, "too short");

  spit(dir_ / "field.map", kMovingAiMap);
  src.map = dir_ / "field.map";
  src.scen = dir_ / "none.scen";
  expectError(src, "none.scen");
  spit(dir_ / "other.scen", "version 1\n0\tother.map\t64\t64\t1\t1\t5\t5\t5.6\n");
  src.scen = dir_ / "other.scen";
  expectError(src, "other.scen row 1: the scenario is for a 64x64 map");
  spit(dir_ / "v2.scen", "version 2\n");
  src.scen = dir_ / "v2.scen";
  expectError(src, "v2.scen");
  src.scen.reset();
  src.resolution = 0.0;
  expectError(src, "--resolution");

  GeneratorParams bad = params;
  bad.drive.goalAheadMax = 5.0;
  src.resolution = 1.0;
  auto r = generateFromMap(bad, src, dir_ / "out");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("goal_ahead_max"), std::string::npos);
}

}  // namespace
}  // namespace hyposcope
