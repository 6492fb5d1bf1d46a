// `hyposcope bench` end to end: runs the built CLI on datasets/demo and on broken copies of a
// small dataset, and checks exit codes, messages and the files written.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bench_fixtures.hpp"
#include "hyposcope/bench/benchmark.hpp"

namespace hyposcope {
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

CliRun run(const std::string& args, const fs::path& errFile) {
  CliRun r;
  const std::string cmd =
      std::string("\"") + HYPOSCOPE_CLI + "\" " + args + " 2>\"" + errFile.string() + "\"";
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  std::size_t n = 0;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = testing::readAll(errFile);
  return r;
}

class CliBench : public ::testing::Test {
 protected:
  CliRun bench(const std::string& args) { return run("bench " + args, dir_.path() / "stderr.txt"); }
  const fs::path& dir() const { return dir_.path(); }
  static std::string demo() { return std::string(HYPOSCOPE_SOURCE_DIR) + "/datasets/demo"; }

 private:
  testing::TempDir dir_{"cli_bench"};
};

TEST_F(CliBench, HelpAndUsageErrors) {
  auto help = bench("--help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("--shard I/N"), std::string::npos);
  EXPECT_NE(help.out.find("bench merge"), std::string::npos);
  EXPECT_NE(help.out.find("--resume"), std::string::npos);
  EXPECT_NE(help.out.find("--max-runs N"), std::string::npos);
  EXPECT_NE(help.out.find(kBenchJournalFile), std::string::npos);
  EXPECT_EQ(bench("merge --help").code, 0);

  auto mode = bench(demo() + " --modes sh,vhe");
  EXPECT_EQ(mode.code, 2);
  EXPECT_NE(mode.err.find("unknown mode 'vhe'"), std::string::npos) << mode.err;
  EXPECT_EQ(bench(demo() + " --hypotheses 0").code, 2);
  EXPECT_EQ(bench(demo() + " --shard 2/2").code, 2);
  EXPECT_EQ(bench(demo() + " --jobs 0").code, 2);
  EXPECT_EQ(bench(demo() + " --time-limit -1").code, 2);
  EXPECT_EQ(bench(demo() + " --epsilon 0.5").code, 2);
  EXPECT_EQ(bench(demo() + " --frobnicate").code, 2);
  EXPECT_EQ(bench("").code, 2);
  EXPECT_EQ(bench("merge " + dir().string()).code, 2);  // no --out

  auto noIndex = bench(dir().string() + " --out " + (dir() / "o").string());
  EXPECT_EQ(noIndex.code, 1);
  EXPECT_NE(noIndex.err.find("index.json"), std::string::npos) << noIndex.err;
}

TEST_F(CliBench, DemoDatasetEndToEnd) {
  const fs::path out = dir() / "demo";
  auto r = bench(demo() + " --modes sh,veh,gegrh --hypotheses 2,3 --time-limit 0.5 --out " +
                 out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  // The table on stdout, progress and the file list on stderr.
  EXPECT_NE(r.out.find("## 2 hypotheses"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("## 3 hypotheses"), std::string::npos);
  EXPECT_NE(r.out.find("| Planning time (s) |"), std::string::npos);
  EXPECT_NE(r.err.find("20/20 runs"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("ETA"), std::string::npos);
  EXPECT_NE(r.err.find("written to"), std::string::npos);
  for (const char* f : {kBenchJsonFile, kBenchCsvFile, kBenchMarkdownFile, kBenchPathDurationSvg,
                        kBenchPlanningTimeSvg}) {
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  }
  auto results = readBenchJson(out / kBenchJsonFile);
  ASSERT_TRUE(results.ok()) << results.error().message;
  EXPECT_EQ(results->datasetName, "demo");
  EXPECT_EQ(results->datasetProblems, 4u);
  ASSERT_EQ(results->runs.size(), 4u * 5);  // SH once, VEH and GEGRH at 2 and 3 maps
  for (const RunRecord& x : results->runs) {
    EXPECT_NE(x.status, "error") << x.error;
    EXPECT_LE(x.planningTime, 5.0);  // bounded by the 0.5 s limit plus setup, loosely
  }
  EXPECT_EQ(results->settings.timeLimit, 0.5);
  ASSERT_EQ(results->sources.size(), 1u);
  EXPECT_NE(results->sources[0].command.find("--time-limit 0.5"), std::string::npos);
  EXPECT_FALSE(results->sources[0].machine.cpu.empty());
  EXPECT_GT(results->sources[0].machine.cores, 0u);
  EXPECT_EQ(testing::readAll(out / kBenchMarkdownFile), r.out);
}

TEST_F(CliBench, ShardsMergedByTheCliEqualASingleRun) {
  // No deadline on the demo problems: every field but the timings is deterministic.
  const std::string common = demo() + " --modes sh,gegrh --hypotheses 3 --time-limit 0";
  ASSERT_EQ(bench(common + " --out " + (dir() / "all").string()).code, 0);
  ASSERT_EQ(bench(common + " --shard 0/2 --out " + (dir() / "s0").string()).code, 0);
  ASSERT_EQ(bench(common + " --shard 1/2 --out " + (dir() / "s1").string()).code, 0);
  auto merged = bench("merge " + (dir() / "s1").string() + " " + (dir() / "s0").string() +
                      " --out " + (dir() / "merged").string());
  ASSERT_EQ(merged.code, 0) << merged.err;
  auto all = readBenchJson(dir() / "all" / kBenchJsonFile);
  auto m = readBenchJson(dir() / "merged" / kBenchJsonFile);
  ASSERT_TRUE(all.ok() && m.ok());
  ASSERT_EQ(m->runs.size(), all->runs.size());
  for (std::size_t i = 0; i < m->runs.size(); ++i) {
    EXPECT_TRUE(sameOutcome(m->runs[i], all->runs[i])) << i;
  }
  EXPECT_EQ(m->sources.size(), 2u);
  // Merging one shard alone is refused: a missing shard would shrink the table silently.
  auto partial = bench("merge " + (dir() / "s0").string() + " --out " + (dir() / "bad").string());
  EXPECT_EQ(partial.code, 1);
  EXPECT_NE(partial.err.find("shard missing"), std::string::npos) << partial.err;
}

TEST_F(CliBench, BrokenProblemsAreNamedAndTheRestIsPlanned) {
  const fs::path data = dir() / "tiny";
  testing::writeTinyDataset(data, 3);
  fs::remove(data / "maps" / "p000_h2.png");
  std::string text = testing::readAll(data / "p001.json");
  text.replace(text.find("\"version\": 1"), 12, "\"version\": 7");
  testing::writeAll(data / "p001.json", text);

  auto r = bench(data.string() + " --modes sh,veh --hypotheses 2 --time-limit 0 --out " +
                 (dir() / "out").string());
  EXPECT_EQ(r.code, 3) << r.err;  // finished, with errors
  EXPECT_NE(r.err.find("p000_h2.png"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("p001.json"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("continuing"), std::string::npos);
  EXPECT_NE(r.out.find("| Errors | 2 | 2 |"), std::string::npos) << r.out;
  auto results = readBenchJson(dir() / "out" / kBenchJsonFile);
  ASSERT_TRUE(results.ok());
  ASSERT_EQ(results->runs.size(), 6u);
  for (const RunRecord& x : results->runs) {
    EXPECT_EQ(x.status == "error", x.problemIndex < 2) << x.problem << " " << x.error;
  }
}

TEST_F(CliBench, StoppedRunResumesToTheSameRowsAsOneRun) {
  const fs::path data = dir() / "tiny";
  testing::writeTinyDataset(data, 3);
  const std::string common =
      data.string() + " --modes sh,veh,gegrh --hypotheses 2,3 --time-limit 0 --out ";
  ASSERT_EQ(bench(common + (dir() / "all").string()).code, 0);
  EXPECT_FALSE(fs::exists(dir() / "all" / kBenchJournalFile)) << "removed once written";

  // Stopped after 7 of 15 runs: the journal holds them, no outputs yet.
  const fs::path out = dir() / "sliced";
  const fs::path journal = out / kBenchJournalFile;
  auto first = bench(common + out.string() + " --max-runs 7");
  EXPECT_EQ(first.code, 4) << first.err;
  EXPECT_NE(first.err.find("8 left; continue with --resume"), std::string::npos) << first.err;
  EXPECT_FALSE(fs::exists(out / kBenchJsonFile));
  std::string text = testing::readAll(journal);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2 + 7);
  // As if killed while writing the 7th run: half its line is on disk.
  text.resize(text.size() - 40);
  testing::writeAll(journal, text);

  // Without --resume the journal is not overwritten.
  auto fresh = bench(common + out.string());
  EXPECT_EQ(fresh.code, 1);
  EXPECT_NE(fresh.err.find("--resume"), std::string::npos) << fresh.err;
  // Other settings are refused, saying which.
  auto other = bench(data.string() + " --modes sh,veh,gegrh --hypotheses 2,3 --time-limit 0.5 " +
                     "--resume --out " + out.string());
  EXPECT_EQ(other.code, 1);
  EXPECT_NE(other.err.find("cannot resume"), std::string::npos) << other.err;
  EXPECT_NE(other.err.find("time limit 0.5 s"), std::string::npos) << other.err;

  auto rest = bench(common + out.string() + " --resume");
  ASSERT_EQ(rest.code, 0) << rest.err;
  EXPECT_NE(rest.err.find("line 9 is incomplete"), std::string::npos) << rest.err;
  EXPECT_NE(rest.err.find("6 of 15 runs recorded"), std::string::npos) << rest.err;
  EXPECT_NE(rest.err.find("15/15 runs"), std::string::npos) << rest.err;
  EXPECT_FALSE(fs::exists(journal));
  auto all = readBenchJson(dir() / "all" / kBenchJsonFile);
  auto resumed = readBenchJson(out / kBenchJsonFile);
  ASSERT_TRUE(all.ok() && resumed.ok());
  ASSERT_EQ(resumed->runs.size(), all->runs.size());
  for (std::size_t i = 0; i < all->runs.size(); ++i) {
    EXPECT_TRUE(sameOutcome(resumed->runs[i], all->runs[i])) << i;
  }
  ASSERT_EQ(resumed->sources.size(), 2u) << "both sessions are named";
  EXPECT_NE(resumed->sources[0].command.find("--max-runs 7"), std::string::npos);
  EXPECT_NE(resumed->sources[1].command.find("--resume"), std::string::npos);
  // The table's rows, timings aside, are the uninterrupted run's.
  auto rows = [](const std::string& md) {
    std::string keep;
    std::istringstream in(md);
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("| Solved", 0) == 0 || line.rfind("| Path duration", 0) == 0 ||
          line.rfind("| Expansions", 0) == 0 || line.rfind("| Reroutes", 0) == 0) {
        keep += line + "\n";
      }
    }
    return keep;
  };
  const std::string want = rows(testing::readAll(dir() / "all" / kBenchMarkdownFile));
  EXPECT_FALSE(want.empty());
  EXPECT_EQ(rows(testing::readAll(out / kBenchMarkdownFile)), want);

  EXPECT_EQ(bench(common + out.string() + " --max-runs 0").code, 2);
}

TEST_F(CliBench, ParallelJobsSayTimingsAreNotForComparison) {
  const fs::path data = dir() / "tiny";
  testing::writeTinyDataset(data, 2);
  auto r = bench(data.string() + " --modes sh --jobs 2 --time-limit 0 --out " +
                 (dir() / "out").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("not for comparison"), std::string::npos);
  EXPECT_NE(r.out.find("Timings are not for comparison"), std::string::npos);
  const auto j = nlohmann::json::parse(testing::readAll(dir() / "out" / kBenchJsonFile));
  EXPECT_EQ(j["timing_comparable"], false);
  EXPECT_EQ(j["sources"][0]["jobs"], 2);
}

}  // namespace
}  // namespace hyposcope
