#include "snapshot_cache.hpp"

namespace hyposcope::server {

std::shared_ptr<const CachedBody> SnapshotCache::get(const std::string& key) {
  const std::lock_guard lock(mutex_);
  auto it = index_.find(key);
  if (it == index_.end()) {
    ++misses_;
    return nullptr;
  }
  ++hits_;
  items_.splice(items_.begin(), items_, it->second);
  return it->second->second;
}

void SnapshotCache::put(const std::string& key, std::shared_ptr<const CachedBody> body) {
  const std::size_t size = body->bytes.size() + key.size();
  if (size > maxBytes_) return;
  const std::lock_guard lock(mutex_);
  if (auto it = index_.find(key); it != index_.end()) {
    bytes_ -= it->second->second->bytes.size() + key.size();
    items_.erase(it->second);
    index_.erase(it);
  }
  items_.emplace_front(key, std::move(body));
  index_[key] = items_.begin();
  bytes_ += size;
  while (bytes_ > maxBytes_ && !items_.empty()) {
    const Item& last = items_.back();
    bytes_ -= last.second->bytes.size() + last.first.size();
    index_.erase(last.first);
    items_.pop_back();
  }
}

SnapshotCache::Stats SnapshotCache::stats() const {
  const std::lock_guard lock(mutex_);
  return {items_.size(), bytes_, hits_, misses_};
}

}  // namespace hyposcope::server
