// hyposcope bench DATASET: every problem in every mode and hypothesis count, the paper's table,
// CSV, JSON and box plots; hyposcope bench merge: combine the outputs of --shard runs.
#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "args.hpp"
#include "commands.hpp"
#include "hyposcope/bench/benchmark.hpp"

namespace hyposcope::cli {

namespace {

constexpr const char* kHelp = R"(Usage: hyposcope bench DATASET [options]
       hyposcope bench merge DIR... --out DIR
       hyposcope bench --drives SCENARIO[,SCENARIO...] [options]   (closed-loop drives; --drives --help)

Plans every problem of DATASET (a folder with index.json) in every mode and hypothesis count and
writes, into the output folder: summary.md (the paper's table: mean and 95% confidence interval of
planning time and path duration, success rate, time-limit hits, errors, expansions, reroutes),
results.csv (one row per problem, mode and hypothesis count), results.json (everything, versioned;
see docs/benchmark.md) and box plots box_path_duration.svg and box_planning_time.svg. The table
is also printed on stdout; progress goes to stderr.

SH plans on the newest map alone, so it runs once per problem (as "1 map"), not once per
hypothesis count. A problem that cannot be read (missing map, wrong file version, ...) is reported
with the file named, its runs are recorded as failed ("error") and the benchmark goes on.

Options:
  --modes LIST        modes to run, comma-separated (default sh,veh,peh,geh,gegrh)
  --hypotheses LIST   map counts for the multi-hypothesis modes (default 2,3)
  --time-limit S      wall-clock deadline per run in seconds (default 1.0; 0 = none)
  --epsilon E         initial ARA* heuristic inflation (default 2.0)
  --out DIR           output folder (default out/bench-<dataset name>)
  --jobs N            plan N problems in parallel (default 1). For throughput only: runs that
                      share the CPU do not give comparable timings, and the outputs say so
  --shard I/N         run only the problems whose index in index.json is I modulo N
                      (0 <= I < N); combine the N output folders with 'bench merge'
  --resume            continue an unfinished benchmark from the output folder's
                      runs.partial.jsonl: runs recorded there are not planned again. Refused
                      (exit 1, saying what differs) when the dataset (name, folder, problem
                      count, file contents), the settings, the shard or the build differ. An
                      incomplete last line (killed while writing it) is dropped with a note.
                      Without that file the benchmark starts from the beginning
  --max-runs N        plan at most N runs, then stop with exit status 4; the runs so far stay in
                      runs.partial.jsonl for --resume (a long benchmark in time slots)
  --help              this text

While it runs, every finished run is appended to DIR/runs.partial.jsonl and flushed, so a
benchmark that is killed keeps what it did; the file is removed once the five outputs are
written. A new benchmark (without --resume) refuses to start over such a file.

bench merge DIR... --out DIR
  Reads DIR/results.json of each shard, checks that they were run with the same dataset and
  settings and that together they hold every problem exactly once, and writes the five outputs
  for the whole dataset into --out.

Exit status: 0 done; 3 done, but some problems could not be read (their runs are "error");
4 stopped by --max-runs before the end (continue with --resume); 1 the dataset index or an
output could not be read or written, or a resume was refused; 2 bad usage.
)";

std::string shellQuote(const std::string& s) {
  if (!s.empty() && s.find_first_not_of(
                        "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_./,=:") ==
                        std::string::npos) {
    return s;
  }
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string clock(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--";
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  }
  return buf;
}

// Draws the progress bar on stderr: redrawn in place on a terminal, one line per finished
// problem otherwise (batch logs).
class ProgressBar {
 public:
  ProgressBar() : tty_(::isatty(STDERR_FILENO) != 0) {}

