// Running the benchmark: parsing its settings, planning each problem in each mode and hypothesis
// count, and spreading problems over worker threads when asked to.
#include <algorithm>
#include <atomic>
#include <cctype>
#include <charconv>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <tuple>
#include <utility>

#include "bench/journal.hpp"
#include "hyposcope/bench/benchmark.hpp"
#include "hyposcope/search/planner.hpp"

namespace hyposcope {
namespace {

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : text) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (!std::isspace(static_cast<unsigned char>(c))) {
      cur.push_back(c);
    }
  }
  out.push_back(cur);
  return out;
}

std::optional<long long> parseInteger(const std::string& s) {
  long long v = 0;
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, v);
  if (s.empty() || ec != std::errc() || ptr != end) return std::nullopt;
  return v;
}

RunRecord baseRecord(std::size_t problemIndex, const std::string& problemId,
                     const std::string& name, Mode mode, int hyps) {
  RunRecord r;
  r.problemIndex = problemIndex;
  r.problem = problemId;
  r.name = name;
  r.mode = mode;
  r.hypotheses = hyps;
  return r;
}

RunRecord errorRecord(RunRecord r, std::string message) {
  r.status = "error";
  r.error = std::move(message);
  return r;
}

RunRecord planOnce(const Problem& full, RunRecord r, const BenchSettings& settings) {
  if (static_cast<std::size_t>(r.hypotheses) > full.world.size()) {
    std::string message = r.problem + ": has " + std::to_string(full.world.size()) + " map(s), " +
                          std::to_string(r.hypotheses) + " hypotheses requested";
    return errorRecord(std::move(r), std::move(message));
  }
  Problem p = full;
  p.world = full.world.newest(static_cast<std::size_t>(r.hypotheses));
  p.mapPaths.resize(static_cast<std::size_t>(r.hypotheses));
  p.planner.mode = r.mode;
  p.planner.timeLimit = settings.timeLimit;
  p.planner.initialEpsilon = settings.epsilon;
  auto planner = makePlanner(r.mode);
  const SolveResult s = planner->solve(p, StopCondition::after(settings.timeLimit), nullptr);
  r.status = std::string(solveStatusName(s.status));
  r.solved = hasSolution(s.status);
  r.timeLimitHit = s.status == SolveStatus::TimeLimitWithSolution ||
                   s.status == SolveStatus::TimeLimitNoSolution;
  r.planningTime = s.stats.planningTime;
  r.timeToFirstSolution = s.stats.timeToFirstSolution;
  r.pathDuration = r.solved ? s.pathDuration : 0.0;
  r.searchCost = r.solved ? s.searchCost : 0.0;
  r.epsilon = r.solved ? s.epsilon : 0.0;
  r.expansions = s.stats.expansions;
  r.rerouteExpansions = s.stats.rerouteExpansions;
  r.generated = s.stats.generated;
  r.reroutes = s.stats.reroutes;
  r.failedReroutes = s.stats.failedReroutes;
  r.revisions = s.stats.revisions;
  r.iterations = s.stats.iterations;
  if (!r.solved) r.error = s.message;
  return r;
}

std::string relativeId(const std::filesystem::path& file, const std::filesystem::path& root) {
  const auto rel = file.lexically_relative(root);
  if (rel.empty() || rel.native().rfind("..", 0) == 0) return file.generic_string();
  return rel.generic_string();
}

RunRecord runOne(const Result<Problem>& problem, std::size_t problemIndex,
                 const std::string& problemId, Mode mode, int hyps, const BenchSettings& settings) {
  RunRecord r = baseRecord(problemIndex, problemId, problem.ok() ? problem->name : "", mode, hyps);
  if (!problem.ok()) return errorRecord(std::move(r), problem.error().describe());
  // A planner exception is a bug, but one problem must not cost the whole benchmark.
  try {
    return planOnce(*problem, r, settings);
  } catch (const std::exception& e) {
    return errorRecord(std::move(r), problemId + ": the planner threw: " + e.what());
  }
}

