// The drive benchmark: seeded drives in every mode give the same records run to run, the summary
// and the ratios to SH are what the records say, every output is written and well formed, and
// bad scenarios stop it before the first drive with the file named.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "cli_runner.hpp"
#include "drive_fixtures.hpp"
#include "temp_dir_test.hpp"
#include "hyposcope/bench/drive_bench.hpp"

namespace hyposcope {
namespace {

namespace fs = std::filesystem;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class DriveBench : public testing::TempDirTest {
 protected:
  DriveBench() : TempDirTest("drive_bench") {}
  void SetUp() override {
    TempDirTest::SetUp();
    scenario_ = testing::blockScenario();
  }
  static DriveBenchSettings small() {
    DriveBenchSettings s;
    s.modes = {Mode::SH, Mode::GEGRH};
    s.hypotheses = 2;
    s.drives = 2;
    s.figureDrive = 1;
    s.figureCycles = {0, 1};
    return s;
  }
  fs::path scenario_;
};

TEST_F(DriveBench, SeededDrivesGiveTheSameRecordsInEveryRunAndEveryModeIsDriven) {
  auto a = runDriveBench({scenario_}, small(), "test");
  ASSERT_TRUE(a) << a.error().message;
  auto b = runDriveBench({scenario_}, small(), "test");
  ASSERT_TRUE(b) << b.error().message;
  ASSERT_EQ(a->runs.size(), 4u);
  ASSERT_EQ(b->runs.size(), 4u);
  const std::set<std::string> outcomes{"reached", "collision", "stuck", "time_cap"};
  for (std::size_t i = 0; i < a->runs.size(); ++i) {
    const DriveRunRecord &x = a->runs[i], &y = b->runs[i];
    SCOPED_TRACE("run " + std::to_string(i));
    EXPECT_EQ(x.drive, static_cast<int>(i / 2));
    EXPECT_EQ(x.mode, i % 2 == 0 ? Mode::SH : Mode::GEGRH);
    EXPECT_EQ(x.hypotheses, x.mode == Mode::SH ? 1 : 2);
    EXPECT_TRUE(outcomes.count(x.outcome)) << x.outcome << ": " << x.message;
    EXPECT_GT(x.cycles, 0);
    EXPECT_GT(x.expansions, 0u);
    // Everything but the wall-clock planning times repeats (a fixed expansion budget per plan).
    EXPECT_EQ(x.outcome, y.outcome);
    EXPECT_EQ(x.time, y.time);
    EXPECT_EQ(x.distance, y.distance);
    EXPECT_EQ(x.sideSwitches, y.sideSwitches);
    EXPECT_EQ(x.meanDeviation, y.meanDeviation);
    EXPECT_EQ(x.expansions, y.expansions);
  }
  // The two seeded drives differ (another perception draw).
  EXPECT_FALSE(a->runs[0].distance == a->runs[2].distance && a->runs[0].expansions == a->runs[2].expansions);
}

TEST_F(DriveBench, TheSummaryAndTheRatiosAreWhatTheRecordsSay) {
  DriveBenchResults r;
  r.settings = small();
  r.scenarios = {{"s", "s.json", 2, 1000, 60}};
  // SH: drive 0 reached in 20 s over 50 m with 2 switches; drive 1 a collision after 30 m, 1 switch.
  // GEGRH: drive 0 reached in 22 s over 50 m with 0 switches; drive 1 reached in 25 s over 80 m, 1 switch.
  auto rec = [](int drive, Mode m, const char* outcome, double time, double dist, int sw, int coll) {
    DriveRunRecord x;
    x.scenario = "s";
    x.drive = drive;
    x.mode = m;
    x.outcome = outcome;
    x.time = time;
    x.distance = dist;
    x.sideSwitches = sw;
    x.collisions = coll;
    x.meanDeviation = 0.5 * sw;
    return x;
  };
  r.runs = {rec(0, Mode::SH, "reached", 20, 50, 2, 0), rec(0, Mode::GEGRH, "reached", 22, 50, 0, 0),
            rec(1, Mode::SH, "collision", 12, 30, 1, 1), rec(1, Mode::GEGRH, "reached", 25, 80, 1, 0)};
  const auto groups = summarizeDrives(r);
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].reached, 1);
  EXPECT_EQ(groups[0].collisions, 1);
  EXPECT_DOUBLE_EQ(groups[0].sideSwitchesPer100m(), 100.0 * 3 / 80);
  EXPECT_DOUBLE_EQ(groups[1].sideSwitchesPer100m(), 100.0 * 1 / 130);
  EXPECT_EQ(groups[1].timeToGoal.n, 2u);
  EXPECT_DOUBLE_EQ(groups[1].timeToGoal.mean, 23.5);
  const auto ratios = driveRatiosToSh(r);
  ASSERT_EQ(ratios.size(), 1u);
  EXPECT_DOUBLE_EQ(ratios[0].sideSwitches, (1.0 / 130) / (3.0 / 80));
  EXPECT_EQ(ratios[0].paired, 1);  // only drive 0 was reached by both
  EXPECT_DOUBLE_EQ(ratios[0].timeToGoal, 22.0 / 20.0);
  EXPECT_EQ(ratios[0].collisions, 0);
  EXPECT_EQ(ratios[0].shCollisions, 1);
  const std::string md = driveBenchMarkdown(r);
  EXPECT_NE(md.find("| Reached the goal | 1/2 (50.0%) | 2/2 (100.0%) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| GEGRH / SH | 0.21 | 1.10 (1 drives) | 0 (1) |"), std::string::npos) << md;
  EXPECT_NE(md.find("## Drives that did not reach the goal (1)"), std::string::npos) << md;
}

