// An off-screen target the map and compare windows draw a Scene into with the shared renderer
// (render/renderer.hpp): an FBO with a colour texture that ImGui then shows as an image. The same
// target at another size serves PNG export, read back with glReadPixels.
#pragma once

#include <cstdint>

#include "hyposcope/base/result.hpp"
#include "hyposcope/render/renderer.hpp"
#include "hyposcope/world/png_codec.hpp"

namespace hyposcope::viewer {

class MapCanvas {
 public:
  MapCanvas() = default;
  MapCanvas(const MapCanvas&) = delete;
  MapCanvas& operator=(const MapCanvas&) = delete;
  ~MapCanvas();

  // Draws the scene into the canvas at width x height (reallocated when the size changes).
  [[nodiscard]] Result<void> draw(render::Renderer& renderer, const Scene& scene, int width, int height);
  // The GL texture name to show (0 before the first draw).
  [[nodiscard]] std::uint32_t texture() const { return texture_; }
  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  // The last drawing as an image, top row first.
  [[nodiscard]] RgbaImage read() const;

 private:
  void release();
  std::uint32_t framebuffer_ = 0;
  std::uint32_t texture_ = 0;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace hyposcope::viewer
