// The benchmark runner: which runs it makes, that shards merged equal one run, that parallel
// runs give the same outcomes, and that broken problems are recorded as failed while the rest
// goes on. Problems are planned without a deadline, so every field except the timings is
// deterministic.
#include <gtest/gtest.h>

#include <set>

#include "bench_fixtures.hpp"
#include "hyposcope/bench/benchmark.hpp"

namespace hyposcope {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;
using testing::writeTinyDataset;

BenchOptions options(std::vector<Mode> modes = {Mode::SH, Mode::VEH, Mode::GEGRH},
                     std::vector<int> hyps = {2, 3}) {
  BenchOptions o;
  o.settings.modes = std::move(modes);
  o.settings.hypotheses = std::move(hyps);
  o.settings.timeLimit = 0.0;  // no deadline: outcomes do not depend on the machine's speed
  o.command = "test";
  return o;
}

void expectSameOutcomes(const std::vector<RunRecord>& a, const std::vector<RunRecord>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(sameOutcome(a[i], b[i]))
        << "run " << i << ": " << a[i].problem << " " << modeName(a[i].mode) << " "
        << a[i].hypotheses << " vs " << b[i].problem << " " << modeName(b[i].mode) << " "
        << b[i].hypotheses;
  }
}

TEST(BenchRun, EveryModeAndCountWithShOncePerProblem) {
  TempDir dir("bench_run");
  writeTinyDataset(dir.path(), 3);
  auto r = runBenchmark(dir.path(), options());
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->datasetName, "tiny");
  EXPECT_EQ(r->datasetProblems, 3u);
  ASSERT_EQ(r->runs.size(), 3u * (1 + 2 + 2));  // SH once, VEH and GEGRH at 2 and 3
  std::vector<std::tuple<std::size_t, Mode, int>> order;
  for (const RunRecord& x : r->runs) order.emplace_back(x.problemIndex, x.mode, x.hypotheses);
  const std::vector<std::tuple<std::size_t, Mode, int>> first5 = {{0, Mode::SH, 1},
                                                                  {0, Mode::VEH, 2},
                                                                  {0, Mode::VEH, 3},
                                                                  {0, Mode::GEGRH, 2},
                                                                  {0, Mode::GEGRH, 3}};
  EXPECT_TRUE(std::equal(first5.begin(), first5.end(), order.begin()));
  for (const RunRecord& x : r->runs) {
    EXPECT_EQ(x.problem, "p00" + std::to_string(x.problemIndex) + ".json");
    EXPECT_EQ(x.name, "p00" + std::to_string(x.problemIndex));
    EXPECT_NE(x.status, "error") << x.error;
    EXPECT_FALSE(x.timeLimitHit);
    if (x.solved) {
      EXPECT_GT(x.pathDuration, 0.0);
      EXPECT_GT(x.expansions, 0u);
    }
  }
  ASSERT_EQ(r->sources.size(), 1u);
  EXPECT_EQ(r->sources[0].command, "test");
  EXPECT_FALSE(r->sources[0].gitRev.empty());
  EXPECT_FALSE(r->sources[0].date.empty());
  EXPECT_TRUE(r->timingComparable());
}

TEST(BenchRun, RepeatedRunsHaveTheSameOutcome) {
  TempDir dir("bench_repeat");
  writeTinyDataset(dir.path(), 2);
  auto a = runBenchmark(dir.path(), options());
  auto b = runBenchmark(dir.path(), options());
  ASSERT_TRUE(a.ok() && b.ok());
  expectSameOutcomes(a->runs, b->runs);
}