  void operator()(const BenchProgress& p) {
    if (!p.note.empty()) {
      clear();
      std::cerr << "hyposcope bench: " << p.note << "\n";
      return;
    }
    if (!p.loadError.empty()) {
      clear();
      std::cerr << "hyposcope bench: " << p.loadError
                << "\n  (its runs are recorded as failed; continuing)\n";
      return;
    }
    // From this session's pace: runs taken from the journal (--resume) took no time here.
    const std::size_t planned = p.runsDone - p.runsRecorded;
    const double eta = planned > 0 ? p.elapsed * static_cast<double>(p.runsTotal - p.runsDone) /
                                         static_cast<double>(planned)
                                   : NAN;
    constexpr int kWidth = 24;
    const int filled = p.runsTotal ? static_cast<int>(kWidth * p.runsDone / p.runsTotal) : kWidth;
    std::string line = "[" + std::string(static_cast<std::size_t>(filled), '#') +
                       std::string(static_cast<std::size_t>(kWidth - filled), '-') + "] " +
                       std::to_string(p.runsDone) + "/" + std::to_string(p.runsTotal) +
                       " runs  problem " + std::to_string(p.problemOrdinal) + "/" +
                       std::to_string(p.problemsTotal) + " " + p.problem + "  " +
                       (tty_ ? std::string(modeName(p.mode)) + " " + std::to_string(p.hypotheses) +
                                   (p.hypotheses == 1 ? " map" : " maps")
                             : std::string("done")) +
                       "  " + clock(p.elapsed) + " elapsed  ETA " + clock(eta);
    if (tty_) {
      if (line.size() < lastWidth_) line += std::string(lastWidth_ - line.size(), ' ');
      lastWidth_ = line.size();
      std::cerr << "\r" << line << std::flush;
    } else if (p.problemFinished) {
      std::cerr << line << "\n";
    }
  }

  void finish() { clear(); }

 private:
  void clear() {
    if (tty_ && lastWidth_ > 0)
      std::cerr << "\r" << std::string(lastWidth_, ' ') << "\r" << std::flush;
    lastWidth_ = 0;
  }
  bool tty_;
  std::size_t lastWidth_ = 0;
};

std::string safeName(std::string s) {
  for (char& c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  }
  return s.empty() ? "dataset" : s;
}

int writeAndReport(const BenchResults& results, const std::string& outDir, const char* cmd) {
  if (auto w = writeBenchOutputs(results, outDir); !w.ok()) {
    std::cerr << "hyposcope " << cmd << ": " << w.error().message << "\n";
    return 1;
  }
  std::cout << benchMarkdown(results);
  std::size_t errors = 0;
  for (const RunRecord& r : results.runs) errors += r.status == "error" ? 1 : 0;
  std::cerr << "hyposcope " << cmd << ": " << results.runs.size() << " runs written to " << outDir
            << "/ (" << kBenchMarkdownFile << ", " << kBenchCsvFile << ", " << kBenchJsonFile
            << ", " << kBenchPathDurationSvg << ", " << kBenchPlanningTimeSvg << ")\n";
  if (!results.timingComparable()) {
    std::cerr << "hyposcope " << cmd
              << ": timings are NOT for comparison (problems planned in parallel "
                 "or shards from different machines)\n";
  }
  if (errors > 0) {
    std::cerr << "hyposcope " << cmd << ": " << errors
              << " run(s) could not start (status \"error\"; see " << kBenchMarkdownFile << ")\n";
    return 3;
  }
  return 0;
}

int runMerge(const Argv& argv) {
  Args args(argv, {"out"}, {});
  if (args.help()) {
    std::cout << kHelp;
    return 0;
  }
  if (!args.ok()) return usageError("bench merge", args.error());
  const auto out = args.get("out");
  if (!out) return usageError("bench merge", "--out DIR is required");
  if (args.positional().empty())
    return usageError("bench merge", "expected at least one shard folder");
  std::vector<BenchResults> parts;
  for (const std::string& dir : args.positional()) {
    std::error_code ec;
    const std::filesystem::path file = std::filesystem::is_directory(dir, ec)
                                           ? std::filesystem::path(dir) / kBenchJsonFile
                                           : std::filesystem::path(dir);
    auto r = readBenchJson(file);
    if (!r.ok()) {
      std::cerr << "hyposcope bench merge: " << r.error().message << "\n";
      return 1;
    }
    parts.push_back(std::move(r.value()));
  }
  auto merged = mergeResults(parts);
  if (!merged.ok()) {
    std::cerr << "hyposcope bench " << merged.error().message << "\n";
    return 1;
  }
  return writeAndReport(*merged, *out, "bench merge");
}

}  // namespace

