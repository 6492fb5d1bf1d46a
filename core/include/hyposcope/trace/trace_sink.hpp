// Where the planner sends its events. A planner given no sink (nullptr) skips event construction
// entirely: every emission site is guarded by one pointer test, so tracing off costs nothing
// measurable (bench/bench_planner measures it).
#pragma once

#include <vector>

#include "hyposcope/trace/events.hpp"

namespace hyposcope {

class TraceSink {
 public:
  virtual ~TraceSink() = default;
  // Called in sequence order from the planning thread.
  virtual void record(const Event& event) = 0;
  // Called once when the search is finished; a file sink flushes here.
  virtual void finish() {}
};

// Keeps every event in memory. What recording costs is mostly the memory it touches (first-touch
// page faults: docs/trace_format.md, "Measurements behind the code"), so the store reserves a
// large capacity up front (untouched pages cost nothing), asks the kernel to back it with 2 MiB
// pages where it can, and grows itself the same way.
class RecordingSink final : public TraceSink {
 public:
  RecordingSink();
  void record(const Event& event) override {
    if (events_.size() == events_.capacity()) grow();
    events_.push_back(event);
  }
  [[nodiscard]] const std::vector<Event>& events() const { return events_; }
  std::vector<Event> take() { return std::move(events_); }
  void clear() { events_.clear(); }

 private:
  void grow();
  std::vector<Event> events_;
};

}  // namespace hyposcope