TEST(BenchRun, ShardsMergedEqualASingleRun) {
  TempDir dir("bench_shard");
  writeTinyDataset(dir.path(), 7);
  auto single = runBenchmark(dir.path(), options());
  ASSERT_TRUE(single.ok()) << single.error().message;

  std::vector<BenchResults> parts;
  std::set<std::size_t> covered;
  for (std::size_t i = 0; i < 3; ++i) {
    BenchOptions o = options();
    o.shard = {i, 3};
    auto part = runBenchmark(dir.path(), o);
    ASSERT_TRUE(part.ok()) << part.error().message;
    for (const RunRecord& x : part->runs) {
      EXPECT_EQ(x.problemIndex % 3, i) << "shard " << i << " ran problem " << x.problemIndex;
      covered.insert(x.problemIndex);
    }
    parts.push_back(std::move(part.value()));
  }
  EXPECT_EQ(covered.size(), 7u);
  // The comparison means something only if the problems are solved and GEGRH reroutes.
  std::size_t solved = 0;
  std::uint64_t reroutes = 0;
  for (const RunRecord& x : single->runs) {
    solved += x.solved;
    reroutes += x.reroutes;
  }
  EXPECT_GE(solved, single->runs.size() / 2);
  EXPECT_GT(reroutes, 0u);
  // Given in any order: the merge sorts the runs the way a single run does.
  std::swap(parts[0], parts[2]);
  auto merged = mergeResults(parts);
  ASSERT_TRUE(merged.ok()) << merged.error().message;
  EXPECT_EQ(merged->settings, single->settings);
  EXPECT_EQ(merged->datasetProblems, 7u);
  expectSameOutcomes(merged->runs, single->runs);
  ASSERT_EQ(merged->sources.size(), 3u);
  EXPECT_EQ(merged->sources[0].shard, (Shard{0, 3}));
  EXPECT_EQ(merged->sources[2].shard, (Shard{2, 3}));

  // The table from the merge equals the single run's except for the timings.
  const auto a = summarizeRuns(merged->runs, merged->settings);
  const auto b = summarizeRuns(single->runs, single->settings);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].runs, b[i].runs);
    EXPECT_EQ(a[i].solved, b[i].solved);
    EXPECT_EQ(a[i].pathDuration.mean, b[i].pathDuration.mean);
    EXPECT_EQ(a[i].pathDuration.ci95, b[i].pathDuration.ci95);
    EXPECT_EQ(a[i].expansions.mean, b[i].expansions.mean);
    EXPECT_EQ(a[i].reroutes.mean, b[i].reroutes.mean);
  }
  // And so do the CSV rows, once the timing columns are blanked.
  auto blankTimes = [](BenchResults r) {
    for (RunRecord& x : r.runs) x.planningTime = x.timeToFirstSolution = 0;
    r.sources.clear();
    return benchCsv(r);
  };
  EXPECT_EQ(blankTimes(*merged), blankTimes(*single));
}

TEST(BenchRun, ParallelJobsGiveTheSameOutcomesAndAreMarkedNotComparable) {
  TempDir dir("bench_jobs");
  writeTinyDataset(dir.path(), 5);
  auto single = runBenchmark(dir.path(), options());
  BenchOptions o = options();
  o.jobs = 3;
  auto parallel = runBenchmark(dir.path(), o);
  ASSERT_TRUE(single.ok() && parallel.ok());
  expectSameOutcomes(parallel->runs, single->runs);
  EXPECT_FALSE(parallel->timingComparable());
  EXPECT_NE(benchMarkdown(*parallel).find("Timings are not for comparison"), std::string::npos);
  EXPECT_NE(benchCsv(*parallel).find("# timings comparable: NO"), std::string::npos);
}

TEST(BenchRun, ProgressReportsEveryRun) {
  TempDir dir("bench_progress");
  writeTinyDataset(dir.path(), 2);
  std::vector<BenchProgress> seen;
  auto r = runBenchmark(dir.path(), options({Mode::SH, Mode::VEH}, {2}),
                        [&](const BenchProgress& p) { seen.push_back(p); });
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(seen.size(), 4u);
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(seen[i].runsDone, i + 1);
    EXPECT_EQ(seen[i].runsTotal, 4u);
    EXPECT_EQ(seen[i].problemsTotal, 2u);
    EXPECT_EQ(seen[i].problemFinished, i % 2 == 1);
  }
  EXPECT_EQ(seen[0].problem, "p000.json");
  EXPECT_EQ(seen[3].problemOrdinal, 2u);
  EXPECT_EQ(seen[3].problemsDone, 2u);
}

// ---- bad input: the broken problem is marked failed, the others are planned.

std::vector<RunRecord> runsOf(const BenchResults& r, std::size_t problem) {
  std::vector<RunRecord> out;
  for (const RunRecord& x : r.runs) {
    if (x.problemIndex == problem) out.push_back(x);
  }
  return out;
}

void expectOthersPlanned(const BenchResults& r, std::size_t broken) {
  for (const RunRecord& x : r.runs) {
    if (x.problemIndex != broken) {
      EXPECT_NE(x.status, "error") << x.problem << ": " << x.error;
    }
  }
}

TEST(BenchBadInput, MissingMapNamesTheFileAndTheRestGoesOn) {
  TempDir dir("bench_missing_map");
  writeTinyDataset(dir.path(), 3);
  fs::remove(dir.path() / "maps" / "p001_h1.png");
  auto r = runBenchmark(dir.path(), options());
  ASSERT_TRUE(r.ok()) << r.error().message;
  const auto broken = runsOf(*r, 1);
  ASSERT_EQ(broken.size(), 5u);  // still one record per mode and count
  for (const RunRecord& x : broken) {
    EXPECT_EQ(x.status, "error");
    EXPECT_FALSE(x.solved);
    EXPECT_NE(x.error.find("p001_h1.png"), std::string::npos) << x.error;
  }
  expectOthersPlanned(*r, 1);
  // Counted in the table: 3 runs per group, one an error.
  for (const GroupSummary& g : summarizeRuns(r->runs, r->settings)) {
    EXPECT_EQ(g.runs, 3u);
    EXPECT_EQ(g.errors, 1u);
    EXPECT_LE(g.solved, 2u);
    EXPECT_EQ(g.planningTime.n, 2u);
  }
  EXPECT_NE(benchMarkdown(*r).find("p001_h1.png"), std::string::npos);
}

