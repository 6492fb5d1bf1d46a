// The platform and renderer backend: a GLFW window with an OpenGL 3.3 core context, Dear ImGui
// with its GLFW and OpenGL 3 backends (libimgui-dev), and the canonical frame loop: poll events,
// start the backend frames, build the windows, render, swap. Nothing else lives here.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hyposcope/base/result.hpp"
#include "hyposcope/render/renderer.hpp"
#include "hyposcope/world/png_codec.hpp"

struct GLFWwindow;

namespace hyposcope::viewer {

struct BackendOptions {
  int width = 1600;
  int height = 900;
  std::string title = "hyposcope viewer";
  bool vsync = true;  // off for scripts and benchmarks: frames as fast as they come
};

class Backend {
 public:
  // Fails with a message naming what is missing (no display, no GL 3.3 core context).
  [[nodiscard]] static Result<Backend> create(const BackendOptions& options);
  Backend(Backend&&) noexcept;
  Backend& operator=(Backend&&) noexcept;
  ~Backend();

  [[nodiscard]] bool shouldClose() const;
  void requestClose();
  // One frame. `waitSeconds` > 0 sleeps until an event or that long before polling (an idle
  // viewer costs nothing); `build` submits the windows; `afterRender` sees the finished back
  // buffer before the swap (screenshots).
  void frame(double waitSeconds, const std::function<void()>& build, const std::function<void()>& afterRender = {});

  void setTitle(const std::string& title);
  void setSize(int width, int height);
  [[nodiscard]] render::FramebufferSize framebufferSize() const;
  // Paths dropped on the window since the last call.
  [[nodiscard]] std::vector<std::string> takeDroppedPaths();
  // The back buffer as an image (top row first).
  [[nodiscard]] RgbaImage readBackBuffer() const;
  [[nodiscard]] std::string glDescription() const;

  struct Impl;

 private:
  explicit Backend(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace hyposcope::viewer
