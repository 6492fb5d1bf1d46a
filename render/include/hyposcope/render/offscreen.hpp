// Off-screen rendering without a display: an EGL context (Mesa's surfaceless platform first, the
// default display with a pbuffer second), an FBO with an RGBA8 colour renderbuffer (multisampled
// when asked for and the driver offers it, resolved before reading), and glReadPixels into an RgbaImage
// (top row first). Encoding PNG is the caller's choice (png_codec.hpp).
//
// One OffscreenRenderer per thread at a time: render() makes its context current on the calling
// thread. Several renderers may live in one process (the server's workers); none terminates the
// shared EGL display.
#pragma once

#include <memory>
#include <string>

#include "hyposcope/world/png_codec.hpp"
#include "hyposcope/render/renderer.hpp"
#include "hyposcope/base/result.hpp"
#include "hyposcope/scene/scene.hpp"

namespace hyposcope::render {

enum class EglPlatform { Surfaceless, DefaultPbuffer };

class EglContext {
 public:
  // Fails with ErrorKind::Unsupported and a message starting "no EGL device is available" when
  // neither platform gives an OpenGL 3.3 core context; the message lists what each attempt said.
  [[nodiscard]] static Result<EglContext> create();

  EglContext(EglContext&&) noexcept;
  EglContext& operator=(EglContext&&) noexcept;
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;
  ~EglContext();

  [[nodiscard]] Result<void> makeCurrent() const;
  [[nodiscard]] EglPlatform platform() const;
  [[nodiscard]] std::string description() const;  // "EGL 1.5 (Mesa Project), surfaceless"

 private:
  struct Impl;
  explicit EglContext(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

struct OffscreenOptions {
  // MSAA samples wanted; clamped to GL_MAX_SAMPLES; 0 or 1 = no MSAA. None by default: lines and
  // markers are antialiased in their fragment shaders, so MSAA only smooths polygon-fill and
  // rotated-map edges, at a large cost per frame on llvmpipe (docs/rendering.md).
  int samples = 0;
  RendererOptions renderer;
};

// Where the last render() spent its time (wall clock, ms), for benchmarks.
struct RenderTimings {
  double drawMs = 0.0;      // Renderer::draw: CPU geometry (DrawStats::buildMs) and GL submission
  double rasterMs = 0.0;    // waiting for the GL to finish drawing (llvmpipe rasterises here)
  double resolveMs = 0.0;   // MSAA resolve blit (0 without MSAA)
  double readbackMs = 0.0;  // glReadPixels and flipping the rows top-down
};

class OffscreenRenderer {
 public:
  [[nodiscard]] static Result<OffscreenRenderer> create(OffscreenOptions options = {});

  OffscreenRenderer(OffscreenRenderer&&) noexcept;
  OffscreenRenderer& operator=(OffscreenRenderer&&) noexcept;
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;
  ~OffscreenRenderer();

  // Refuses a size of 0 or above kMaxImageSide (or the driver's renderbuffer limit) before
  // allocating. The FBO is kept for the next call of the same size.
  [[nodiscard]] Result<RgbaImage> render(const Scene& scene, int width, int height);

  [[nodiscard]] int samples() const;  // MSAA samples in use (0 = none)
  [[nodiscard]] const GlInfo& glInfo() const;
  [[nodiscard]] const DrawStats& lastStats() const;
  [[nodiscard]] const RenderTimings& lastTimings() const;
  [[nodiscard]] const EglContext& context() const;

 private:
  struct Impl;
  explicit OffscreenRenderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace hyposcope::render