TEST(BenchBadInput, WrongProblemVersionNamesTheFile) {
  TempDir dir("bench_version");
  writeTinyDataset(dir.path(), 3);
  const fs::path file = dir.path() / "p002.json";
  std::string text = testing::readAll(file);
  const auto at = text.find("\"version\": 1");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 12, "\"version\": 99");
  testing::writeAll(file, text);
  auto r = runBenchmark(dir.path(), options());
  ASSERT_TRUE(r.ok());
  for (const RunRecord& x : runsOf(*r, 2)) {
    EXPECT_EQ(x.status, "error");
    EXPECT_NE(x.error.find("p002.json"), std::string::npos) << x.error;
    EXPECT_NE(x.error.find("version"), std::string::npos) << x.error;
  }
  expectOthersPlanned(*r, 2);
}

TEST(BenchBadInput, MissingProblemFileAndTooFewMaps) {
  TempDir dir("bench_missing_problem");
  writeTinyDataset(dir.path(), 2, 2);  // two maps per problem
  fs::remove(dir.path() / "p000.json");
  auto r = runBenchmark(dir.path(), options());
  ASSERT_TRUE(r.ok());
  for (const RunRecord& x : runsOf(*r, 0)) {
    EXPECT_EQ(x.status, "error");
    EXPECT_NE(x.error.find("p000.json"), std::string::npos) << x.error;
  }
  // Problem 1 has 2 maps: the 3-hypothesis runs fail with a reason, the rest plan.
  for (const RunRecord& x : runsOf(*r, 1)) {
    if (x.hypotheses == 3) {
      EXPECT_EQ(x.status, "error");
      EXPECT_NE(x.error.find("2 map(s), 3 hypotheses requested"), std::string::npos) << x.error;
    } else {
      EXPECT_NE(x.status, "error") << x.error;
    }
  }
}

TEST(BenchBadInput, UnreadableIndexFailsTheWholeRun) {
  TempDir dir("bench_no_index");
  auto r = runBenchmark(dir.path(), options());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("index.json"), std::string::npos);
}

TEST(BenchSettingsParse, ModesHypothesesAndShards) {
  auto m = parseModeList("SH, veh,gegrh");
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(*m, (std::vector<Mode>{Mode::SH, Mode::VEH, Mode::GEGRH}));
  EXPECT_FALSE(parseModeList("sh,vhe").ok());
  EXPECT_NE(parseModeList("sh,vhe").error().message.find("vhe"), std::string::npos);
  EXPECT_FALSE(parseModeList("sh,sh").ok());
  EXPECT_FALSE(parseModeList("").ok());
  auto h = parseHypothesisList("3,2");
  ASSERT_TRUE(h.ok());
  EXPECT_EQ(*h, (std::vector<int>{2, 3}));
  EXPECT_FALSE(parseHypothesisList("0").ok());
  EXPECT_FALSE(parseHypothesisList("9").ok());
  EXPECT_FALSE(parseHypothesisList("2,x").ok());
  EXPECT_EQ(parseShard("1/4").value(), (Shard{1, 4}));
  EXPECT_FALSE(parseShard("4/4").ok());
  EXPECT_FALSE(parseShard("1").ok());
  EXPECT_FALSE(parseShard("-1/2").ok());
  EXPECT_FALSE(parseShard("1/0").ok());
}

TEST(BenchMerge, RefusesIncompleteDuplicateOrMismatchedShards) {
  TempDir dir("bench_merge_bad");
  writeTinyDataset(dir.path(), 4);
  std::vector<BenchResults> parts;
  for (std::size_t i = 0; i < 2; ++i) {
    BenchOptions o = options({Mode::SH, Mode::VEH}, {2});
    o.shard = {i, 2};
    parts.push_back(runBenchmark(dir.path(), o).value());
  }
  ASSERT_TRUE(mergeResults(parts).ok());

  auto missing = mergeResults({parts[0]});
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("shard missing"), std::string::npos)
      << missing.error().message;

  auto twice = mergeResults({parts[0], parts[1], parts[1]});
  ASSERT_FALSE(twice.ok());
  EXPECT_NE(twice.error().message.find("already"), std::string::npos) << twice.error().message;

  BenchResults other = parts[1];
  other.settings.timeLimit = 2.0;
  auto mismatch = mergeResults({parts[0], other});
  ASSERT_FALSE(mismatch.ok());
  EXPECT_NE(mismatch.error().message.find("time limit"), std::string::npos);

  BenchResults otherData = parts[1];
  otherData.datasetName = "field221";
  EXPECT_FALSE(mergeResults({parts[0], otherData}).ok());
  EXPECT_FALSE(mergeResults({}).ok());
}

}  // namespace
}  // namespace hyposcope
