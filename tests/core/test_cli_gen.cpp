// `hyposcope gen`: runs the built CLI; its help lists every generator parameter, the importer
// writes a dataset from a map the test writes, and bad usage or input gives clear exit codes.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "temp_dir_test.hpp"
#include "cli_runner.hpp"
#include "hyposcope/gen/generator.hpp"
#include "hyposcope/problem/problem.hpp"

namespace {

namespace fs = std::filesystem;

using hyposcope::testing::CliRun;

CliRun run(const std::string& args) { return hyposcope::testing::runCli(args); }

class CliGen : public hyposcope::testing::TempDirTest {
 protected:
  CliGen() : TempDirTest("cli_gen") {}
};

// 60 x 20 open cells with a wall of trees and one gap, used at 1 m/cell.
std::string openMap() {
  std::string s = "type octile\nheight 20\nwidth 60\nmap\n";
  for (int r = 0; r < 20; ++r) {
    std::string row(60, '.');
    if (r < 8 || r > 12) row[30] = 'T';
    s += row + "\n";
  }
  return s;
}

TEST_F(CliGen, HelpListsEveryParameterWithItsDefaults) {
  const CliRun r = run("gen --help");
  EXPECT_EQ(r.code, 0);
  for (const auto& spec : hyposcope::generatorParamSpecs()) {
    EXPECT_NE(r.out.find(spec.name), std::string::npos) << spec.name << " missing from gen --help";
  }
  EXPECT_NE(r.out.find("--from-map"), std::string::npos);
  EXPECT_NE(r.out.find("--scen"), std::string::npos);
  EXPECT_NE(r.out.find("field221"), std::string::npos);
  EXPECT_NE(r.out.find("--config FILE"), std::string::npos);
  EXPECT_NE(r.out.find("--only IDS"), std::string::npos);
}

TEST_F(CliGen, FromMapWritesADatasetAndReportsSkippedRows) {
  write("open.map", openMap());
  const std::string out = (dir_ / "ds").string();
  const CliRun r = run(
      "gen --from-map " + (dir_ / "open.map").string() + " --out " + out +
      " --seed 4 --set drive.goal_ahead_min=15,drive.goal_ahead_max=20,perception.sensor_range=25");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("problems to " + out + " along a"), std::string::npos) << r.out;
  auto index = hyposcope::readDatasetIndex(out);
  ASSERT_TRUE(index.ok()) << index.error().message;
  EXPECT_GE(index->problems.size(), 5u);
  EXPECT_EQ(index->name, "open");
  for (const auto& p : index->problems) {
    auto problem = hyposcope::readProblem(p);
    ASSERT_TRUE(problem.ok()) << problem.error().message;
  }

  // Scenarios: row 1 is fine, row 2 starts in the tree wall.
  write("open.map.scen",
        "version "
        "1\n0\topen.map\t60\t20\t5\t10\t55\t10\t50\n1\topen.map\t60\t20\t30\t2\t55\t10\t26\n");
  const CliRun s = run("gen --from-map " + (dir_ / "open.map").string() + " --scen " +
                       (dir_ / "open.map.scen").string() + " --out " + (dir_ / "sc").string() +
                       " --name fieldtest");
  ASSERT_EQ(s.code, 0) << s.out;
  EXPECT_NE(s.out.find("wrote 1 problems"), std::string::npos) << s.out;
  EXPECT_NE(s.out.find("from 2 scenario rows (1 skipped)"), std::string::npos) << s.out;
  EXPECT_NE(s.out.find("row 2: start"), std::string::npos) << s.out;
  EXPECT_TRUE(fs::exists(dir_ / "sc" / "fieldtest-s0000.json"));
}

using hyposcope::testing::slurp;

TEST_F(CliGen, ConfigRegeneratesShippedProblemsFromTheRecord) {
  const fs::path shipped = fs::path(HYPOSCOPE_SOURCE_DIR) / "datasets" / "field221";
  const fs::path out = dir_ / "f";
  // One problem of the first drive (the cheapest to reach), and one name that is not a problem.
  const CliRun r = run("gen --config " + (shipped / "generator.json").string() +
                       " --only d00_c03,d99_c00 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("wrote 1 problems"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--only d99_c00: not written"), std::string::npos) << r.out;
  std::size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    if (!e.is_regular_file()) continue;
    ++files;
    const fs::path rel = fs::relative(e.path(), out);
    EXPECT_EQ(slurp(e.path()), slurp(shipped / rel)) << rel << " differs from the shipped file";
  }
  EXPECT_EQ(files, 1u + 2u * 3u) << "the problem and its 3 maps";
}

