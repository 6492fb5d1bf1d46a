// The benchmark behind `hyposcope bench`: every problem of a dataset in every mode and hypothesis
// count, one record per run, the summary table of the paper (mean and 95% confidence interval of
// planning time and path duration, success rate, time-limit hits, expansions, reroutes), and the
// outputs: Markdown, CSV, versioned JSON (read back by `bench merge`) and SVG box plots.
// docs/benchmark.md describes every column and the JSON schema.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hyposcope/bench/bench_stats.hpp"
#include "hyposcope/problem/params.hpp"
#include "hyposcope/problem/problem.hpp"
#include "hyposcope/base/result.hpp"

namespace hyposcope {

inline constexpr const char* kBenchFormat = "hyposcope-bench";
inline constexpr int kBenchFormatVersion = 1;

// "I/N": run the problems whose index in index.json is I modulo N (0 <= I < N).
struct Shard {
  std::size_t index = 0;
  std::size_t count = 1;
  bool operator==(const Shard&) const = default;
};
[[nodiscard]] Result<Shard> parseShard(const std::string& text);

// What is run. These must agree between shards for `bench merge` to combine them.
struct BenchSettings {
  std::vector<Mode> modes{Mode::SH, Mode::VEH, Mode::PEH, Mode::GEH, Mode::GEGRH};
  std::vector<int> hypotheses{2, 3};  // maps per problem for the multi-hypothesis modes
  double timeLimit = 1.0;             // s per run; 0 = no deadline
  double epsilon = 2.0;               // initial ARA* heuristic inflation
  bool operator==(const BenchSettings&) const = default;
};
// Parses "sh,veh,gegrh" (case-insensitive, no duplicates) and "2,3" (1..kMaxHypotheses).
[[nodiscard]] Result<std::vector<Mode>> parseModeList(const std::string& text);
[[nodiscard]] Result<std::vector<int>> parseHypothesisList(const std::string& text);

// The hypothesis counts a mode runs with: SH plans on the newest map alone, so it runs once per
// problem with 1; the other modes run with each of settings.hypotheses.
[[nodiscard]] std::vector<int> hypothesisCountsFor(Mode mode, const BenchSettings& settings);

// One run: a problem in a mode with a number of maps.
struct RunRecord {
  std::size_t problemIndex = 0;  // position in index.json
  std::string problem;           // problem file, relative to the dataset folder
  std::string name;              // the problem's "name" ("" when it could not be read)
  Mode mode = Mode::SH;
  int hypotheses = 1;                 // maps planned with (1 for SH)
  std::string status;                 // solveStatusName(), or "error" when the run could not start
  bool solved = false;                // a solution in the primary map was returned
  bool timeLimitHit = false;          // the deadline passed (with or without a solution)
  double planningTime = 0.0;          // s, wall clock of Planner::solve (0 for "error")
  double timeToFirstSolution = -1.0;  // s, -1 when none
  double pathDuration = 0.0;          // s, duration of the primary trajectory (0 when unsolved)
  double searchCost = 0.0;            // s, the mean-over-hypotheses cost the search optimised
  double epsilon = 0.0;               // epsilon of the returned solution
  std::uint64_t expansions = 0;       // main-search expansions
  std::uint64_t rerouteExpansions = 0;
  std::uint64_t generated = 0;
  std::uint64_t reroutes = 0;
  std::uint64_t failedReroutes = 0;
  std::uint64_t revisions = 0;
  std::uint32_t iterations = 0;  // ARA* iterations
  std::string error;             // why the run failed: load error, too few maps, planner message
  bool operator==(const RunRecord&) const = default;
};
// Everything but the wall-clock fields (planning time, time to first solution): equal for
// repeated runs of a deterministic problem.
[[nodiscard]] bool sameOutcome(const RunRecord& a, const RunRecord& b);

// Record order: problem index, then the mode's position in settings.modes, then hypotheses.
void sortRuns(std::vector<RunRecord>& runs, const BenchSettings& settings);

// Per mode and hypothesis count: the paper's table row and the box-plot data.
struct GroupSummary {
  Mode mode = Mode::SH;
  int hypotheses = 1;
  std::size_t runs = 0;
  std::size_t solved = 0;
  std::size_t errors = 0;  // runs with status "error" (the problem could not be planned)
  std::size_t timeLimitHits = 0;
  SampleSummary planningTime;         // over runs that planned (status != "error")
  SampleSummary pathDuration;         // over solved runs
  SampleSummary expansions;           // over runs that planned
  SampleSummary reroutes;             // over runs that planned
  std::vector<double> planningTimes;  // the samples, in record order (for box plots)
  std::vector<double> pathDurations;
};
// Groups in table order: SH first, then each hypothesis count ascending, modes in settings order.
[[nodiscard]] std::vector<GroupSummary> summarizeRuns(const std::vector<RunRecord>& runs,
                                                      const BenchSettings& settings);

// Where and how a run happened; a merged result keeps one per shard.
struct MachineInfo {
  std::string cpu;             // /proc/cpuinfo "model name"
  unsigned cores = 0;          // logical CPUs ("processor" entries of /proc/cpuinfo)
  std::uint64_t ramBytes = 0;  // /proc/meminfo MemTotal
  std::string hostname;
  bool operator==(const MachineInfo&) const = default;
};
[[nodiscard]] MachineInfo currentMachine();

struct RunEnvironment {
  MachineInfo machine;
  std::string version;
  std::string gitRev;
  std::string buildType;
  std::string compiler;
  std::string date;     // ISO 8601 UTC, when the run started
  std::string command;  // the command line
  Shard shard;
  int jobs = 1;           // problems planned in parallel (> 1: timings are not comparable)
  double wallTime = 0.0;  // s for the whole (sharded) run
  bool operator==(const RunEnvironment&) const = default;
};
// This binary on this machine, now.
[[nodiscard]] RunEnvironment currentEnvironment(std::string command, Shard shard, int jobs);

struct BenchResults {
  std::string datasetName;
  std::string datasetPath;
  std::size_t datasetProblems = 0;  // problems in index.json (all shards)
  BenchSettings settings;
  std::vector<RunEnvironment> sources;  // one per shard that contributed
  std::vector<RunRecord> runs;          // sorted: problem index, settings mode order, hypotheses
  // Runs of the shard not planned because BenchOptions::maxRuns stopped the benchmark (not
  // written to results.json; such results are incomplete and continue from the journal).
  std::size_t runsLeft = 0;
  // Timings are comparable across groups only when every source ran one problem at a time on
  // one kind of machine.
  [[nodiscard]] bool timingComparable() const;
};

// Progress while a benchmark runs; called from worker threads, one call at a time.
struct BenchProgress {
  std::size_t runsDone = 0;      // including runsRecorded
  std::size_t runsTotal = 0;     // of the shard
  std::size_t runsRecorded = 0;  // taken from the journal of an earlier run (--resume)
  std::size_t problemsDone = 0;
  std::size_t problemsTotal = 0;   // in this shard
  std::size_t problemOrdinal = 0;  // 1-based position of this run's problem in the shard
  std::string problem;             // the problem of the run that just finished
  Mode mode = Mode::SH;
  int hypotheses = 1;
  double elapsed = 0.0;          // s since the benchmark started
  bool problemFinished = false;  // this was the problem's last run
  const RunRecord* record = nullptr;
  std::string loadError;  // set when the problem file could not be read
  std::string note;       // set (alone) for a message before the runs: what --resume found
};
using BenchProgressFn = std::function<void(const BenchProgress&)>;

struct BenchOptions {
  BenchSettings settings;
  Shard shard;
  int jobs = 1;
  std::string command;  // recorded in the output
  // The journal (kBenchJournalFile in the output folder): when set, each finished run is
  // appended to it and flushed, so a benchmark that is killed keeps what it did. A journal that
  // already exists is refused unless `resume` is set.
  std::filesystem::path journal;
  // Continue the journal: runs recorded there with the same dataset (name, folder, problem
  // count, content fingerprint), settings, shard and build are kept and not planned again; any
  // mismatch is an error saying what differs. An incomplete last line (killed mid-write) is
  // dropped with a note. Without a journal file the benchmark starts from the beginning.
  bool resume = false;
  // Stop after planning this many runs (0 = no limit); the rest stay for a later resume.
  std::size_t maxRuns = 0;
};

// Runs the shard's problems of the dataset. A problem that cannot be read (missing map, wrong
// version, ...) becomes "error" records naming the file, and the benchmark goes on. Fails when
// the dataset index cannot be read, or the journal cannot be resumed or written.
[[nodiscard]] Result<BenchResults> runBenchmark(const std::filesystem::path& dataset,
                                                const BenchOptions& options,
                                                const BenchProgressFn& progress = {});
// The runs of one problem (already read, or the error reading it) in every mode and count.
[[nodiscard]] std::vector<RunRecord> runProblem(
    const Result<Problem>& problem, std::size_t problemIndex, const std::string& problemId,
    const BenchSettings& settings, const std::function<void(const RunRecord&)>& onRun = {});

// Combines shards: settings and dataset must agree, every problem must appear exactly once.
[[nodiscard]] Result<BenchResults> mergeResults(const std::vector<BenchResults>& parts);

// Outputs. The JSON holds everything (format "hyposcope-bench", version kBenchFormatVersion);
// parseBenchJson accepts exactly what benchJson writes.
[[nodiscard]] std::string benchJson(const BenchResults& results);
[[nodiscard]] Result<BenchResults> parseBenchJson(const std::string& text,
                                                  const std::string& source);
[[nodiscard]] Result<BenchResults> readBenchJson(const std::filesystem::path& file);
[[nodiscard]] std::string benchCsv(const BenchResults& results);
[[nodiscard]] std::string benchMarkdown(const BenchResults& results);
enum class BoxPlotMetric { PathDuration, PlanningTime };
[[nodiscard]] std::string benchBoxPlotSvg(const BenchResults& results, BoxPlotMetric metric);

// The file names inside an output folder.
inline constexpr const char* kBenchJsonFile = "results.json";
inline constexpr const char* kBenchCsvFile = "results.csv";
inline constexpr const char* kBenchMarkdownFile = "summary.md";
inline constexpr const char* kBenchPathDurationSvg = "box_path_duration.svg";
inline constexpr const char* kBenchPlanningTimeSvg = "box_planning_time.svg";
// The journal of a run in progress (JSON Lines, docs/benchmark.md): removed by `hyposcope bench`
// once the five outputs are written.
inline constexpr const char* kBenchJournalFile = "runs.partial.jsonl";
// Writes all five files into dir (created if needed).
[[nodiscard]] Result<void> writeBenchOutputs(const BenchResults& results,
                                             const std::filesystem::path& dir);

}  // namespace hyposcope
