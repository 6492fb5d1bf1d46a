#include "playback.hpp"

#include <algorithm>
#include <cmath>

namespace hyposcope::viewer {

void PlaybackClock::setSpeed(double eventsPerSecond) {
  if (!std::isfinite(eventsPerSecond)) return;
  speed_ = std::clamp(eventsPerSecond, kMinSpeed, kMaxSpeed);
}

std::uint64_t PlaybackClock::advance(double seconds) {
  if (!playing_ || !(seconds > 0.0)) return 0;
  // A stalled frame (a dialog, a breakpoint in a debugger) must not jump the trace far ahead.
  carry_ += std::min(seconds, 0.25) * speed_;
  const double whole = std::floor(carry_);
  carry_ -= whole;
  return static_cast<std::uint64_t>(whole);
}

PlayStep playFrame(const DebugSession& session, std::uint64_t from, std::uint64_t due,
                   const BreakpointList& breakpoints, PlaybackClock& clock) {
  PlayStep r;
  r.event = from;
  const std::uint64_t n = session.size();
  if (n == 0 || due == 0) return r;
  const std::uint64_t last = n - 1;
  const std::uint64_t target = std::min(last, from + due);
  bool anyEnabled = false;
  for (const auto& b : breakpoints.items()) anyEnabled = anyEnabled || b.enabled;
  if (anyEnabled && target > from) {
    const auto hit = findBreakpoint(session, from, breakpoints.items(), true);
    if (hit && hit->event <= target) {
      r.event = hit->event;
      r.stoppedAtBreakpoint = true;
      r.message = "paused at breakpoint " + std::to_string(hit->breakpoint + 1) + " (" +
                  describe(breakpoints.items()[hit->breakpoint]) + "), event " + std::to_string(hit->event);
      clock.pause();
      return r;
    }
  }
  r.event = target;
  if (target == last && !session.status().growing) {
    r.reachedEnd = true;
    r.message = "played to the last event";
    clock.pause();
  }
  return r;
}

}  // namespace hyposcope::viewer