// The journal of runBenchmark: a new one, or the one being resumed with the runs it holds.
struct JournalState {
  std::optional<bench::JournalWriter> writer;
  std::vector<RunRecord> recorded;
  std::vector<RunEnvironment> sessions;
};

Result<JournalState> openJournal(const BenchOptions& options, const DatasetIndex& index,
                                 const RunEnvironment& environment,
                                 const std::vector<std::string>& ids,
                                 const BenchProgressFn& progress) {
  JournalState state;
  const std::filesystem::path& file = options.journal;
  if (file.empty()) return state;
  const auto note = [&](std::string text) {
    if (!progress) return;
    BenchProgress p;
    p.note = std::move(text);
    progress(p);
  };
  std::error_code ec;
  if (file.has_parent_path()) {
    std::filesystem::create_directories(file.parent_path(), ec);
    if (ec) {
      return makeError(ErrorKind::Io,
                       file.parent_path().string() + ": cannot create the folder: " + ec.message());
    }
  }
  bench::JournalHeader header;
  header.datasetName = index.name;
  // Canonical, so that "d", "./d/" and a symbolic link to d name the same dataset.
  header.datasetPath = std::filesystem::weakly_canonical(index.root, ec).generic_string();
  header.datasetProblems = index.problems.size();
  header.fingerprint = bench::datasetFingerprint(index.root, file.parent_path());
  header.settings = options.settings;
  header.shard = options.shard;
  const bool exists = std::filesystem::exists(file, ec);
  if (exists && !options.resume) {
    return makeError(ErrorKind::Invalid,
                     file.string() +
                         " holds the runs of an unfinished benchmark: continue it "
                         "with --resume, or delete the file to start over");
  }
  if (exists) {
    auto journal = bench::readJournal(file);
    if (!journal.ok()) return journal.error();
    if (*journal) {
      bench::JournalContents& j = **journal;
      if (const std::string why = bench::journalMismatch(j, header, environment, ids);
          !why.empty()) {
        return makeError(ErrorKind::Invalid,
                         file.string() + ": cannot resume: " + why +
                             ". Not mixing the two: write to another --out, or delete the file "
                             "to start over");
      }
      if (j.incompleteLine > 0) {
        note(file.string() + ": line " + std::to_string(j.incompleteLine) +
             " is incomplete (the benchmark was stopped while writing it): ignored, its run "
             "is planned again");
      }
      auto w = bench::JournalWriter::append(file, j.completeBytes);
      if (!w.ok()) return w.error();
      state.writer.emplace(std::move(w.value()));
      state.recorded = std::move(j.runs);
      state.sessions = std::move(j.sessions);
      return state;
    }
    note(file.string() +
         " holds no complete line (stopped before its header was written): "
         "starting from the beginning");
  } else if (options.resume) {
    note("nothing to resume: " + file.string() + " does not exist; starting from the beginning");
  }
  auto w = bench::JournalWriter::create(file, header);
  if (!w.ok()) return w.error();
  state.writer.emplace(std::move(w.value()));
  return state;
}

}  // namespace

Result<Shard> parseShard(const std::string& text) {
  const auto slash = text.find('/');
  const auto bad = [&] {
    return makeError(ErrorKind::Invalid,
                     "--shard: expected I/N with 0 <= I < N (e.g. 0/4), got '" + text + "'");
  };
  if (slash == std::string::npos) return bad();
  const auto i = parseInteger(text.substr(0, slash));
  const auto n = parseInteger(text.substr(slash + 1));
  if (!i || !n || *n < 1 || *i < 0 || *i >= *n) return bad();
  return Shard{static_cast<std::size_t>(*i), static_cast<std::size_t>(*n)};
}

Result<std::vector<Mode>> parseModeList(const std::string& text) {
  std::vector<Mode> modes;
  for (const std::string& name : splitList(text)) {
    if (name.empty())
      return makeError(ErrorKind::Invalid, "--modes: empty mode name in '" + text + "'");
    auto m = parseMode(name);
    if (!m.ok()) return makeError(ErrorKind::Invalid, "--modes: " + m.error().message);
    if (std::find(modes.begin(), modes.end(), *m) != modes.end()) {
      return makeError(ErrorKind::Invalid, "--modes: '" + name + "' is listed twice");
    }
    modes.push_back(*m);
  }
  return modes;
}