TEST_F(CliGen, ConfigRegeneratesAnImportAndChecksItsMap) {
  write("open.map", openMap());
  const std::string a = (dir_ / "a").string();
  ASSERT_EQ(run("gen --from-map " + (dir_ / "open.map").string() + " --out " + a +
                " --seed 4 --set drive.goal_ahead_min=15,drive.goal_ahead_max=20,"
                "perception.sensor_range=25")
                .code,
            0);
  const std::string record = a + "/generator.json";
  const CliRun same = run("gen --config " + record + " --out " + (dir_ / "b").string());
  ASSERT_EQ(same.code, 0) << same.out;
  EXPECT_NE(same.out.find("generator.json equals " + record), std::string::npos) << same.out;
  for (const auto& e : fs::recursive_directory_iterator(a)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), a);
    EXPECT_EQ(slurp(e.path()), slurp(dir_ / "b" / rel)) << rel;
  }

  // The map moved: named in the message, found again with --from-map.
  fs::rename(dir_ / "open.map", dir_ / "elsewhere.map");
  const CliRun lost = run("gen --config " + record + " --out " + (dir_ / "c").string());
  EXPECT_EQ(lost.code, 1);
  EXPECT_NE(lost.out.find(record + ": source.map: "), std::string::npos) << lost.out;
  EXPECT_NE(lost.out.find("--from-map"), std::string::npos) << lost.out;
  const CliRun found = run("gen --config " + record + " --from-map " +
                           (dir_ / "elsewhere.map").string() + " --out " + (dir_ / "c").string());
  EXPECT_EQ(found.code, 0) << found.out;
  EXPECT_EQ(slurp(dir_ / "c" / "generator.json"), slurp(a + "/generator.json"));
  // Another map in its place: the content hash differs.
  std::string moved = openMap();
  moved[moved.find("map\n") + 4] = 'T';  // one more obstacle cell in the first row
  write("elsewhere.map", moved);
  const CliRun other = run("gen --config " + record + " --from-map " +
                           (dir_ / "elsewhere.map").string() + " --out " + (dir_ / "d").string());
  EXPECT_EQ(other.code, 1);
  EXPECT_NE(other.out.find("source.map_hash"), std::string::npos) << other.out;

  // A record whose outputs say something else than its inputs give: written, but exit 3.
  write("open.map", openMap());
  nlohmann::json wrong = nlohmann::json::parse(slurp(record));
  wrong["problems"] = 9999;
  write("wrong.json", wrong.dump(2));
  const CliRun differs = run("gen --config " + (dir_ / "wrong.json").string() + " --out " +
                             (dir_ / "e").string());
  EXPECT_EQ(differs.code, 3) << differs.out;
  EXPECT_NE(differs.out.find("differs from"), std::string::npos) << differs.out;
  EXPECT_NE(differs.out.find("in: problems;"), std::string::npos) << differs.out;
}

TEST_F(CliGen, ConfigUsageAndBadRecords) {
  const std::string record =
      std::string(HYPOSCOPE_SOURCE_DIR) + "/datasets/demo/generator.json";
  EXPECT_EQ(run("gen --config " + record).code, 2) << "--out is required";
  EXPECT_EQ(run("gen demo --config " + record + " --out x").code, 2);
  EXPECT_EQ(run("gen --config " + record + " --seed 3 --out x").code, 2);
  EXPECT_EQ(run("gen --config " + record + " --set field.rocks=3 --out x").code, 2);
  EXPECT_EQ(run("gen --from-map a.map --only d00_c02 --out x").code, 2);
  write("v1.json", "{\"format\": \"hyposcope-generator\", \"version\": 1}");
  const CliRun v1 = run("gen --config " + (dir_ / "v1.json").string() + " --out " +
                        (dir_ / "o").string());
  EXPECT_EQ(v1.code, 1);
  EXPECT_NE(v1.out.find("v1.json: \"version\" is 1"), std::string::npos) << v1.out;
  EXPECT_FALSE(fs::exists(dir_ / "o")) << "nothing is written for a bad record";
}

TEST_F(CliGen, BadUsageAndBadInput) {
  EXPECT_EQ(run("gen").code, 2);
  EXPECT_EQ(run("gen nosuch").code, 2);
  EXPECT_EQ(run("gen demo --scen x.scen").code, 2) << "--scen needs --from-map";
  EXPECT_EQ(run("gen demo --set drive.cycles").code, 2);
  const CliRun unknownParam = run("gen demo --set drive.cycle=3 --out " + (dir_ / "x").string());
  EXPECT_EQ(unknownParam.code, 2);
  EXPECT_NE(unknownParam.out.find("drive.cycle"), std::string::npos) << unknownParam.out;
  EXPECT_EQ(run("gen demo --seed -1").code, 2);
  EXPECT_EQ(run("gen demo --from-map a.map").code, 2) << "a NAME and --from-map together";
  const CliRun missing =
      run("gen --from-map " + (dir_ / "nothing.map").string() + " --out " + (dir_ / "y").string());
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.out.find("nothing.map"), std::string::npos) << missing.out;
  write("open.map", openMap());
  const CliRun badRes = run("gen --from-map " + (dir_ / "open.map").string() +
                            " --resolution 0 --out " + (dir_ / "z").string());
  EXPECT_EQ(badRes.code, 1);
  EXPECT_NE(badRes.out.find("--resolution"), std::string::npos) << badRes.out;
}

}  // namespace
