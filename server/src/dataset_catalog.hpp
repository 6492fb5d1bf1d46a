// The datasets the server was started with (--data): their problems by id, each read once and
// kept (a bounded number of them), and each map as a colourised PNG.
#pragma once

#include <filesystem>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hyposcope/base/result.hpp"
#include "hyposcope/problem/problem.hpp"
#include "http_reply.hpp"

namespace hyposcope::server {

struct DatasetEntry {
  std::string id;  // the folder's name (made unique with -2, -3 ...)
  DatasetIndex index;
  std::vector<std::string> problemIds;  // file stems, in index order
};

class DatasetCatalog {
 public:
  // Reads every folder's index.json; fails naming the first folder that cannot be read.
  [[nodiscard]] static Result<std::unique_ptr<DatasetCatalog>> open(const std::vector<std::filesystem::path>& dirs,
                                                                    std::size_t problemCache = 32);

  [[nodiscard]] const std::vector<DatasetEntry>& datasets() const { return datasets_; }
  [[nodiscard]] Checked<const DatasetEntry*> dataset(const std::string& id) const;
  // The problem's file (404 naming the dataset or the problem when unknown).
  [[nodiscard]] Checked<std::filesystem::path> problemFile(const std::string& dataset, const std::string& problem) const;
  // The problem read from its file (cached); 404 when unknown, 500 when it cannot be read.
  [[nodiscard]] Checked<std::shared_ptr<const Problem>> problem(const std::string& dataset, const std::string& problem);

  [[nodiscard]] nlohmann::json datasetJson(const DatasetEntry& d) const;
  [[nodiscard]] static nlohmann::json problemJson(const std::string& dataset, const std::string& id, const Problem& p);

 private:
  std::vector<DatasetEntry> datasets_;
  std::size_t cacheSize_ = 32;
  std::mutex mutex_;
  std::list<std::pair<std::filesystem::path, std::shared_ptr<const Problem>>> cache_;  // most recent first
};

// Map h of a problem as a PNG, coloured as the snapshots colour it (the first map grey).
[[nodiscard]] Result<std::vector<std::uint8_t>> mapPng(const Problem& problem, std::size_t h);

}  // namespace hyposcope::server
