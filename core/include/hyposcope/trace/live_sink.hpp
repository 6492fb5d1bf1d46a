// Handing events from the planning thread to a reader on another thread, and sending them to two
// sinks at once (a live view and a trace file).
#pragma once

#include <cstddef>
#include <mutex>
#include <vector>

#include "hyposcope/trace/trace_sink.hpp"

namespace hyposcope {

// The planning thread records; the reader drains. Events are published in batches so the planner
// takes the lock once per kBatch events (a search makes ~3 million events a second; a batch is
// well under a millisecond of search), and everything at finish().
class LiveTraceBuffer final : public TraceSink {
 public:
  static constexpr std::size_t kBatch = 2048;

  void record(const Event& event) override;  // planning thread
  void finish() override;                    // planning thread: publishes the rest
  // Reader thread: appends everything published since the last call to `out`; true once the
  // planner has finished and nothing is left.
  bool drain(std::vector<Event>& out);

 private:
  void publish();
  std::vector<Event> pending_;  // planning thread only
  std::mutex mutex_;
  std::vector<Event> published_;
  bool finished_ = false;
};

// Forwards every event to both sinks (either may be null).
class TeeSink final : public TraceSink {
 public:
  TeeSink(TraceSink* a, TraceSink* b) : a_(a), b_(b) {}
  void record(const Event& event) override {
    if (a_) a_->record(event);
    if (b_) b_->record(event);
  }
  void finish() override {
    if (a_) a_->finish();
    if (b_) b_->finish();
  }

 private:
  TraceSink* a_;
  TraceSink* b_;
};

}  // namespace hyposcope