Result<std::vector<int>> parseHypothesisList(const std::string& text) {
  std::vector<int> counts;
  for (const std::string& item : splitList(text)) {
    const auto v = parseInteger(item);
    if (!v || *v < 1 || *v > static_cast<long long>(kMaxHypotheses)) {
      return makeError(ErrorKind::Invalid, "--hypotheses: expected counts between 1 and " +
                                               std::to_string(kMaxHypotheses) + ", got '" + item +
                                               "'");
    }
    if (std::find(counts.begin(), counts.end(), *v) != counts.end()) {
      return makeError(ErrorKind::Invalid, "--hypotheses: " + item + " is listed twice");
    }
    counts.push_back(static_cast<int>(*v));
  }
  std::sort(counts.begin(), counts.end());
  return counts;
}

std::vector<int> hypothesisCountsFor(Mode mode, const BenchSettings& settings) {
  if (mode == Mode::SH) return {1};
  return settings.hypotheses;
}

bool sameOutcome(const RunRecord& a, const RunRecord& b) {
  RunRecord x = a;
  RunRecord y = b;
  x.planningTime = y.planningTime = 0.0;
  x.timeToFirstSolution = y.timeToFirstSolution = 0.0;
  return x == y;
}

std::vector<RunRecord> runProblem(const Result<Problem>& problem, std::size_t problemIndex,
                                  const std::string& problemId, const BenchSettings& settings,
                                  const std::function<void(const RunRecord&)>& onRun) {
  std::vector<RunRecord> out;
  for (Mode mode : settings.modes) {
    for (int h : hypothesisCountsFor(mode, settings)) {
      RunRecord r = runOne(problem, problemIndex, problemId, mode, h, settings);
      if (onRun) onRun(r);
      out.push_back(std::move(r));
    }
  }
  return out;
}

