#include "map_canvas.hpp"

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
#include <imgui.h>

#include <cstring>
#include <vector>

namespace hyposcope::viewer {

MapCanvas::~MapCanvas() { release(); }

void MapCanvas::release() {
  if (framebuffer_ != 0) glDeleteFramebuffers(1, &framebuffer_);
  if (texture_ != 0) glDeleteTextures(1, &texture_);
  framebuffer_ = texture_ = 0;
  width_ = height_ = 0;
}

void MapCanvas::show(float width, float height) {
  const ImVec2 at = ImGui::GetCursorScreenPos();
  ImGui::Dummy(ImVec2(width, height));
  if (framebuffer_ == 0) return;
  const ImGuiIO& io = ImGui::GetIO();
  const float sx = io.DisplayFramebufferScale.x, sy = io.DisplayFramebufferScale.y;
  const int fbHeight = static_cast<int>(io.DisplaySize.y * sy);
  blit_ = Blit{framebuffer_, width_, height_,
               static_cast<int>(at.x * sx), fbHeight - static_cast<int>((at.y + height) * sy),
               static_cast<int>((at.x + width) * sx), fbHeight - static_cast<int>(at.y * sy), sx, sy, fbHeight};
  ImDrawList* list = ImGui::GetWindowDrawList();
  list->AddCallback(&MapCanvas::blitCallback, &blit_);
  list->AddCallback(ImDrawCallback_ResetRenderState, nullptr);
}

void MapCanvas::blitCallback(const ImDrawList* /*list*/, const ImDrawCmd* cmd) {
  const auto& b = *static_cast<const Blit*>(cmd->UserCallbackData);
  GLint readBefore = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readBefore);
  // Clipped like the window's other content (another window on top is drawn after this).
  const ImVec4 c = cmd->ClipRect;
  glEnable(GL_SCISSOR_TEST);
  glScissor(static_cast<GLint>(c.x * b.scaleX), static_cast<GLint>(b.framebufferHeight - c.w * b.scaleY),
            static_cast<GLsizei>((c.z - c.x) * b.scaleX), static_cast<GLsizei>((c.w - c.y) * b.scaleY));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, b.framebuffer);
  const bool same = b.srcWidth == b.x1 - b.x0 && b.srcHeight == b.y1 - b.y0;
  glBlitFramebuffer(0, 0, b.srcWidth, b.srcHeight, b.x0, b.y0, b.x1, b.y1, GL_COLOR_BUFFER_BIT,
                    same ? GL_NEAREST : GL_LINEAR);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(readBefore));
}

Result<void> MapCanvas::draw(render::Renderer& renderer, const Scene& scene, int width, int height) {
  if (auto ok = checkImageSize(width, height); !ok) return ok;
  if (width != width_ || height != height_ || framebuffer_ == 0) {
    release();
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    // Linear: a canvas drawn smaller while the event moves is shown stretched.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glBindTexture(GL_TEXTURE_2D, 0);
    glGenFramebuffers(1, &framebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      release();
      return makeError(ErrorKind::Unsupported, "the GL refused a " + std::to_string(width) + " x " +
                                                   std::to_string(height) + " framebuffer");
    }
    width_ = width;
    height_ = height;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  auto r = renderer.draw(scene, {width, height});
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return r;
}

RgbaImage MapCanvas::read() const {
  RgbaImage img;
  if (framebuffer_ == 0) return img;
  img.width = width_;
  img.height = height_;
  const std::size_t stride = static_cast<std::size_t>(width_) * 4;
  std::vector<std::uint8_t> rows(stride * height_);
  img.pixels.resize(rows.size());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  for (int y = 0; y < height_; ++y) std::memcpy(img.pixels.data() + stride * y, rows.data() + stride * (height_ - 1 - y), stride);
  return img;
}

}  // namespace hyposcope::viewer