TEST_F(DriveBench, WritesTheTablesTheBoxPlotsAndThePlansFigure) {
  auto r = runDriveBench({scenario_}, small(), "test");
  ASSERT_TRUE(r) << r.error().message;
  const fs::path out = dir_ / "out";
  ASSERT_TRUE(writeDriveBenchOutputs(*r, out));
  for (const char* f : {kDriveBenchMarkdownFile, kDriveBenchCsvFile, kDriveBenchJsonFile, "box_side_switches.svg",
                        "box_deviation.svg", "box_time_to_goal.svg", "box_planning_time.svg", "plans_block.svg"}) {
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  }
  const std::string csv = testing::slurp(out / kDriveBenchCsvFile);
  EXPECT_EQ(count(csv, "\nblock,"), 4u) << csv;
  const auto j = nlohmann::json::parse(testing::slurp(out / kDriveBenchJsonFile));
  EXPECT_EQ(j.at("format"), kDriveBenchFormat);
  EXPECT_EQ(j.at("version"), kDriveBenchFormatVersion);
  EXPECT_EQ(j.at("runs").size(), 4u);
  EXPECT_EQ(j.at("summary").size(), 2u);
  EXPECT_EQ(j.at("against_sh").size(), 1u);
  EXPECT_EQ(j.at("source").at("command"), "test");
  const std::string box = testing::slurp(out / "box_side_switches.svg");
  EXPECT_EQ(count(box, "<g class=\"box\""), 2u);
  EXPECT_NE(box.find("data-scenario=\"block\" data-mode=\"gegrh\""), std::string::npos);
  const std::string plans = testing::slurp(out / "plans_block.svg");
  EXPECT_NE(plans.find("<svg"), std::string::npos);
  EXPECT_GE(count(plans, "<path"), 2u) << "a plan per shown cycle and mode";
}

TEST_F(DriveBench, ABadScenarioStopsItBeforeTheFirstDriveNamingTheFile) {
  auto missing = runDriveBench({scenario_, dir_ / "nope.json"}, small(), "test");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("nope.json"), std::string::npos) << missing.error().message;
  const fs::path twin = testing::copyBlockScenario(dir_, "block", "twin.json");
  auto twice = runDriveBench({scenario_, twin}, small(), "test");
  ASSERT_FALSE(twice);
  EXPECT_NE(twice.error().message.find("a second scenario named 'block'"), std::string::npos);
}

TEST_F(DriveBench, TheCommandLineWritesItsOutputsAndRefusesBadUsage) {
  const std::string out = (dir_ / "cli").string();
  auto ok = testing::runCli("bench --drives " + scenario_.string() + " --modes sh --seeds 1 --figure-drive -1 --out " +
                            out, "2>/dev/null");
  EXPECT_EQ(ok.code, 0) << ok.out;
  EXPECT_NE(ok.out.find("| Reached the goal |"), std::string::npos) << ok.out;
  EXPECT_TRUE(fs::is_regular_file(fs::path(out) / kDriveBenchJsonFile));
  EXPECT_FALSE(fs::exists(fs::path(out) / "plans_block.svg"));
  EXPECT_EQ(testing::runCli("bench --drives " + scenario_.string() + " --seeds 0").code, 2);
  EXPECT_EQ(testing::runCli("bench --drives " + scenario_.string() + " --figure-drive 5 --seeds 2").code, 2);
  EXPECT_EQ(testing::runCli("bench --drives " + scenario_.string() + " --modes xyz").code, 2);
  EXPECT_EQ(testing::runCli("bench --drives=").code, 2);
  auto missing = testing::runCli("bench --drives " + (dir_ / "nope.json").string() + " --out " + out);
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.out.find("nope.json"), std::string::npos) << missing.out;
  auto help = testing::runCli("bench --drives --help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("Usage: hyposcope bench --drives"), std::string::npos) << help.out;
}

}  // namespace
}  // namespace hyposcope
