// Runs a parsed script (logic/script.hpp) against the real viewer, one step per frame: commands
// that change the document run at once; those that need pixels (screenshot, dump) wait for the
// frames that show the change; wait and resize wait for the session or the window.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "backend.hpp"
#include "script.hpp"
#include "viewer_app.hpp"

namespace hyposcope::viewer {

class ScriptRunner {
 public:
  explicit ScriptRunner(std::vector<ScriptCommand> commands) : commands_(std::move(commands)) {}
  // Before a frame: runs commands until one needs frames drawn. False once the script is done.
  bool beforeFrame(ViewerApp& app, Backend& backend);
  // After the frame was rendered (back buffer complete): takes a pending screenshot or dump.
  void afterRender(ViewerApp& app, Backend& backend);
  [[nodiscard]] int failures() const { return failures_; }

 private:
  void run(const ScriptCommand& c, ViewerApp& app, Backend& backend);
  void fail(ViewerApp& app, const ScriptCommand& c, const std::string& why);

  std::vector<ScriptCommand> commands_;
  std::size_t next_ = 0;
  int framesToWait_ = 0;
  std::optional<std::chrono::steady_clock::time_point> waitUntil_;  // a `wait` in progress
  std::optional<std::pair<int, int>> resizeTo_;
  int resizeFrames_ = 0;
  std::optional<ScriptCommand> pendingCapture_;  // screenshot or dump, taken after framesToWait_
  bool done_ = false;
  int failures_ = 0;
};

}  // namespace hyposcope::viewer