Result<BenchResults> runBenchmark(const std::filesystem::path& dataset, const BenchOptions& options,
                                  const BenchProgressFn& progress) {
  auto index = readDatasetIndex(dataset);
  if (!index.ok()) return index.error();
  const BenchSettings& settings = options.settings;
  if (settings.modes.empty()) return makeError(ErrorKind::Invalid, "benchmark: no modes to run");
  if (settings.hypotheses.empty() && std::any_of(settings.modes.begin(), settings.modes.end(),
                                                 [](Mode m) { return m != Mode::SH; })) {
    return makeError(ErrorKind::Invalid, "benchmark: no hypothesis counts to run");
  }
  if (options.shard.count == 0 || options.shard.index >= options.shard.count) {
    return makeError(ErrorKind::Invalid, "benchmark: shard index must be below the shard count");
  }

  BenchResults results;
  results.datasetName = index->name;
  results.datasetPath = index->root.generic_string();
  results.datasetProblems = index->problems.size();
  results.settings = settings;
  const int jobs = std::max(1, options.jobs);
  const RunEnvironment environment = currentEnvironment(options.command, options.shard, jobs);

  std::vector<std::string> ids;
  ids.reserve(index->problems.size());
  for (const auto& p : index->problems) ids.push_back(relativeId(p, index->root));
  auto journal = openJournal(options, *index, environment, ids, progress);
  if (!journal.ok()) return journal.error();

  // What is left to plan, per problem of the shard, in record order.
  using Key = std::tuple<std::size_t, Mode, int>;
  std::set<Key> recorded;
  for (const RunRecord& r : journal->recorded)
    recorded.insert({r.problemIndex, r.mode, r.hypotheses});
  std::vector<std::size_t> mine;
  std::vector<std::vector<std::pair<Mode, int>>> todo;
  std::size_t runsPerProblem = 0;
  for (Mode m : settings.modes) runsPerProblem += hypothesisCountsFor(m, settings).size();
  std::size_t pending = 0;
  std::size_t problemsRecorded = 0;
  for (std::size_t i = options.shard.index; i < index->problems.size(); i += options.shard.count) {
    mine.push_back(i);
    auto& left = todo.emplace_back();
    for (Mode m : settings.modes) {
      for (int h : hypothesisCountsFor(m, settings)) {
        if (!recorded.count({i, m, h})) left.emplace_back(m, h);
      }
    }
    pending += left.size();
    if (left.empty()) ++problemsRecorded;
  }
  if (!journal->recorded.empty() && progress) {
    BenchProgress p;
    p.note = "resuming " + options.journal.string() + ": " +
             std::to_string(journal->recorded.size()) + " of " +
             std::to_string(runsPerProblem * mine.size()) + " runs recorded in " +
             std::to_string(journal->sessions.size()) + " earlier session(s), " +
             std::to_string(pending) + " to plan";
    progress(p);
  }
  // This session is recorded when it plans something (or is the first).
  const bool newSession = pending > 0 || journal->sessions.empty();
  if (journal->writer && newSession) {
    if (auto w = journal->writer->session(environment); !w.ok()) return w.error();
  }

  const auto t0 = std::chrono::steady_clock::now();
  const auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  std::mutex mutex;  // guards results.runs, the counters, the journal and the progress callback
  BenchProgress state;
  state.runsTotal = runsPerProblem * mine.size();
  state.runsRecorded = journal->recorded.size();
  state.runsDone = state.runsRecorded;
  state.problemsTotal = mine.size();
  state.problemsDone = problemsRecorded;
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> claimed{0};  // runs started, against options.maxRuns
  std::atomic<bool> failed{false};
  std::optional<Error> journalError;
  const auto budgetLeft = [&] {
    return !failed && (options.maxRuns == 0 || claimed.load() < options.maxRuns);
  };
  auto worker = [&] {
    for (std::size_t k = next++; k < mine.size(); k = next++) {
      if (todo[k].empty()) continue;
      if (!budgetLeft()) break;
      const std::size_t i = mine[k];
      const std::string& id = ids[i];
      const Result<Problem> problem = readProblem(index->problems[i]);
      if (!problem.ok() && progress) {
        std::lock_guard<std::mutex> lock(mutex);
        BenchProgress p = state;
        p.problemOrdinal = k + 1;
        p.problem = id;
        p.loadError = problem.error().describe();
        p.elapsed = seconds();
        progress(p);
      }
      std::size_t doneHere = runsPerProblem - todo[k].size();
      for (const auto& [mode, h] : todo[k]) {
        if (failed || (options.maxRuns > 0 && claimed.fetch_add(1) >= options.maxRuns)) break;
        RunRecord r = runOne(problem, i, id, mode, h, settings);
        std::lock_guard<std::mutex> lock(mutex);
        if (journal->writer && !journalError) {
          if (auto w = journal->writer->run(r, seconds()); !w.ok()) {
            journalError = w.error();
            failed = true;
          }
        }
        ++state.runsDone;
        const bool last = ++doneHere == runsPerProblem;
        if (last) ++state.problemsDone;
        if (progress) {
          BenchProgress p = state;
          p.problemFinished = last;
          p.problemOrdinal = k + 1;
          p.problem = id;
          p.mode = r.mode;
          p.hypotheses = r.hypotheses;
          p.record = &r;
          p.elapsed = seconds();
          progress(p);
        }
        results.runs.push_back(std::move(r));
      }
    }
  };
  if (jobs == 1) {
    worker();
  } else {
    std::vector<std::thread> threads;
    for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
    for (auto& t : threads) t.join();
  }
  if (journalError) return *journalError;
  results.runsLeft = pending - (results.runs.size());
  for (RunRecord& r : journal->recorded) results.runs.push_back(std::move(r));
  sortRuns(results.runs, settings);
  results.sources = std::move(journal->sessions);
  if (newSession) {
    results.sources.push_back(environment);
    results.sources.back().wallTime = seconds();
  }
  return results;
}

}  // namespace hyposcope
