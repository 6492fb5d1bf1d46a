// Stamps events with sequence number, context and time, and forwards them to the sink.
// With no sink every emit call is one pointer test: the payload is built inside the caller's
// `if (emitter.on())` block, so tracing off constructs nothing.
#pragma once

#include <chrono>

#include "hyposcope/trace_sink.hpp"

namespace hyposcope::search {

class Emitter {
 public:
  Emitter(TraceSink* sink, std::chrono::steady_clock::time_point t0) : sink_(sink), t0_(t0) {}

  [[nodiscard]] bool on() const { return sink_ != nullptr; }

  void emit(ContextId context, EventPayload payload) {
    if (!sink_) return;
    // The clock is read for every event except the per-edge ones, which take the time of the
    // expansion that generated them: reading it ~30 times per expansion was a measurable cost.
    if (!std::holds_alternative<EdgeGenerated>(payload) && !std::holds_alternative<NodeCostImproved>(payload)) {
      now_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    }
    event_.seq = seq_++;
    event_.context = context;
    event_.time = now_;
    event_.payload = std::move(payload);
    sink_->record(event_);
  }

  ContextId newContext() { return ++lastContext_; }

 private:
  TraceSink* sink_;
  std::chrono::steady_clock::time_point t0_;
  std::uint64_t seq_ = 0;
  ContextId lastContext_ = 0;
  double now_ = 0.0;
  Event event_;  // reused, so emitting does not construct a fresh Event each time
};

}  // namespace hyposcope::search
