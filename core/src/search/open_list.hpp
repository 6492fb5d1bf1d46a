// OPEN: an indexed binary min-heap over node ids with keys (f, h), supporting insert, update
// (decrease or increase), removal of an arbitrary node (graph revision) and ordered listing.
#pragma once

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "hyposcope/trace/events.hpp"

namespace hyposcope::search {

struct OpenKey {
  double f = 0.0;
  double h = 0.0;  // tie-break: smaller h first (deeper nodes)
  bool operator<(const OpenKey& o) const { return f < o.f || (f == o.f && h < o.h); }
};

class OpenList {
 public:
  static constexpr std::uint32_t kNotInHeap = 0xFFFFFFFFu;

  [[nodiscard]] bool empty() const { return heap_.empty(); }
  [[nodiscard]] std::size_t size() const { return heap_.size(); }
  [[nodiscard]] bool contains(NodeId n) const { return n < pos_.size() && pos_[n] != kNotInHeap; }
  [[nodiscard]] NodeId top() const { return heap_.front().node; }
  [[nodiscard]] const OpenKey& topKey() const { return heap_.front().key; }

  void push(NodeId n, OpenKey key) {
    if (n >= pos_.size()) pos_.resize(static_cast<std::size_t>(n) + 1, kNotInHeap);
    if (pos_[n] != kNotInHeap) {
      update(n, key);
      return;
    }
    heap_.push_back({key, n});
    pos_[n] = static_cast<std::uint32_t>(heap_.size() - 1);
    siftUp(heap_.size() - 1);
  }

  void update(NodeId n, OpenKey key) {
    const std::size_t i = pos_[n];
    const bool up = key < heap_[i].key;
    heap_[i].key = key;
    if (up) {
      siftUp(i);
    } else {
      siftDown(i);
    }
  }

  NodeId pop() {
    const NodeId n = heap_.front().node;
    removeAt(0);
    return n;
  }

  void remove(NodeId n) {
    if (contains(n)) removeAt(pos_[n]);
  }

  void clear() {
    for (const auto& e : heap_) pos_[e.node] = kNotInHeap;
    heap_.clear();
  }

  // Node ids in key order (a copy; O(n log n), for traces and tests).
  [[nodiscard]] std::vector<NodeId> ordered() const {
    std::vector<Entry> copy = heap_;
    std::sort(copy.begin(), copy.end(), [](const Entry& a, const Entry& b) {
      return a.key < b.key || (!(b.key < a.key) && a.node < b.node);
    });
    std::vector<NodeId> out;
    out.reserve(copy.size());
    for (const auto& e : copy) out.push_back(e.node);
    return out;
  }

  template <class F>
  void forEach(F&& f) const {
    for (const auto& e : heap_) f(e.node, e.key);
  }

 private:
  struct Entry {
    OpenKey key;
    NodeId node;
  };

  void removeAt(std::size_t i) {
    pos_[heap_[i].node] = kNotInHeap;
    if (i + 1 == heap_.size()) {
      heap_.pop_back();
      return;
    }
    heap_[i] = heap_.back();
    heap_.pop_back();
    const NodeId moved = heap_[i].node;
    pos_[moved] = static_cast<std::uint32_t>(i);
    siftUp(i);
    siftDown(pos_[moved]);
  }
  void siftUp(std::size_t i) {
    while (i > 0) {
      const std::size_t p = (i - 1) / 2;
      if (!(heap_[i].key < heap_[p].key)) break;
      swapAt(i, p);
      i = p;
    }
  }
  void siftDown(std::size_t i) {
    for (;;) {
      const std::size_t l = 2 * i + 1;
      const std::size_t r = l + 1;
      std::size_t m = i;
      if (l < heap_.size() && heap_[l].key < heap_[m].key) m = l;
      if (r < heap_.size() && heap_[r].key < heap_[m].key) m = r;
      if (m == i) break;
      swapAt(i, m);
      i = m;
    }
  }
  void swapAt(std::size_t a, std::size_t b) {
    std::swap(heap_[a], heap_[b]);
    pos_[heap_[a].node] = static_cast<std::uint32_t>(a);
    pos_[heap_[b].node] = static_cast<std::uint32_t>(b);
  }

  std::vector<Entry> heap_;
  std::vector<std::uint32_t> pos_;
};

}  // namespace hyposcope::search
