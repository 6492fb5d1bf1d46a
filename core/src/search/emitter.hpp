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
    Event e;
    e.seq = seq_++;
    e.context = context;
    e.time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    e.payload = std::move(payload);
    sink_->record(e);
  }

  ContextId newContext() { return ++lastContext_; }

 private:
  TraceSink* sink_;
  std::chrono::steady_clock::time_point t0_;
  std::uint64_t seq_ = 0;
  ContextId lastContext_ = 0;
};

}  // namespace hyposcope::search
