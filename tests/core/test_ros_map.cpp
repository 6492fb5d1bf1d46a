// ROS map_server YAML + image: the ROS1 conversion rules, round trips, bad images, and the real
// maps in ../shared/maps (the YAML itself is tested in test_ros_map_yaml.cpp). Expected costs are
// computed here from the map_server formulas (occ = (255 - v) / 255 and the thresholds), not read
// back from the code under test.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "temp_dir_test.hpp"
#include "hyposcope/world/map_io.hpp"
#include "hyposcope/world/png_codec.hpp"

namespace hyposcope {
namespace {

namespace fs = std::filesystem;

class RosMap : public hyposcope::testing::TempDirTest {
 protected:
  RosMap() : TempDirTest("ros") {}
  // A P5 image from top-row-first pixels.
  void pgm(const std::string& name, int w, int h, const std::vector<std::uint8_t>& px) {
    ASSERT_TRUE(writePgm(GrayImage{w, h, px}, dir_ / name).ok());
  }
};

std::string exact(double v) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

// The ROS1 trinary rule, written out independently for the tests.
std::uint8_t trinaryCost(double mean, double occTh, double freeTh, bool negate = false) {
  const double occ = negate ? mean / 255.0 : (255.0 - mean) / 255.0;
  if (occ > occTh) return 254;
  if (occ < freeTh) return 0;
  return 255;
}

TEST_F(RosMap, ImageRowZeroIsTheTopAndOriginIsTheLowerLeftPixel) {
  // 3 x 2 image: top row lethal-free-unknown, bottom row free.
  pgm("m.pgm", 3, 2, {0, 254, 205, 254, 254, 254});
  write("m.yaml", "image: m.pgm\nresolution: 0.5\norigin: [2.0, -1.0, 0.0]\n");
  auto map = readRosMap(dir_ / "m.yaml");
  ASSERT_TRUE(map.ok()) << map.error().describe();
  EXPECT_EQ(map->width(), 3);
  EXPECT_EQ(map->height(), 2);
  EXPECT_EQ(map->cellCost(0, 1), 254);
  EXPECT_EQ(map->cellCost(1, 1), 0);
  EXPECT_EQ(map->cellCost(2, 1), 255);
  EXPECT_EQ(map->cellCost(0, 0), 0);
  // World y runs -1 .. 0: the top-left pixel covers y in [-0.5, 0), the bottom row [-1, -0.5).
  EXPECT_EQ(map->costAt(2.25, -0.25), 254);
  EXPECT_EQ(map->costAt(2.25, -0.75), 0);
  EXPECT_FALSE(map->costAt(1.9, -0.75));
}

TEST_F(RosMap, TrinaryThresholdsAreStrictAsInRos1) {
  const std::vector<std::uint8_t> px = {0, 50, 89, 90, 91, 150, 204, 205, 206, 254, 255};
  pgm("t.pgm", static_cast<int>(px.size()), 1, px);
  // occupied_thresh equal to the occupancy of pixel 90 and free_thresh equal to that of pixel 205:
  // strict comparisons make both of those pixels unknown.
  const double occTh = (255.0 - 90.0) / 255.0;
  const double freeTh = (255.0 - 205.0) / 255.0;
  write("t.yaml", "image: t.pgm\nresolution: 1\norigin: [0,0,0]\noccupied_thresh: " + exact(occTh) +
                      "\nfree_thresh: " + exact(freeTh) + "\n");
  auto map = readRosMap(dir_ / "t.yaml");
  ASSERT_TRUE(map.ok()) << map.error().describe();
  for (std::size_t i = 0; i < px.size(); ++i) {
    EXPECT_EQ(map->cellCost(static_cast<int>(i), 0), trinaryCost(px[i], occTh, freeTh))
        << int(px[i]);
  }
  EXPECT_EQ(map->cellCost(3, 0), 255);  // pixel 90: occ == occupied_thresh, not above it
  EXPECT_EQ(map->cellCost(7, 0), 255);  // pixel 205: occ == free_thresh, not below it
}

TEST_F(RosMap, NegateInvertsOccupancy) {
  pgm("n.pgm", 3, 1, {0, 205, 255});
  write("n.yaml", "image: n.pgm\nresolution: 1\norigin: [0,0,0]\nnegate: 1\n");
  auto map = readRosMap(dir_ / "n.yaml");
  ASSERT_TRUE(map.ok());
  for (int i = 0; i < 3; ++i) {
    const double v = std::vector<double>{0, 205, 255}[i];
    EXPECT_EQ(map->cellCost(i, 0), trinaryCost(v, 0.65, 0.196, true)) << i;
  }
  EXPECT_EQ(map->cellCost(0, 0), 0);
  EXPECT_EQ(map->cellCost(2, 0), 254);
}

TEST_F(RosMap, ScaleModeFollowsMapServerValues) {
  std::vector<std::uint8_t> px(256);
  for (int v = 0; v < 256; ++v) px[v] = static_cast<std::uint8_t>(v);
  pgm("s.pgm", 256, 1, px);
  write("s.yaml",
        "image: s.pgm\nresolution: 1\norigin: [0,0,0]\nmode: scale\noccupied_thresh: "
        "0.8\nfree_thresh: 0.1\n");
  auto map = readRosMap(dir_ / "s.yaml");
  ASSERT_TRUE(map.ok()) << map.error().describe();
  for (int v = 0; v < 256; ++v) {
    const double occ = (255.0 - v) / 255.0;
    int expected = 0;
    if (occ > 0.8) {
      expected = 254;
    } else if (occ < 0.1) {
      expected = 0;
    } else {
      const double ratio = (occ - 0.1) / (0.8 - 0.1);
      const int value =
          static_cast<int>(1 + 98 * ratio);  // map_server's 1..99, same rounding steps
      expected = static_cast<int>(std::lround(value * 253.0 / 100.0));
    }
    EXPECT_EQ(map->cellCost(v, 0), expected) << "pixel " << v;
  }
  // Scale mode cannot carry every cost: 256 grey levels give far fewer distinct costs, which is
  // why writeRosMap uses mode raw for general costs (see GeneralCostsRoundTripThroughRaw).
  std::set<std::uint8_t> distinct(map->data().begin(), map->data().end());
  EXPECT_LT(distinct.size(), 110u);
}

TEST_F(RosMap, AlphaTransparentIsUnknownInScaleAndAveragedInTrinary) {
  // RGBA: an in-between grey that is transparent, the same grey opaque, and a dark pixel.
  RgbaImage img{3, 1, {128, 128, 128, 0, 128, 128, 128, 255, 60, 60, 60, 255}};
  ASSERT_TRUE(writePngFile(img, dir_ / "a.png").ok());
  write("scale.yaml", "image: a.png\nresolution: 1\norigin: [0,0,0]\nmode: scale\n");
  write("tri.yaml", "image: a.png\nresolution: 1\norigin: [0,0,0]\n");
  auto scale = readRosMap(dir_ / "scale.yaml");
  ASSERT_TRUE(scale.ok()) << scale.error().describe();
  EXPECT_EQ(scale->cellCost(0, 0), 255);
  EXPECT_NE(scale->cellCost(1, 0), 255);
  EXPECT_EQ(scale->cellCost(2, 0), trinaryCost(60, 0.65, 0.196));  // occ 0.76: occupied
  auto tri = readRosMap(dir_ / "tri.yaml");
  ASSERT_TRUE(tri.ok());
  // map_server averages alpha in with R, G, B in trinary mode: (60*3 + 255) / 4 = 108.75 ->
  // unknown.
  EXPECT_EQ(tri->cellCost(2, 0), trinaryCost((60.0 * 3 + 255.0) / 4.0, 0.65, 0.196));
  EXPECT_EQ(tri->cellCost(2, 0), 255);
}

TEST_F(RosMap, RawModeUsesOccupancyValues) {
  pgm("r.pgm", 5, 1, {0, 1, 50, 100, 255});
  write("r.yaml", "image: r.pgm\nresolution: 1\norigin: [0,0,0]\nmode: raw\n");
  auto map = readRosMap(dir_ / "r.yaml");
  ASSERT_TRUE(map.ok()) << map.error().describe();
  EXPECT_EQ(map->cellCost(0, 0), 0);
  EXPECT_EQ(map->cellCost(1, 0), std::lround(1 * 253.0 / 100.0));
  EXPECT_EQ(map->cellCost(2, 0), std::lround(50 * 253.0 / 100.0));
  EXPECT_EQ(map->cellCost(3, 0), 254);
  EXPECT_EQ(map->cellCost(4, 0), 255);
  pgm("bad.pgm", 2, 1, {10, 150});
  write("bad.yaml", "image: bad.pgm\nresolution: 1\norigin: [0,0,0]\nmode: raw\n");
  auto bad = readRosMap(dir_ / "bad.yaml");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("150"), std::string::npos) << bad.error().message;
}

TEST_F(RosMap, MissingImageAndZeroCellImage) {
  write("m.yaml", "image: nowhere.pgm\nresolution: 1\norigin: [0,0,0]\n");
  auto missing = readRosMap(dir_ / "m.yaml");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().kind, ErrorKind::Io);
  EXPECT_NE(missing.error().message.find("nowhere.pgm"), std::string::npos);
  EXPECT_NE(missing.error().message.find("m.yaml"), std::string::npos);
  write("zero.pgm", "P5\n0 0\n255\n");
  write("z.yaml", "image: zero.pgm\nresolution: 1\norigin: [0,0,0]\n");
  auto zero = readRosMap(dir_ / "z.yaml");
  ASSERT_FALSE(zero.ok());
  EXPECT_EQ(zero.error().kind, ErrorKind::Invalid);
  EXPECT_FALSE(readRosMap(dir_ / "no.yaml").ok());
  EXPECT_EQ(writeRosMap(CostMap{}, dir_ / "e.yaml", "e.pgm").error().kind, ErrorKind::Invalid);
}

