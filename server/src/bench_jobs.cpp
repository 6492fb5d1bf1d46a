#include "bench_jobs.hpp"

#include <chrono>

namespace hyposcope::server {

using nlohmann::json;

BenchJobs::BenchJobs(std::filesystem::path dir) : dir_(std::move(dir)) {}

BenchJobs::~BenchJobs() { shutdown(); }

void BenchJobs::shutdown() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  if (thread_.joinable()) thread_.join();
}

Checked<json> BenchJobs::start(const DatasetEntry& dataset, BenchRequest request) {
  const std::lock_guard lock(mutex_);
  if (stopping_) return ApiError{503, "", "the server is shutting down"};
  if (running_) {
    return ApiError{429, "", "a benchmark of '" + runningDataset_ + "' is running (" + std::to_string(runsDone_) + " of " +
                                 std::to_string(runsTotal_) + " runs); one runs at a time"};
  }
  if (thread_.joinable()) thread_.join();  // the previous run, finished
  request.problems = std::min(request.problems, dataset.index.problems.size());
  std::size_t total = 0;
  for (Mode m : request.settings.modes) total += hypothesisCountsFor(m, request.settings).size();
  running_ = true;
  runningDataset_ = dataset.id;
  runsDone_ = 0;
  runsTotal_ = total * request.problems;
  lastError_.clear();
  thread_ = std::thread([this, dataset, request] { run(dataset, request); });
  return json{{"dataset", dataset.id}, {"running", true}, {"runsTotal", runsTotal_}};
}

void BenchJobs::run(DatasetEntry dataset, BenchRequest request) {
  BenchResults results;
  results.datasetName = dataset.index.name;
  results.datasetPath = dataset.index.root.string();
  results.datasetProblems = dataset.index.problems.size();
  results.settings = request.settings;
  const auto began = std::chrono::steady_clock::now();
  RunEnvironment env = currentEnvironment("hyposcope serve: benchmark of " + std::to_string(request.problems) +
                                              " problem(s) on request",
                                          Shard{}, 1);
  bool stopped = false;
  for (std::size_t i = 0; i < request.problems && !stopped; ++i) {
    const auto& file = dataset.index.problems[i];
    auto problem = readProblem(file);
    const std::string id = std::filesystem::relative(file, dataset.index.root).string();
    // One record at a time, so a shutdown waits for one run (a second at most), not the problem.
    for (Mode m : request.settings.modes) {
      for (int h : hypothesisCountsFor(m, request.settings)) {
        BenchSettings one = request.settings;
        one.modes = {m};
        one.hypotheses = {h};
        for (auto& r : runProblem(problem, i, id, one)) results.runs.push_back(std::move(r));
        const std::lock_guard lock(mutex_);
        ++runsDone_;
        if (stopping_) stopped = true;
        if (stopped) break;
      }
      if (stopped) break;
    }
  }
  env.wallTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  results.sources.push_back(env);
  sortRuns(results.runs, results.settings);
  Result<void> written;
  if (!stopped) written = writeBenchOutputs(results, resultsDir(dataset));
  const std::lock_guard lock(mutex_);
  running_ = false;
  if (stopped) lastError_ = "stopped: the server shut down";
  if (!written) lastError_ = written.error().message;
}

std::optional<BenchResults> BenchJobs::results(const DatasetEntry& dataset) {
  for (const auto& file : {resultsDir(dataset) / kBenchJsonFile, dataset.index.root / "bench" / kBenchJsonFile}) {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) continue;
    auto r = readBenchJson(file);
    if (r) return std::move(*r);
  }
  return std::nullopt;
}

json BenchJobs::status(const DatasetEntry& dataset) {
  json j = {{"dataset", dataset.id}};
  {
    const std::lock_guard lock(mutex_);
    const bool mine = running_ && runningDataset_ == dataset.id;
    j["running"] = mine;
    j["progress"] = mine ? json{{"runsDone", runsDone_}, {"runsTotal", runsTotal_}} : json(nullptr);
    j["lastError"] = !running_ && runningDataset_ == dataset.id && !lastError_.empty() ? json(lastError_) : json(nullptr);
  }
  const auto r = results(dataset);
  if (!r) {
    j["results"] = nullptr;
    return j;
  }
  json modes = json::array();
  for (Mode m : r->settings.modes) modes.push_back(modeName(m));
  j["results"] = {{"runs", r->runs.size()},
                  {"modes", modes},
                  {"hypotheses", r->settings.hypotheses},
                  {"timeLimit", r->settings.timeLimit},
                  {"date", r->sources.empty() ? json(nullptr) : json(r->sources.front().date)},
                  {"markdown", benchMarkdown(*r)}};
  const std::string base = "/api/v1/datasets/" + dataset.id + "/bench/";
  j["plots"] = {{"pathDuration", base + kBenchPathDurationSvg}, {"planningTime", base + kBenchPlanningTimeSvg}};
  return j;
}

}  // namespace hyposcope::server
