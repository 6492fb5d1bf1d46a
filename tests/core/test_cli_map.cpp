// `hyposcope map info`: runs the built CLI and checks its output and exit codes. Expected counts
// come from the map text the test writes, not from the library.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "temp_dir_test.hpp"
#include "cli_runner.hpp"

namespace {

namespace fs = std::filesystem;

struct Run {
  int code = -1;
  std::string out;  // stdout and stderr together
};

Run run(const std::string& args) {
  const auto r = hyposcope::testing::runCli(args);
  return {r.code, r.out};
}

Run runStdout(const std::string& args) {
  const auto r = hyposcope::testing::runCli(args, "2>/dev/null");
  return {r.code, r.out};
}

class CliMap : public hyposcope::testing::TempDirTest {
 protected:
  CliMap() : TempDirTest("cli") {}
};

const std::vector<std::string> kRows = {"@@@@@", "@..S@", "@.T.@", "@@@@@"};

fs::path writeMap(const fs::path& dir) {
  std::ofstream os(dir / "m.map");
  os << "type octile\nheight " << kRows.size() << "\nwidth " << kRows[0].size() << "\nmap\n";
  for (const auto& r : kRows) os << r << "\n";
  return dir / "m.map";
}

std::size_t countChars(const std::string& chars) {
  std::size_t n = 0;
  for (const auto& r : kRows) {
    for (char c : r) n += chars.find(c) != std::string::npos;
  }
  return n;
}

TEST_F(CliMap, HelpWorksAtBothLevels) {
  auto top = run("map --help");
  EXPECT_EQ(top.code, 0);
  EXPECT_NE(top.out.find("info FILE"), std::string::npos) << top.out;
  auto info = run("map info --help");
  EXPECT_EQ(info.code, 0);
  EXPECT_NE(info.out.find("--json"), std::string::npos) << info.out;
  auto main = run("--help");
  EXPECT_NE(main.out.find("map"), std::string::npos);
}

TEST_F(CliMap, JsonCountsMatchTheMapText) {
  const fs::path f = writeMap(dir_);
  auto r = runStdout("map info \"" + f.string() + "\" --json --resolution 0.5");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["format"], "movingai");
  EXPECT_EQ(j["width_cells"], 5);
  EXPECT_EQ(j["height_cells"], 4);
  EXPECT_DOUBLE_EQ(j["resolution"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j["width_m"].get<double>(), 2.5);
  EXPECT_DOUBLE_EQ(j["bounds"]["max_y"].get<double>(), 2.0);
  const auto& h = j["histogram"];
  EXPECT_EQ(h["free"]["count"], countChars(".G"));
  EXPECT_EQ(h["lethal"]["count"], countChars("@OTW"));
  EXPECT_EQ(h["unknown"]["count"], 0);
  std::size_t costly = 0, total = 0;
  for (const auto& [k, v] : h.items()) {
    total += v["count"].get<std::size_t>();
    if (k.rfind("costly", 0) == 0) costly += v["count"].get<std::size_t>();
  }
  EXPECT_EQ(costly, countChars("S"));
  EXPECT_EQ(total, 20u);
  EXPECT_NEAR(h["lethal"]["percent"].get<double>(), 100.0 * countChars("@OTW") / 20.0, 1e-9);
}

TEST_F(CliMap, TextOutputShowsSizeAndHistogram) {
  const fs::path f = writeMap(dir_);
  auto r = run("map info \"" + f.string() + "\"");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("5 x 4 cells"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Moving AI"), std::string::npos);
  const std::size_t lethalLine = r.out.find("lethal (254)");
  ASSERT_NE(lethalLine, std::string::npos);
  const std::string line = r.out.substr(lethalLine, r.out.find('\n', lethalLine) - lethalLine);
  // Built by appending: GCC 12 warns falsely (-Wrestrict, PR 105651) on " " + std::string&&.
  std::string count = " ";
  count += std::to_string(countChars("@OTW"));
  count += " ";
  EXPECT_NE(line.find(count), std::string::npos) << line;
  char pct[32];
  std::snprintf(pct, sizeof pct, "%.2f%%", 100.0 * countChars("@OTW") / 20.0);
  EXPECT_NE(line.find(pct), std::string::npos) << line;
}

TEST_F(CliMap, BadFilesExitWithOneAndSayWhy) {
  auto missing = run("map info \"" + (dir_ / "nope.map").string() + "\"");
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.out.find("nope.map"), std::string::npos) << missing.out;
  std::ofstream(dir_ / "bad.yaml") << "image: x.pgm\norigin: [0, 0, 0]\n";
  auto bad = run("map info \"" + (dir_ / "bad.yaml").string() + "\"");
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.out.find("resolution"), std::string::npos) << bad.out;
  std::ofstream(dir_ / "x.txt") << "hello";
  auto ext = run("map info \"" + (dir_ / "x.txt").string() + "\"");
  EXPECT_EQ(ext.code, 1);
  EXPECT_NE(ext.out.find("extension"), std::string::npos) << ext.out;
}

TEST_F(CliMap, UsageErrorsExitWithTwo) {
  EXPECT_EQ(run("map").code, 2);
  EXPECT_EQ(run("map info").code, 2);
  EXPECT_EQ(run("map info a.map b.map").code, 2);
  EXPECT_EQ(run("map info a.map --bogus").code, 2);
  EXPECT_EQ(run("map frobnicate").code, 2);
  EXPECT_EQ(run("map info a.map --resolution abc").code, 2);
}

TEST(CliMapShared, DepotInfo) {
  const fs::path depot = fs::path(HYPOSCOPE_SOURCE_DIR) / ".." / "shared" / "maps" / "ros" /
                         "nav2_bringup" / "depot.yaml";
  if (!fs::exists(depot)) GTEST_SKIP() << "shared map folder is absent (" << depot << ")";
  auto r = runStdout("map info \"" + depot.string() + "\" --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["format"], "ros");
  EXPECT_EQ(j["width_cells"], 604);  // the PGM header of depot.pgm
  EXPECT_EQ(j["height_cells"], 307);
  EXPECT_DOUBLE_EQ(j["resolution"].get<double>(), 0.05);
  EXPECT_EQ(j["histogram"]["unknown"]["count"], 0);  // free_thresh 0.25 turns 205-grey into free
  EXPECT_NE(j["format_description"].get<std::string>().find("free_thresh 0.25"), std::string::npos);
}

}  // namespace
