#include "hyposcope/render/offscreen.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <optional>

#include "gl.hpp"
#include "shaders.hpp"

namespace hyposcope::render {

struct OffscreenRenderer::Impl {
  EglContext context;
  std::optional<Renderer> renderer;
  int wantedSamples = 4;
  int samples = 0;  // in use for the current FBO
  int width = 0, height = 0;
  RenderTimings timings;
  GLuint drawFbo = 0, drawRb = 0;        // multisampled when samples > 0, else the only target
  GLuint resolveFbo = 0, resolveRb = 0;  // single-sampled copy to read from (MSAA only)

  explicit Impl(EglContext c) : context(std::move(c)) {}
  ~Impl() {
    if (!context.makeCurrent()) return;  // the GL objects die with the context anyway
    releaseTargets();
    renderer.reset();
  }

  void releaseTargets() {
    const GLuint fbos[] = {drawFbo, resolveFbo};
    const GLuint rbs[] = {drawRb, resolveRb};
    glDeleteFramebuffers(2, fbos);
    glDeleteRenderbuffers(2, rbs);
    drawFbo = drawRb = resolveFbo = resolveRb = 0;
    width = height = 0;
  }

  // One colour renderbuffer in its own FBO; false when the driver rejects it.
  static bool makeTarget(int w, int h, int s, GLuint& fbo, GLuint& rb) {
    glGenFramebuffers(1, &fbo);
    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    if (s > 0) glRenderbufferStorageMultisample(GL_RENDERBUFFER, s, GL_RGBA8, w, h);
    else glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    return glGetError() == GL_NO_ERROR && glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  }

  Result<void> ensureTargets(int w, int h) {
    if (w == width && h == height && drawFbo) return {};
    releaseTargets();
    while (glGetError() != GL_NO_ERROR) {
    }
    const int s = std::min(wantedSamples > 1 ? wantedSamples : 0, renderer->glInfo().maxSamples);
    if (s > 1 && makeTarget(w, h, s, drawFbo, drawRb) && makeTarget(w, h, 0, resolveFbo, resolveRb)) {
      samples = s;
    } else {
      releaseTargets();  // no MSAA here: draw straight into a single-sampled target
      samples = 0;
      if (!makeTarget(w, h, 0, drawFbo, drawRb)) {
        const GLenum e = glGetError();
        releaseTargets();
        return makeError(ErrorKind::TooLarge, "cannot allocate a " + std::to_string(w) + "x" + std::to_string(h) +
                                                  " RGBA8 framebuffer (" + glErrorName(e) + ")");
      }
    }
    width = w;
    height = h;
    return {};
  }
};

OffscreenRenderer::OffscreenRenderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
OffscreenRenderer::OffscreenRenderer(OffscreenRenderer&&) noexcept = default;
OffscreenRenderer& OffscreenRenderer::operator=(OffscreenRenderer&&) noexcept = default;
OffscreenRenderer::~OffscreenRenderer() = default;

Result<OffscreenRenderer> OffscreenRenderer::create(OffscreenOptions options) {
  auto ctx = EglContext::create();
  if (!ctx) return ctx.error();
  auto impl = std::make_unique<Impl>(std::move(ctx).value());
  impl->wantedSamples = options.samples;
  auto r = Renderer::create(options.renderer);
  if (!r) return r.error();
  impl->renderer.emplace(std::move(r).value());
  impl->samples = std::min(options.samples > 1 ? options.samples : 0, impl->renderer->glInfo().maxSamples);
  return OffscreenRenderer(std::move(impl));
}

Result<RgbaImage> OffscreenRenderer::render(const Scene& scene, int width, int height) {
  if (auto ok = checkImageSize(width, height); !ok) return ok.error();
  Impl& d = *impl_;
  if (auto ok = d.context.makeCurrent(); !ok) return ok.error();
  const int limit = d.renderer->glInfo().maxRenderbufferSize;
  if (width > limit || height > limit) {
    return makeError(ErrorKind::TooLarge, "image size " + std::to_string(width) + "x" + std::to_string(height) +
                                              " exceeds the driver's framebuffer limit of " + std::to_string(limit));
  }
  if (auto ok = d.ensureTargets(width, height); !ok) return ok.error();

  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); };
  d.timings = {};
  auto t0 = Clock::now();
  glBindFramebuffer(GL_FRAMEBUFFER, d.drawFbo);
  if (auto ok = d.renderer->draw(scene, {width, height}); !ok) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return ok.error();
  }
  d.timings.drawMs = since(t0);
  // The pixels are read back right after, so waiting here costs nothing and splits the time.
  t0 = Clock::now();
  glFinish();
  d.timings.rasterMs = since(t0);
  GLuint readFbo = d.drawFbo;
  if (d.samples > 0) {
    t0 = Clock::now();
    glBindFramebuffer(GL_READ_FRAMEBUFFER, d.drawFbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, d.resolveFbo);
    glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glFinish();
    d.timings.resolveMs = since(t0);
    readFbo = d.resolveFbo;
  }
  t0 = Clock::now();
  RgbaImage img;
  img.width = width;
  img.height = height;
  img.pixels.resize(static_cast<std::size_t>(width) * height * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, readFbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, img.pixels.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
    return makeError(ErrorKind::Invalid, "reading the framebuffer back raised " + glErrorName(e));
  }
  // GL's row 0 is the bottom; RgbaImage's row 0 is the top.
  const std::size_t stride = static_cast<std::size_t>(width) * 4;
  std::vector<std::uint8_t> row(stride);
  for (int y = 0; y < height / 2; ++y) {
    std::uint8_t* a = img.pixels.data() + static_cast<std::size_t>(y) * stride;
    std::uint8_t* b = img.pixels.data() + static_cast<std::size_t>(height - 1 - y) * stride;
    std::memcpy(row.data(), a, stride);
    std::memcpy(a, b, stride);
    std::memcpy(b, row.data(), stride);
  }
  d.timings.readbackMs = since(t0);
  return img;
}

int OffscreenRenderer::samples() const { return impl_->samples > 0 ? impl_->samples : 0; }
const GlInfo& OffscreenRenderer::glInfo() const { return impl_->renderer->glInfo(); }
const DrawStats& OffscreenRenderer::lastStats() const { return impl_->renderer->lastStats(); }
const RenderTimings& OffscreenRenderer::lastTimings() const { return impl_->timings; }
const EglContext& OffscreenRenderer::context() const { return impl_->context; }

}  // namespace hyposcope::render
