// An off-screen target the map and compare windows draw a Scene into with the shared renderer
// (render/renderer.hpp): an FBO with a colour texture, shown in a window by a blit into the
// window's framebuffer. The same target at another size serves PNG export, read back with
// glReadPixels.
#pragma once

#include <cstdint>

#include "hyposcope/base/result.hpp"
#include "hyposcope/render/renderer.hpp"
#include "hyposcope/world/png_codec.hpp"

struct ImDrawList;
struct ImDrawCmd;

namespace hyposcope::viewer {

class MapCanvas {
 public:
  MapCanvas() = default;
  MapCanvas(const MapCanvas&) = delete;
  MapCanvas& operator=(const MapCanvas&) = delete;
  ~MapCanvas();

  // Draws the scene into the canvas at width x height (reallocated when the size changes).
  [[nodiscard]] Result<void> draw(render::Renderer& renderer, const Scene& scene, int width, int height);
  // An ImGui item of width x height at the cursor showing the canvas (stretched when the canvas is
  // smaller). It is copied into the framebuffer when ImGui's frame is drawn, in the window's draw
  // order: on llvmpipe a blended, textured window-sized quad costs a frame about 16 ms, the copy
  // a fraction of it (docs/viewer.md). Nothing is shown before the first draw.
  void show(float width, float height);
  // The GL texture name (0 before the first draw).
  [[nodiscard]] std::uint32_t texture() const { return texture_; }
  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  // The last drawing as an image, top row first.
  [[nodiscard]] RgbaImage read() const;

 private:
  void release();
  // What the draw callback copies, and where (framebuffer pixels, y up).
  struct Blit {
    std::uint32_t framebuffer = 0;
    int srcWidth = 0, srcHeight = 0;
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    float scaleX = 1.0f, scaleY = 1.0f;  // display to framebuffer, for the clip rectangle
    int framebufferHeight = 0;
  };
  static void blitCallback(const ImDrawList* list, const ImDrawCmd* cmd);
  Blit blit_;
  std::uint32_t framebuffer_ = 0;
  std::uint32_t texture_ = 0;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace hyposcope::viewer
