// Playback: the clock that moves the current event while "play" is on. It is GL-free and takes
// the frame's elapsed time as an argument, so tests play a trace with a fake clock.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "navigator.hpp"

namespace hyposcope::viewer {

class PlaybackClock {
 public:
  static constexpr double kMinSpeed = 1.0;      // events per second
  static constexpr double kMaxSpeed = 1.0e7;
  static constexpr double kDefaultSpeed = 200.0;

  [[nodiscard]] bool playing() const { return playing_; }
  [[nodiscard]] double speed() const { return speed_; }
  void play() { playing_ = true; carry_ = 0.0; }
  void pause() { playing_ = false; carry_ = 0.0; }
  void toggle() { playing_ ? pause() : play(); }
  void faster() { setSpeed(speed_ * 2.0); }
  void slower() { setSpeed(speed_ / 2.0); }
  void setSpeed(double eventsPerSecond);
  // Whole events due after `seconds` more of playing (the fraction is carried to the next call);
  // 0 while paused.
  [[nodiscard]] std::uint64_t advance(double seconds);

 private:
  bool playing_ = false;
  double speed_ = kDefaultSpeed;
  double carry_ = 0.0;
};

struct PlayStep {
  std::uint64_t event = 0;
  bool stoppedAtBreakpoint = false;
  bool reachedEnd = false;  // the last event of a trace that will not grow
  std::string message;
};

// One frame of playing: `due` events forward from `from`, stopping early at a breakpoint hit;
// a trace that is still growing waits at its last event instead of ending. Pauses the clock when
// it stops.
[[nodiscard]] PlayStep playFrame(const DebugSession& session, std::uint64_t from, std::uint64_t due,
                                 const BreakpointList& breakpoints, PlaybackClock& clock);

}  // namespace hyposcope::viewer
