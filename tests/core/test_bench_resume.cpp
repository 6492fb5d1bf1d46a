// Resuming a benchmark from its journal: a run stopped after some runs and resumed gives the
// runs of one uninterrupted run; recorded runs are not planned again; an incomplete last line
// is dropped with a note; other settings, another dataset or shard, a damaged journal, or a
// new run over an unfinished one are refused with messages that say why. Problems are planned
// without a deadline, so every field but the timings is deterministic.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "bench/journal.hpp"
#include "bench_fixtures.hpp"
#include "hyposcope/bench/benchmark.hpp"

namespace hyposcope {
namespace {

namespace fs = std::filesystem;
using testing::readAll;
using testing::TempDir;
using testing::writeAll;
using testing::writeTinyDataset;

BenchOptions options(const fs::path& out) {
  BenchOptions o;
  o.settings.modes = {Mode::SH, Mode::VEH, Mode::GEGRH};
  o.settings.hypotheses = {2, 3};
  o.settings.timeLimit = 0.0;  // no deadline: outcomes do not depend on the machine's speed
  o.command = "test";
  o.journal = out / kBenchJournalFile;
  return o;
}

// Records what the callback saw: planned runs and notes.
struct Seen {
  std::size_t planned = 0;
  std::vector<std::string> notes;
  BenchProgressFn fn() {
    return [this](const BenchProgress& p) {
      if (!p.note.empty()) notes.push_back(p.note);
      if (p.record) ++planned;
    };
  }
  [[nodiscard]] bool noted(const std::string& text) const {
    for (const auto& n : notes) {
      if (n.find(text) != std::string::npos) return true;
    }
    return false;
  }
};

void expectSameRuns(const BenchResults& a, const BenchResults& b) {
  ASSERT_EQ(a.runs.size(), b.runs.size());
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    EXPECT_TRUE(sameOutcome(a.runs[i], b.runs[i]))
        << "run " << i << ": " << a.runs[i].problem << " " << modeName(a.runs[i].mode) << " "
        << a.runs[i].hypotheses << " vs " << b.runs[i].problem << " " << modeName(b.runs[i].mode)
        << " " << b.runs[i].hypotheses;
  }
  // The table and the CSV rows agree once the timing columns are blanked.
  auto blankTimes = [](BenchResults r) {
    for (RunRecord& x : r.runs) x.planningTime = x.timeToFirstSolution = 0;
    r.sources.clear();
    return benchCsv(r);
  };
  EXPECT_EQ(blankTimes(a), blankTimes(b));
}

std::size_t lineCount(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

class BenchResume : public ::testing::Test {
 protected:
  void SetUp() override { writeTinyDataset(data(), 4); }
  fs::path data() const { return dir_.path() / "tiny"; }
  fs::path out(const std::string& name) const { return dir_.path() / name; }
  // The uninterrupted run, for comparison (its journal is left in "single").
  BenchResults single() {
    auto r = runBenchmark(data(), options(out("single")));
    EXPECT_TRUE(r.ok()) << r.error().message;
    return r.ok() ? std::move(r.value()) : BenchResults{};
  }

 private:
  TempDir dir_{"bench_resume"};
};

TEST_F(BenchResume, StoppedThenResumedEqualsOneRun) {
  const BenchResults all = single();
  ASSERT_EQ(all.runs.size(), 4u * 5);
  EXPECT_EQ(all.runsLeft, 0u);
  // The comparison means something only if the problems are solved and GEGRH reroutes.
  std::size_t solved = 0;
  std::uint64_t reroutes = 0;
  for (const RunRecord& x : all.runs) {
    solved += x.solved;
    reroutes += x.reroutes;
  }
  EXPECT_GE(solved, all.runs.size() / 2);
  EXPECT_GT(reroutes, 0u);

  BenchOptions o = options(out("resumed"));
  o.maxRuns = 7;  // stops inside problem 1 (5 runs per problem)
  Seen first;
  auto part = runBenchmark(data(), o, first.fn());
  ASSERT_TRUE(part.ok()) << part.error().message;
  EXPECT_EQ(first.planned, 7u);
  EXPECT_EQ(part->runs.size(), 7u);
  EXPECT_EQ(part->runsLeft, 13u);
  // Header, session and one flushed line per run, already on disk.
  EXPECT_EQ(lineCount(readAll(o.journal)), 2u + 7u);

  o.maxRuns = 0;
  o.resume = true;
  Seen second;
  // The dataset folder spelt another way is the same dataset.
  auto rest = runBenchmark(data().string() + "/./", o, second.fn());
  ASSERT_TRUE(rest.ok()) << rest.error().message;
  EXPECT_EQ(second.planned, 13u) << "the 7 recorded runs are not planned again";
  EXPECT_TRUE(second.noted("7 of 20 runs recorded")) << ::testing::PrintToString(second.notes);
  EXPECT_EQ(rest->runsLeft, 0u);
  expectSameRuns(*rest, all);
  // Both sessions are named where the runs came from.
  ASSERT_EQ(rest->sources.size(), 2u);
  EXPECT_EQ(rest->sources[0].command, "test");
  EXPECT_TRUE(rest->timingComparable());

  // Resuming a journal that holds every run plans nothing and gives the same runs again.
  Seen third;
  auto again = runBenchmark(data(), o, third.fn());
  ASSERT_TRUE(again.ok()) << again.error().message;
  EXPECT_EQ(third.planned, 0u);
  expectSameRuns(*again, all);
  EXPECT_EQ(again->sources.size(), 2u) << "a session that planned nothing is not a source";
}

TEST_F(BenchResume, ParallelJobsStopAndResumeToo) {
  const BenchResults all = single();
  BenchOptions o = options(out("jobs"));
  o.jobs = 2;
  o.maxRuns = 9;
  auto part = runBenchmark(data(), o);
  ASSERT_TRUE(part.ok()) << part.error().message;
  EXPECT_EQ(part->runs.size(), 9u);
  o.maxRuns = 0;
  o.resume = true;
  auto rest = runBenchmark(data(), o);
  ASSERT_TRUE(rest.ok()) << rest.error().message;
  expectSameRuns(*rest, all);
  EXPECT_FALSE(rest->timingComparable());
}

TEST_F(BenchResume, IncompleteLastLineIsDroppedWithANote) {
  const BenchResults all = single();
  BenchOptions o = options(out("cut"));
  o.maxRuns = 6;
  ASSERT_TRUE(runBenchmark(data(), o).ok());
  // As if killed while writing the sixth run: its line lost its end and its newline.
  std::string text = readAll(o.journal);
  ASSERT_EQ(text.back(), '\n');
  const std::size_t lastStart = text.rfind('\n', text.size() - 2) + 1;
  text.resize(lastStart + (text.size() - lastStart) / 2);
  writeAll(o.journal, text);

  o.maxRuns = 0;
  o.resume = true;
  Seen seen;
  auto rest = runBenchmark(data(), o, seen.fn());
  ASSERT_TRUE(rest.ok()) << rest.error().message;
  EXPECT_TRUE(seen.noted("line 8 is incomplete")) << ::testing::PrintToString(seen.notes);
  EXPECT_EQ(seen.planned, 15u) << "the cut run is planned again";
  expectSameRuns(*rest, all);
  // The journal was cut back before appending: it reads as whole lines again.
  auto journal = bench::readJournal(o.journal);
  ASSERT_TRUE(journal.ok()) << journal.error().message;
  ASSERT_TRUE(journal->has_value());
  EXPECT_EQ((*journal)->runs.size(), 20u);
  EXPECT_EQ((*journal)->incompleteLine, 0u);
  EXPECT_EQ((*journal)->sessions.size(), 2u);
}

TEST_F(BenchResume, KilledBeforeTheHeaderWasOutStartsOver) {
  const BenchResults all = single();
  BenchOptions o = options(out("empty"));
  fs::create_directories(out("empty"));
  writeAll(o.journal, "{\"format\": \"hyposcope-bench-par");
  o.resume = true;
  Seen seen;
  auto r = runBenchmark(data(), o, seen.fn());
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_TRUE(seen.noted("starting from the beginning"));
  EXPECT_EQ(seen.planned, 20u);
  expectSameRuns(*r, all);

  // --resume without any journal: a note, and the whole benchmark.
  BenchOptions fresh = options(out("none"));
  fresh.resume = true;
  Seen none;
  auto n = runBenchmark(data(), fresh, none.fn());
  ASSERT_TRUE(n.ok()) << n.error().message;
  EXPECT_TRUE(none.noted("nothing to resume"));
  EXPECT_EQ(none.planned, 20u);
}

TEST_F(BenchResume, MismatchesAreRefusedSayingWhatDiffers) {
  BenchOptions o = options(out("m"));
  o.maxRuns = 3;
  ASSERT_TRUE(runBenchmark(data(), o).ok());
  const std::string journal = readAll(o.journal);
  o.maxRuns = 0;

  // A new benchmark over an unfinished one would lose its runs.
  {
    auto r = runBenchmark(data(), o);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("--resume"), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find(kBenchJournalFile), std::string::npos);
  }
  o.resume = true;
  auto refused = [&](BenchOptions changed, const fs::path& dataset, const std::string& what) {
    auto r = runBenchmark(dataset, changed);
    ASSERT_FALSE(r.ok()) << what;
    EXPECT_NE(r.error().message.find(what), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find("cannot resume"), std::string::npos) << r.error().message;
    EXPECT_EQ(readAll(o.journal), journal) << "a refused resume leaves the journal alone";
  };
  BenchOptions other = o;
  other.settings.timeLimit = 0.5;
  refused(other, data(), "time limit 0.5 s");
  other = o;
  other.settings.modes = {Mode::SH, Mode::VEH};
  refused(other, data(), "asks for modes sh,veh, hypotheses");
  other = o;
  other.settings.hypotheses = {3};
  refused(other, data(), "hypotheses 3,");
  other = o;
  other.settings.epsilon = 3.0;
  refused(other, data(), "epsilon 3");
  other = o;
  other.shard = {1, 2};
  refused(other, data(), "shard 0/1");
  // Another dataset of the same name and size.
  const fs::path twin = out("twin");
  writeTinyDataset(twin, 4, 3, 99);
  refused(o, twin, "problems in " + fs::absolute(twin).generic_string());
  // The same dataset, changed since: one map file rewritten.
  std::string yaml = readAll(data() / "maps" / "p002_h1.yaml");
  writeAll(data() / "maps" / "p002_h1.yaml", yaml + "# edited\n");
  refused(o, data(), "have changed since");
  writeAll(data() / "maps" / "p002_h1.yaml", yaml);

  // A damaged line that is not the last: refused, naming the file and line.
  std::string text = journal;
  const std::size_t third = text.find('\n', text.find('\n') + 1) + 1;  // the first run's line
  text.insert(third + 5, "#");
  writeAll(o.journal, text);
  auto damaged = runBenchmark(data(), o);
  ASSERT_FALSE(damaged.ok());
  EXPECT_NE(damaged.error().message.find("line 3"), std::string::npos) << damaged.error().message;
  EXPECT_NE(damaged.error().message.find(kBenchJournalFile), std::string::npos);
  // Another journal version.
  text = journal;
  text.replace(text.find("\"version\":1"), 11, "\"version\":9");
  writeAll(o.journal, text);
  auto version = runBenchmark(data(), o);
  ASSERT_FALSE(version.ok());
  EXPECT_EQ(version.error().kind, ErrorKind::Version) << version.error().message;

  // Put back, the journal resumes.
  writeAll(o.journal, journal);
  auto ok = runBenchmark(data(), o);
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  EXPECT_EQ(ok->runs.size(), 20u);
}

TEST(BenchJournal, BuildMismatchAndForeignRunsAreNamed) {
  bench::JournalContents j;
  j.header.datasetName = "tiny";
  j.header.datasetPath = "/d";
  j.header.datasetProblems = 2;
  j.header.fingerprint = "fnv1a64:0000000000000001";
  j.header.settings.modes = {Mode::SH};
  RunEnvironment built;
  built.version = "0.1.0";
  built.gitRev = "abc";
  built.buildType = "Release";
  built.compiler = "gcc";
  j.sessions.push_back(built);
  RunRecord r;
  r.problemIndex = 1;
  r.problem = "p001.json";
  j.runs.push_back(r);
  const std::vector<std::string> ids = {"p000.json", "p001.json"};
  EXPECT_EQ(bench::journalMismatch(j, j.header, built, ids), "");
  RunEnvironment other = built;
  other.gitRev = "def";
  EXPECT_NE(bench::journalMismatch(j, j.header, other, ids).find("build 0.1.0 abc Release"),
            std::string::npos);
  EXPECT_NE(bench::journalMismatch(j, j.header, built, {"p000.json", "q.json"}).find("p001.json"),
            std::string::npos);
  bench::JournalHeader sharded = j.header;
  sharded.shard = {0, 2};
  j.header.shard = {0, 2};
  EXPECT_NE(bench::journalMismatch(j, sharded, built, ids).find("not in shard 0/2"),
            std::string::npos);
}

}  // namespace
}  // namespace hyposcope
