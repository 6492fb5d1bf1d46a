#include "dataset_catalog.hpp"

#include <set>

#include "hyposcope/scene/scene.hpp"
#include "hyposcope/world/png_codec.hpp"

namespace hyposcope::server {

using nlohmann::json;

Result<std::unique_ptr<DatasetCatalog>> DatasetCatalog::open(const std::vector<std::filesystem::path>& dirs,
                                                             std::size_t problemCache) {
  auto catalog = std::unique_ptr<DatasetCatalog>(new DatasetCatalog());
  catalog->cacheSize_ = std::max<std::size_t>(1, problemCache);
  std::set<std::string> ids;
  for (const auto& dir : dirs) {
    auto index = readDatasetIndex(dir);
    if (!index) return makeError(index.error().kind, "--data " + dir.string() + ": " + index.error().message);
    DatasetEntry d;
    std::string base = std::filesystem::weakly_canonical(index->root).filename().string();
    if (base.empty()) base = index->name.empty() ? "dataset" : index->name;
    d.id = base;
    for (int n = 2; ids.count(d.id) != 0; ++n) d.id = base + "-" + std::to_string(n);
    ids.insert(d.id);
    std::set<std::string> stems;
    for (const auto& p : index->problems) {
      std::string stem = p.stem().string();
      for (int n = 2; stems.count(stem) != 0; ++n) stem = p.stem().string() + "-" + std::to_string(n);
      stems.insert(stem);
      d.problemIds.push_back(stem);
    }
    d.index = std::move(*index);
    catalog->datasets_.push_back(std::move(d));
  }
  return catalog;
}

Checked<const DatasetEntry*> DatasetCatalog::dataset(const std::string& id) const {
  for (const auto& d : datasets_) {
    if (d.id == id) return &d;
  }
  return notFound("dataset", "no dataset '" + id + "' (GET /api/v1/datasets lists them)");
}

Checked<std::filesystem::path> DatasetCatalog::problemFile(const std::string& dataset, const std::string& problem) const {
  auto d = this->dataset(dataset);
  if (!d) return d.error();
  const DatasetEntry& e = *d.value();
  for (std::size_t i = 0; i < e.problemIds.size(); ++i) {
    if (e.problemIds[i] == problem) return e.index.problems[i];
  }
  return notFound("problem", "dataset '" + dataset + "' has no problem '" + problem + "'");
}

Checked<std::shared_ptr<const Problem>> DatasetCatalog::problem(const std::string& dataset, const std::string& id) {
  auto file = problemFile(dataset, id);
  if (!file) return file.error();
  {
    const std::lock_guard lock(mutex_);
    for (auto it = cache_.begin(); it != cache_.end(); ++it) {
      if (it->first == *file) {
        cache_.splice(cache_.begin(), cache_, it);
        return cache_.front().second;
      }
    }
  }
  // Read outside the lock: maps take a while, and two readers of one problem only waste time.
  auto p = readProblem(*file);
  if (!p) return ApiError{500, "problem", "cannot read problem '" + id + "': " + p.error().message};
  auto shared = std::make_shared<const Problem>(std::move(*p));
  const std::lock_guard lock(mutex_);
  cache_.emplace_front(*file, shared);
  while (cache_.size() > cacheSize_) cache_.pop_back();
  return shared;
}

json DatasetCatalog::datasetJson(const DatasetEntry& d) const {
  return {{"id", d.id}, {"name", d.index.name}, {"problems", d.problemIds}, {"problemCount", d.problemIds.size()}};
}

json DatasetCatalog::problemJson(const std::string& dataset, const std::string& id, const Problem& p) {
  json maps = json::array();
  for (std::size_t h = 0; h < p.world.size(); ++h) {
    const CostMap& m = p.world.at(h);
    maps.push_back({{"hypothesis", h},
                    {"path", h < p.mapPaths.size() ? json(p.mapPaths[h]) : json(nullptr)},
                    {"width", m.width()},
                    {"height", m.height()},
                    {"resolution", m.resolution()},
                    {"origin", {m.origin().x, m.origin().y, m.origin().yaw}},
                    {"png", "/api/v1/datasets/" + dataset + "/problems/" + id + "/maps/" + std::to_string(h) + ".png"}});
  }
  const Bounds2 b = p.world.worldBounds();
  json j = problemToJson(p);
  return {{"dataset", dataset},
          {"id", id},
          {"name", p.name},
          {"hypotheses", p.world.size()},
          {"bounds", {b.minX, b.minY, b.maxX, b.maxY}},
          {"maps", maps},
          {"start", j.value("start", json(nullptr))},
          {"goal", j.value("goal", json(nullptr))},
          {"planner", j.value("planner", json(nullptr))},
          {"vehicle", j.value("vehicle", json(nullptr))},
          {"lattice", j.value("lattice", json(nullptr))}};
}

Result<std::vector<std::uint8_t>> mapPng(const Problem& problem, std::size_t h) {
  return encodePng(colorizeCostMap(problem.world.at(h), ColorMap::grey()));
}

}  // namespace hyposcope::server
