// Stamps events with sequence number, context and time, and forwards them to the sink.
// With no sink every emit call is one pointer test: the payload is built inside the caller's
// `if (emitter.on())` block, so tracing off constructs nothing.
#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <type_traits>
#include <utility>

#include "hyposcope/trace/trace_sink.hpp"

namespace hyposcope::search {

namespace detail {

// Position of payload type T among EventPayload's alternatives (a compile error if absent).
template <class T, std::size_t I = 0>
constexpr std::size_t payloadIndex() {
  static_assert(I < kEventKindCount, "not an event payload type");
  if constexpr (std::is_same_v<std::variant_alternative_t<I, EventPayload>, T>) {
    return I;
  } else {
    return payloadIndex<T, I + 1>();
  }
}

template <std::size_t... I>
std::array<Event, sizeof...(I)> eventPerKind(std::index_sequence<I...>) {
  return {Event{0, 0, 0.0, EventPayload{std::in_place_index<I>}}...};
}

}  // namespace detail

class Emitter {
 public:
  Emitter(TraceSink* sink, std::chrono::steady_clock::time_point t0)
      : sink_(sink), t0_(t0), events_(detail::eventPerKind(std::make_index_sequence<kEventKindCount>{})) {}

  [[nodiscard]] bool on() const { return sink_ != nullptr; }

  // One reused Event per kind, already holding that kind: emitting assigns the payload's fields
  // in place (no variant construction, no dispatch on the alternative), stamps seq, context and
  // time, and hands the Event to the sink.
  template <class P>
  void emit(ContextId context, P&& payload) {
    using T = std::remove_cvref_t<P>;
    emitInPlace<T>(context, [&](T& slot) { slot = std::forward<P>(payload); });
  }

  // Like emit, but `fill(T&)` sets the fields of the reused payload itself, so a payload that
  // holds a vector (NodeCostImproved's per-hypothesis costs) refills that vector's storage
  // instead of handing over a new one: no allocation per event once the capacity is there.
  template <class T, class Fill>
  void emitInPlace(ContextId context, Fill&& fill) {
    constexpr std::size_t kIndex = detail::payloadIndex<T>();
    if (!sink_) return;
    // The clock is read for every event except the per-edge ones, which take the time of the
    // expansion that generated them: reading it ~30 times per expansion was a measurable cost.
    if constexpr (!std::is_same_v<T, EdgeGenerated> && !std::is_same_v<T, NodeCostImproved>) {
      now_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    }
    Event& event = events_[kIndex];
    std::forward<Fill>(fill)(*std::get_if<kIndex>(&event.payload));
    event.seq = seq_++;
    event.context = context;
    event.time = now_;
    sink_->record(event);
  }

  ContextId newContext() { return ++lastContext_; }

 private:
  TraceSink* sink_;
  std::chrono::steady_clock::time_point t0_;
  std::uint64_t seq_ = 0;
  ContextId lastContext_ = 0;
  double now_ = 0.0;
  std::array<Event, kEventKindCount> events_;
};

}  // namespace hyposcope::search
