// Recent response bodies that are costly to make and never change under their key (snapshots,
// map PNGs, figures): least recently used out first, bounded in bytes.
#pragma once

#include <cstddef>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>

namespace hyposcope::server {

struct CachedBody {
  std::string bytes;
  std::string contentType;
};

class SnapshotCache {
 public:
  explicit SnapshotCache(std::size_t maxBytes) : maxBytes_(maxBytes) {}

  [[nodiscard]] std::shared_ptr<const CachedBody> get(const std::string& key);
  // A body larger than the whole cache is not kept.
  void put(const std::string& key, std::shared_ptr<const CachedBody> body);

  struct Stats {
    std::size_t entries = 0;
    std::size_t bytes = 0;
    std::size_t hits = 0;
    std::size_t misses = 0;
  };
  [[nodiscard]] Stats stats() const;

 private:
  using Item = std::pair<std::string, std::shared_ptr<const CachedBody>>;
  std::size_t maxBytes_;
  mutable std::mutex mutex_;
  std::list<Item> items_;  // most recent first
  std::unordered_map<std::string, std::list<Item>::iterator> index_;
  std::size_t bytes_ = 0;
  std::size_t hits_ = 0;
  std::size_t misses_ = 0;
};

}  // namespace hyposcope::server
