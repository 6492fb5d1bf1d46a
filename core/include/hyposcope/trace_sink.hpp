// Where the planner sends its events. A planner given no sink (nullptr) skips event construction
// entirely: every emission site is guarded by one pointer test, so tracing off costs nothing
// measurable (bench/bench_planner measures it).
#pragma once

#include <mutex>
#include <vector>

#include "hyposcope/events.hpp"

namespace hyposcope {

class TraceSink {
 public:
  virtual ~TraceSink() = default;
  // Called in sequence order from the planning thread.
  virtual void record(const Event& event) = 0;
  // Called once when the search is finished; a file sink flushes here.
  virtual void finish() {}
};

// Keeps every event in memory.
class RecordingSink final : public TraceSink {
 public:
  RecordingSink() { events_.reserve(1u << 16); }
  void record(const Event& event) override { events_.push_back(event); }
  [[nodiscard]] const std::vector<Event>& events() const { return events_; }
  std::vector<Event> take() { return std::move(events_); }
  void clear() { events_.clear(); }

 private:
  std::vector<Event> events_;
};

}  // namespace hyposcope
