// Benchmark results per dataset: the ones a `hyposcope bench` run left (DATASET/bench/results.json
// or BENCH_DIR/<dataset>/results.json) and small ones run on request, one at a time, on a thread
// of their own (at most benchMaxProblems problems, a short time limit per run).
#pragma once

#include <atomic>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "hyposcope/bench/benchmark.hpp"
#include "dataset_catalog.hpp"
#include "http_reply.hpp"

namespace hyposcope::server {

struct BenchRequest {
  BenchSettings settings;
  std::size_t problems = 4;  // the first N problems of the dataset
};

class BenchJobs {
 public:
  explicit BenchJobs(std::filesystem::path dir);
  ~BenchJobs();

  // Starts a run; 429 while another one runs, 503 once shutting down.
  [[nodiscard]] Checked<nlohmann::json> start(const DatasetEntry& dataset, BenchRequest request);
  // {"running", "progress", "results": {...}|null, "plots": {...}} for a dataset.
  [[nodiscard]] nlohmann::json status(const DatasetEntry& dataset);
  // The latest results for a dataset (the run on request first, then a stored `hyposcope bench`).
  [[nodiscard]] std::optional<BenchResults> results(const DatasetEntry& dataset);
  void shutdown();  // stops after the run in progress, and waits for it

 private:
  std::filesystem::path resultsDir(const DatasetEntry& d) const { return dir_ / d.id; }
  void run(DatasetEntry dataset, BenchRequest request);

  std::filesystem::path dir_;
  std::mutex mutex_;
  std::thread thread_;
  bool running_ = false;
  bool stopping_ = false;
  std::string runningDataset_;
  std::size_t runsDone_ = 0;
  std::size_t runsTotal_ = 0;
  std::string lastError_;
};

}  // namespace hyposcope::server