int runBench(const Argv& argv) {
  if (!argv.empty() && argv[0] == "merge") return runMerge(Argv(argv.begin() + 1, argv.end()));
  for (const std::string& a : argv) {
    if (a == "--drives" || a.rfind("--drives=", 0) == 0) return runBenchDrives(argv);
  }
  Args args(argv,
            {"modes", "hypotheses", "time-limit", "epsilon", "out", "jobs", "shard", "max-runs"},
            {"resume"});
  if (args.help()) {
    std::cout << kHelp;
    return 0;
  }
  if (!args.ok()) return usageError("bench", args.error());
  if (args.positional().size() != 1)
    return usageError("bench", "expected exactly one DATASET folder");

  BenchOptions options;
  if (auto m = args.get("modes")) {
    auto modes = parseModeList(*m);
    if (!modes.ok()) return usageError("bench", modes.error().message);
    options.settings.modes = *modes;
  }
  if (auto h = args.get("hypotheses")) {
    auto hyps = parseHypothesisList(*h);
    if (!hyps.ok()) return usageError("bench", hyps.error().message);
    options.settings.hypotheses = *hyps;
  }
  const auto timeLimit = args.number("time-limit");
  const auto epsilon = args.number("epsilon");
  const auto jobs = args.integer("jobs");
  const auto maxRuns = args.integer("max-runs");
  if (!args.ok()) return usageError("bench", args.error());
  if (maxRuns) {
    if (*maxRuns < 1) return usageError("bench", "--max-runs must be >= 1");
    options.maxRuns = static_cast<std::size_t>(*maxRuns);
  }
  options.resume = args.has("resume");
  if (timeLimit) {
    if (*timeLimit < 0 || *timeLimit > 3600)
      return usageError("bench", "--time-limit must be in [0, 3600] s");
    options.settings.timeLimit = *timeLimit;
  }
  if (epsilon) {
    if (*epsilon < 1.0 || *epsilon > 100.0)
      return usageError("bench", "--epsilon must be in [1, 100]");
    options.settings.epsilon = *epsilon;
  }
  if (jobs) {
    if (*jobs < 1 || *jobs > 256) return usageError("bench", "--jobs must be between 1 and 256");
    options.jobs = static_cast<int>(*jobs);
  }
  if (auto s = args.get("shard")) {
    auto shard = parseShard(*s);
    if (!shard.ok()) return usageError("bench", shard.error().message);
    options.shard = *shard;
  }
  options.command = "hyposcope bench";
  for (const std::string& a : argv) options.command += " " + shellQuote(a);

  const std::string dataset = args.positional()[0];
  // The output folder holds the journal, so it is known before the first run.
  std::string out;
  if (auto o = args.get("out")) {
    out = *o;
  } else {
    auto index = readDatasetIndex(dataset);
    if (!index.ok()) {
      std::cerr << "hyposcope bench: " << index.error().message << "\n";
      return 1;
    }
    out = "out/bench-" + safeName(index->name);
    if (options.shard.count > 1) {
      out += "-shard" + std::to_string(options.shard.index) + "of" +
             std::to_string(options.shard.count);
    }
  }
  options.journal = std::filesystem::path(out) / kBenchJournalFile;
  if (options.jobs > 1) {
    std::cerr << "hyposcope bench: --jobs " << options.jobs
              << ": problems share the CPU, so these timings are not for comparison\n";
  }
  ProgressBar bar;
  auto results = runBenchmark(dataset, options, [&](const BenchProgress& p) { bar(p); });
  bar.finish();
  if (!results.ok()) {
    std::cerr << "hyposcope bench: " << results.error().message << "\n";
    return 1;
  }
  if (results->runsLeft > 0) {
    std::cerr << "hyposcope bench: stopped after --max-runs " << options.maxRuns << ": "
              << results->runs.size() << " runs recorded in " << options.journal.string() << ", "
              << results->runsLeft << " left; continue with --resume (no outputs written yet)\n";
    return 4;
  }
  const int code = writeAndReport(*results, out, "bench");
  if (code == 0 || code == 3) {
    // Everything is in the outputs now; a journal left behind would block the next run.
    std::error_code ec;
    std::filesystem::remove(options.journal, ec);
  }
  return code;
}

}  // namespace hyposcope::cli
