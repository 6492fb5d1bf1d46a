// Moving AI .map and .scen: orientation, legend, CRLF, both scenario dialects, round trips, bad
// input, and the real benchmark files in ../shared/maps.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "temp_dir_test.hpp"
#include "hyposcope/world/map_io.hpp"

namespace hyposcope {
namespace {

namespace fs = std::filesystem;

class MovingAi : public hyposcope::testing::TempDirTest {
 protected:
  MovingAi() : TempDirTest("mai") {}
};

// Rows top first, as in the file.
const std::vector<std::string> kRows = {"@..T", ".GS.", "OW.@"};

std::string mapText(const std::vector<std::string>& rows, const std::string& eol = "\n") {
  std::string s = "type octile" + eol + "height " + std::to_string(rows.size()) + eol + "width " +
                  std::to_string(rows[0].size()) + eol + "map" + eol;
  for (const auto& r : rows) s += r + eol;
  return s;
}

bool blocked(char c) {
  return c == '@' || c == 'O' || c == 'T' || c == 'W';
}

TEST_F(MovingAi, RowZeroIsTheTopAndTheLegendMapsToCosts) {
  auto map = readMovingAiMap(write("a.map", mapText(kRows)), 0.5);
  ASSERT_TRUE(map.ok()) << map.error().describe();
  EXPECT_EQ(map->width(), 4);
  EXPECT_EQ(map->height(), 3);
  EXPECT_DOUBLE_EQ(map->resolution(), 0.5);
  EXPECT_EQ(map->origin(), Pose2{});
  for (int row = 0; row < 3; ++row) {
    for (int x = 0; x < 4; ++x) {
      const char c = kRows[static_cast<std::size_t>(row)][static_cast<std::size_t>(x)];
      const std::uint8_t cost = map->cellCostUnchecked(x, 2 - row);
      if (blocked(c)) {
        EXPECT_EQ(cost, kLethalCost) << c;
      } else if (c == 'S') {
        EXPECT_GT(cost, kFreeCost);
        EXPECT_LT(cost, kLethalCost);
      } else {
        EXPECT_EQ(cost, kFreeCost) << c;
      }
    }
  }
}

TEST_F(MovingAi, CrlfMapEqualsLfMap) {
  auto lf = readMovingAiMap(write("lf.map", mapText(kRows)));
  auto crlf = readMovingAiMap(write("crlf.map", mapText(kRows, "\r\n")));
  ASSERT_TRUE(lf.ok());
  ASSERT_TRUE(crlf.ok()) << crlf.error().describe();
  EXPECT_EQ(*lf, *crlf);
}

void expectLineError(const Result<CostMap>& r, const std::string& line) {
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find(line), std::string::npos) << r.error().message;
}

TEST_F(MovingAi, BadMapsNameTheLine) {
  expectLineError(readMovingAiMap(write("short.map", mapText({"....", "..."}))), "short.map:6:");
  expectLineError(readMovingAiMap(write("char.map", mapText({"....", "..x."}))), "char.map:6:");
  expectLineError(readMovingAiMap(write("char.map", mapText({"....", "..x."}))), "column 3");
  std::string fewer = mapText({"....", "....", "...."});
  fewer.replace(fewer.find("height 3"), 8, "height 5");
  expectLineError(readMovingAiMap(write("few.map", fewer)), "expected 5 map rows");
  expectLineError(readMovingAiMap(write("more.map", mapText({"....", "...."}) + "....\n")),
                  "more.map:7:");
  expectLineError(readMovingAiMap(write("type.map", "type hex\nheight 1\nwidth 1\nmap\n.\n")),
                  "type.map:1:");
  expectLineError(readMovingAiMap(write("h.map", "type octile\nheight -1\nwidth 1\nmap\n.\n")),
                  "h.map:2:");
  expectLineError(readMovingAiMap(write("nomap.map", "type octile\nheight 1\nwidth 1\n")), "'map'");
  auto huge = readMovingAiMap(write("huge.map", "type octile\nheight 100000\nwidth 100000\nmap\n"));
  ASSERT_FALSE(huge.ok());
  EXPECT_EQ(huge.error().kind, ErrorKind::TooLarge);
  EXPECT_FALSE(readMovingAiMap(write("ok.map", mapText(kRows)), -1.0).ok());
}

TEST_F(MovingAi, RoundTripOfTheThreeClasses) {
  auto map = readMovingAiMap(write("a.map", mapText(kRows)), 0.25);
  ASSERT_TRUE(map.ok());
  ASSERT_TRUE(writeMovingAiMap(*map, dir_ / "b.map").ok());
  auto back = readMovingAiMap(dir_ / "b.map", 0.25);
  ASSERT_TRUE(back.ok()) << back.error().describe();
  EXPECT_EQ(*back, *map);
}

TEST_F(MovingAi, OtherCostsGoToTheNearestClass) {
  auto swamp = readMovingAiMap(write("s.map", mapText({"S"})));
  ASSERT_TRUE(swamp.ok());
  const int s = swamp->cellCostUnchecked(0, 0);
  auto map = CostMap::create(256, 1, 1.0, {}).value();
  for (int c = 0; c < 256; ++c) map.setCellCost(c, 0, static_cast<std::uint8_t>(c));
  ASSERT_TRUE(writeMovingAiMap(map, dir_ / "all.map").ok());
  auto back = readMovingAiMap(dir_ / "all.map");
  ASSERT_TRUE(back.ok());
  for (int c = 0; c < 256; ++c) {
    const int got = back->cellCostUnchecked(c, 0);
    const int target = c == 255 ? 254 : c;  // unknown is written as blocked
    // The class written is one of the nearest classes, costlier on a tie.
    int best = 1000;
    for (int k : {0, s, 254}) best = std::min(best, std::abs(k - target));
    EXPECT_EQ(std::abs(got - target), best) << c;
    if (std::abs(0 - target) == std::abs(s - target) && target != s) {
      EXPECT_EQ(got, s) << c;
    }
    if (std::abs(254 - target) == std::abs(s - target) && target != s) {
      EXPECT_EQ(got, 254) << c;
    }
  }
}

TEST_F(MovingAi, ScenariosInBothDialects) {
  const std::string v1 =
      "version 1\r\n0\tmaps/a "
      "b.map\t49\t49\t1\t11\t1\t12\t1\r\n3\tx.map\t32\t32\t21\t14\t9\t0\t23.65685425\r\n";
  auto a = readScenario(write("a.scen", v1));
  ASSERT_TRUE(a.ok()) << a.error().describe();
  ASSERT_EQ(a->size(), 2u);
  EXPECT_EQ((*a)[0].map, "maps/a b.map");  // TAB dialect: spaces belong to the name
  EXPECT_EQ((*a)[1].bucket, 3);
  EXPECT_EQ((*a)[1].startX, 21);
  EXPECT_EQ((*a)[1].startY, 14);
  EXPECT_EQ((*a)[1].goalX, 9);
  EXPECT_EQ((*a)[1].goalY, 0);
  EXPECT_DOUBLE_EQ((*a)[1].optimalLength, 23.65685425);
  const std::string v10 =
      "version 1.0\n96 maps/bgmaps/AR0205SR.map 512 512 384 377 112 232 386.52\n1   m.map  "
      "512\t512 170 351 172 357 6.83\n";
  auto b = readScenario(write("b.scen", v10));
  ASSERT_TRUE(b.ok()) << b.error().describe();
  ASSERT_EQ(b->size(), 2u);
  EXPECT_EQ((*b)[0].map, "maps/bgmaps/AR0205SR.map");
  EXPECT_EQ((*b)[0].mapWidth, 512);
  EXPECT_DOUBLE_EQ((*b)[0].optimalLength, 386.52);
  EXPECT_EQ((*b)[1].goalY, 357);
}

TEST_F(MovingAi, BadScenarioRowsNameTheLine) {
  auto check = [&](const std::string& text, const std::string& mention) {
    auto r = readScenario(write("bad.scen", text));
    ASSERT_FALSE(r.ok()) << text;
    EXPECT_NE(r.error().message.find(mention), std::string::npos) << r.error().message;
  };
  check("version 1\n0\tm.map\t4\t4\t1\t1\t2\t2\t1.5\n0 m.map 4 4 1 1 2 2 1.5\n", "bad.scen:3:");
  check("version 1.0\n0 m.map 4 4 1 1 2 2\n", "bad.scen:2:");
  check("version 1.0\n0 m.map 4 4 1 x 2 2 1.0\n", "start y");
  check("version 1.0\n0 m.map 4 4 1 1 4 2 1.0\n", "inside");
  check("version 1.0\n0 m.map 4 4 1 1 2 2 nan\n", "optimal length");
  check("version 2\n", "bad.scen:1:");
  check("0 m.map 4 4 1 1 2 2 1.0\n", "bad.scen:1:");
  EXPECT_EQ(readScenario(write("v.scen", "version 7\n")).error().kind, ErrorKind::Version);
}

TEST_F(MovingAi, ScenarioRoundTrip) {
  std::vector<ScenarioEntry> entries = {
      {0, "maps/a.map", 49, 49, 1, 11, 1, 12, 1.0},
      {12, "with space.map", 512, 256, 511, 255, 0, 0, 1234.5678901234}};
  ASSERT_TRUE(writeScenario(entries, dir_ / "rt.scen").ok());
  auto back = readScenario(dir_ / "rt.scen");
  ASSERT_TRUE(back.ok()) << back.error().describe();
  ASSERT_EQ(back->size(), entries.size());
  for (std::size_t i = 0; i < entries.size(); ++i) {
    EXPECT_EQ((*back)[i].bucket, entries[i].bucket);
    EXPECT_EQ((*back)[i].map, entries[i].map);
    EXPECT_EQ((*back)[i].mapWidth, entries[i].mapWidth);
    EXPECT_EQ((*back)[i].mapHeight, entries[i].mapHeight);
    EXPECT_EQ((*back)[i].startX, entries[i].startX);
    EXPECT_EQ((*back)[i].goalY, entries[i].goalY);
    EXPECT_EQ((*back)[i].optimalLength,
              entries[i].optimalLength);  // exact: shortest round-trip text
  }
  entries[0].map = "tab\tname";
  EXPECT_FALSE(writeScenario(entries, dir_ / "bad.scen").ok());
}

// ---- the real benchmark files
const fs::path kMai = fs::path(HYPOSCOPE_SOURCE_DIR) / ".." / "shared" / "maps" / "movingai";

#define SKIP_WITHOUT_SHARED_MAPS() \
  if (!fs::is_directory(kMai)) GTEST_SKIP() << "shared map folder " << kMai << " is absent"

std::vector<std::string> fileLines(const fs::path& f) {
  std::ifstream is(f, std::ios::binary);
  std::vector<std::string> lines;
  std::string l;
  while (std::getline(is, l)) {
    if (!l.empty() && l.back() == '\r') l.pop_back();
    lines.push_back(l);
  }
  return lines;
}

// Compares every cell with the character in the file (rows after the 4-line header, top first).
void expectMatchesFile(const fs::path& f) {
  auto map = readMovingAiMap(f);
  ASSERT_TRUE(map.ok()) << map.error().describe();
  const auto lines = fileLines(f);
  ASSERT_EQ(lines.size(), 4u + static_cast<std::size_t>(map->height()));
  for (int row = 0; row < map->height(); ++row) {
    const std::string& s = lines[4 + static_cast<std::size_t>(row)];
    for (int x = 0; x < map->width(); ++x) {
      const char c = s[static_cast<std::size_t>(x)];
      const auto cost = map->cellCostUnchecked(x, map->height() - 1 - row);
      if (blocked(c)) {
        ASSERT_EQ(cost, kLethalCost) << f << " row " << row << " col " << x;
      } else if (c == '.' || c == 'G') {
        ASSERT_EQ(cost, kFreeCost) << f << " row " << row << " col " << x;
      }
    }
  }
}

TEST(MovingAiShared, BerlinWithCrlfLoads) {
  SKIP_WITHOUT_SHARED_MAPS();
  std::ifstream is(kMai / "grid" / "Berlin_0_256.map", std::ios::binary);
  std::string all((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
  ASSERT_NE(all.find("\r\n"), std::string::npos)
      << "expected CRLF line endings in Berlin_0_256.map";
  auto map = readMovingAiMap(kMai / "grid" / "Berlin_0_256.map");
  ASSERT_TRUE(map.ok()) << map.error().describe();
  EXPECT_EQ(map->width(), 256);
  EXPECT_EQ(map->height(), 256);
  expectMatchesFile(kMai / "grid" / "Berlin_0_256.map");
}

TEST(MovingAiShared, BootybayHasSwampAndWater) {
  SKIP_WITHOUT_SHARED_MAPS();
  const fs::path f = kMai / "grid" / "bootybay.map";
  const auto lines = fileLines(f);
  std::size_t swamps = 0;
  for (std::size_t i = 4; i < lines.size(); ++i)
    swamps += static_cast<std::size_t>(std::count(lines[i].begin(), lines[i].end(), 'S'));
  ASSERT_GT(swamps, 0u);
  auto map = readMovingAiMap(f);
  ASSERT_TRUE(map.ok());
  const auto hist = map->histogram();
  std::size_t costly = 0;
  for (int c = 1; c <= 253; ++c) costly += hist[static_cast<std::size_t>(c)];
  EXPECT_EQ(costly, swamps);
  expectMatchesFile(f);
}

TEST(MovingAiShared, AllGridAndMapfMapsLoad) {
  SKIP_WITHOUT_SHARED_MAPS();
  for (const auto& dir : {kMai / "grid", kMai / "mapf"}) {
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.path().extension() == ".map") expectMatchesFile(e.path());
    }
  }
}

TEST(MovingAiShared, ScenariosOfBothDialectsLoadAndEndOnFreeCells) {
  SKIP_WITHOUT_SHARED_MAPS();
  const auto ar = readScenario(kMai / "grid" / "AR0205SR.map.scen");
  ASSERT_TRUE(ar.ok()) << ar.error().describe();
  EXPECT_EQ(fileLines(kMai / "grid" / "AR0205SR.map.scen")[0], "version 1.0");
  std::size_t rows = 0;
  for (const auto& l : fileLines(kMai / "grid" / "AR0205SR.map.scen")) rows += !l.empty();
  EXPECT_EQ(ar->size(), rows - 1);
  auto map = readMovingAiMap(kMai / "grid" / "AR0205SR.map");
  ASSERT_TRUE(map.ok());
  for (const auto& e : *ar) {
    ASSERT_EQ(e.mapWidth, map->width());
    ASSERT_EQ(map->cellCostUnchecked(e.startX, map->height() - 1 - e.startY), kFreeCost);
    ASSERT_EQ(map->cellCostUnchecked(e.goalX, map->height() - 1 - e.goalY), kFreeCost);
  }
  const auto arena = readScenario(kMai / "grid" / "arena.map.scen");  // version 1, TAB-separated
  ASSERT_TRUE(arena.ok()) << arena.error().describe();
  EXPECT_GT(arena->size(), 0u);
  const auto dot = readScenario(kMai / "grid" / "bootybay.map.scen.dotonly");
  ASSERT_TRUE(dot.ok()) << dot.error().describe();
  EXPECT_EQ(dot->size(), 885u);  // as counted in the shared README
  for (const auto& e : fs::directory_iterator(kMai / "mapf")) {
    if (e.path().extension() == ".scen") {
      EXPECT_TRUE(readScenario(e.path()).ok()) << e.path();
    }
  }
}

}  // namespace
}  // namespace hyposcope