CostMap sampleMap(std::initializer_list<std::uint8_t> palette, int w, int h) {
  auto m = CostMap::create(w, h, 0.03, Pose2{-15.1, -25.0, 0.3}).value();
  const std::vector<std::uint8_t> p(palette);
  std::uint32_t state = 99;
  for (auto& c : m.mutableData()) {
    state = state * 1664525u + 1013904223u;
    c = p[(state >> 16) % p.size()];
  }
  return m;
}

std::string slurp(const fs::path& f) {
  std::ifstream is(f);
  std::stringstream ss;
  ss << is.rdbuf();
  return ss.str();
}

TEST_F(RosMap, TrinaryCostsRoundTripThroughPgmAndPng) {
  const CostMap map = sampleMap({0, 254, 255}, 23, 11);
  for (const char* image : {"rt.pgm", "rt.png"}) {
    ASSERT_TRUE(writeRosMap(map, dir_ / "rt.yaml", image).ok());
    EXPECT_NE(slurp(dir_ / "rt.yaml").find("mode: trinary"), std::string::npos);
    auto back = readRosMap(dir_ / "rt.yaml");
    ASSERT_TRUE(back.ok()) << back.error().describe();
    EXPECT_EQ(*back, map) << image;
  }
}

TEST_F(RosMap, GeneralCostsRoundTripThroughRaw) {
  auto map = CostMap::create(16, 16, 0.1, Pose2{1.5, 2.5, 0.0}).value();
  for (int i = 0; i < 256; ++i)
    map.mutableData()[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(i);
  for (const char* image : {"all.pgm", "all.png"}) {
    ASSERT_TRUE(writeRosMap(map, dir_ / "all.yaml", image).ok());
    const std::string yaml = slurp(dir_ / "all.yaml");
    EXPECT_NE(yaml.find("mode: raw"), std::string::npos) << yaml;
    auto back = readRosMap(dir_ / "all.yaml");
    ASSERT_TRUE(back.ok()) << back.error().describe();
    EXPECT_EQ(*back, map) << image;
  }
  EXPECT_EQ(writeRosMap(map, dir_ / "x.yaml", "x.bmp").error().kind, ErrorKind::Unsupported);
}

// ---- the real maps in ../shared/maps
const fs::path kRos = fs::path(HYPOSCOPE_SOURCE_DIR) / ".." / "shared" / "maps" / "ros";

#define SKIP_WITHOUT_SHARED_MAPS() \
  if (!fs::is_directory(kRos)) GTEST_SKIP() << "shared map folder " << kRos << " is absent"

// Every cell equals the trinary rule applied to the image pixel above it (row flipped).
void expectTrinary(const fs::path& yaml, const fs::path& image, double occTh, double freeTh) {
  auto map = readRosMap(yaml);
  ASSERT_TRUE(map.ok()) << map.error().describe();
  auto img = readImage(image);
  ASSERT_TRUE(img.ok());
  ASSERT_EQ(map->width(), img->width);
  ASSERT_EQ(map->height(), img->height);
  for (int j = 0; j < img->height; ++j) {
    for (int x = 0; x < img->width; ++x) {
      const auto px = img->pixels[static_cast<std::size_t>(j) * img->width + x];
      ASSERT_EQ(map->cellCostUnchecked(x, img->height - 1 - j), trinaryCost(px, occTh, freeTh))
          << yaml << " pixel (" << x << ", " << j << ") = " << int(px);
    }
  }
}

TEST(RosMapShared, DepotGreyLoadsAsFreeBecauseFreeThreshIsQuarter) {
  SKIP_WITHOUT_SHARED_MAPS();
  const fs::path dir = kRos / "nav2_bringup";
  auto img = readImage(dir / "depot.pgm");
  ASSERT_TRUE(img.ok());
  const auto grey = std::count(img->pixels.begin(), img->pixels.end(), 205);
  ASSERT_GT(grey, 0) << "depot.pgm has 205-grey pixels";
  auto map = readRosMap(dir / "depot.yaml");
  ASSERT_TRUE(map.ok()) << map.error().describe();
  EXPECT_EQ(map->histogram()[kUnknownCost], 0u);
  EXPECT_DOUBLE_EQ(map->resolution(), 0.05);
  expectTrinary(dir / "depot.yaml", dir / "depot.pgm", 0.65, 0.25);
}

TEST(RosMapShared, WarehouseHasThreeCentimetreCellsAndUnknownGrey) {
  SKIP_WITHOUT_SHARED_MAPS();
  const fs::path dir = kRos / "nav2_bringup";
  auto map = readRosMap(dir / "warehouse.yaml");
  ASSERT_TRUE(map.ok()) << map.error().describe();
  EXPECT_DOUBLE_EQ(map->resolution(), 0.03);
  EXPECT_EQ(map->origin(), (Pose2{-15.1, -25.0, 0.0}));
  EXPECT_NEAR(map->worldBounds().maxX, -15.1 + 0.03 * map->width(), 1e-9);
  expectTrinary(dir / "warehouse.yaml", dir / "warehouse.pgm", 0.65, 0.1);
}

TEST(RosMapShared, TurtlebotWillowAndLseFollowTheTrinaryRule) {
  SKIP_WITHOUT_SHARED_MAPS();
  expectTrinary(kRos / "nav2_bringup" / "turtlebot3_world.yaml",
                kRos / "nav2_bringup" / "turtlebot3_world.pgm", 0.65, 0.196);
  expectTrinary(kRos / "navigation_stage_willow" / "willow-full.yaml",
                kRos / "navigation_stage_willow" / "willow-full.pgm", 0.65, 0.196);
  expectTrinary(kRos / "roomba_stage_lse_arena" / "lse_arena.yaml",
                kRos / "roomba_stage_lse_arena" / "lse_arena.pgm", 0.65, 0.196);
  auto tb = readRosMap(kRos / "nav2_bringup" / "turtlebot3_world.yaml");
  ASSERT_TRUE(tb.ok());
  EXPECT_EQ(tb->origin(), (Pose2{-10.0, -10.0, 0.0}));
  EXPECT_GT(tb->histogram()[kUnknownCost], 0u);  // 205 is unknown under free_thresh 0.196
}

TEST(RosMapShared, AtcLoadsAtFullSize) {
  SKIP_WITHOUT_SHARED_MAPS();
  auto map = readRosMap(kRos / "bench-mr_atc" / "atc.yaml");
  ASSERT_TRUE(map.ok()) << map.error().describe();
  EXPECT_EQ(map->width(), 2800);
  EXPECT_EQ(map->height(), 1200);
  EXPECT_EQ(map->origin(), (Pose2{-60.0, -40.0, 0.0}));
  EXPECT_EQ(map->cellCost(0, 0), kLethalCost);  // outside the building is 0 (occupied)
}

}  // namespace
}  // namespace hyposcope
