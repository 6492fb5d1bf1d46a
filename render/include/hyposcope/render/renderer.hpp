// The OpenGL 3.3 core renderer: draws a Scene into whatever framebuffer is bound, so the desktop
// viewer (a window's default framebuffer) and the off-screen path (an FBO, offscreen.hpp) share
// it. It places everything with layoutPanels() from scene.hpp, the same transform the SVG writer
// uses, so pixel positions can be predicted from world coordinates.
//
// This header includes no GL header; GL objects live behind the pimpl.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "hyposcope/base/result.hpp"
#include "hyposcope/scene/scene.hpp"

namespace hyposcope::render {

struct FramebufferSize {
  int width = 0;
  int height = 0;
};

struct GlInfo {
  std::string version;   // GL_VERSION
  std::string renderer;  // GL_RENDERER
  int maxSamples = 0;    // GL_MAX_SAMPLES
  int maxTextureSize = 0;
  int maxRenderbufferSize = 0;
  float maxLineWidth = 1.0f;  // widest GL line the context draws (1 in forward-compatible contexts)
};

// How thick lines reach the rasteriser. Both give the same pixels (a fragment shader computes
// each pixel's coverage); they differ in speed: on llvmpipe a wide GL line is one primitive where a
// quad is two triangles (docs/rendering.md has the figures).
enum class LineTechnique : std::uint8_t {
  Auto,       // wide GL lines when the context draws them that wide, quads otherwise
  WideLines,  // always wide GL lines (tests; wider than GlInfo::maxLineWidth they get clipped)
  Quads,      // always instanced triangle-strip quads (tests; drivers without wide lines)
};

struct RendererOptions {
  LineTechnique lines = LineTechnique::Auto;
  // Search trees (polyline layers of LayerRole::Tree, solid, one colour, at most 2 px wide) and
  // node markers (point layers of LayerRole::Nodes whose markers share one colour and a square or
  // round shape at most 3 px across the radius) drawn through coverage masks computed on the CPU
  // and cached, instead of as GL primitives: on a CPU rasteriser far cheaper for 10^5 of them
  // (docs/rendering.md). false draws them as GL primitives like every other layer.
  bool treeMasks = true;
};

// What the last draw() sent to the GPU (tests and benchmarks read it).
struct DrawStats {
  std::size_t segments = 0;   // thick-line segments (instances)
  std::size_t markers = 0;
  std::size_t triangles = 0;  // polygon fills, legend and frames
  std::size_t glyphs = 0;
  std::size_t images = 0;
  std::size_t textureUploads = 0;  // maps colourised and uploaded (cached maps cost nothing)
  std::size_t lineBuffersBuilt = 0;   // polyline layers turned into GPU buffers in this draw
  std::size_t lineBuffersReused = 0;  // polyline layers drawn from a buffer an earlier draw built
  std::size_t lineBuffersRecycled = 0;  // of those built: into the buffer of a layer that left
  double buildMs = 0.0;  // CPU time building segment records, markers, polygons and labels
  std::size_t treeMasksBuilt = 0;   // tree masks rasterised in this draw
  std::size_t treeMasksReused = 0;  // tree masks drawn from the texture an earlier draw made
  std::size_t treeSegments = 0;     // segments rasterised into tree masks
  std::size_t treeMarkers = 0;      // markers rasterised into node masks
  double treeMaskMs = 0.0;          // CPU time rasterising tree masks
};

class Renderer {
 public:
  // Needs an OpenGL >= 3.3 core context current on this thread; compiles the shaders and creates
  // the buffers and the font texture in it. The renderer must be used and destroyed with that
  // context current.
  [[nodiscard]] static Result<Renderer> create(RendererOptions options = {});

  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;
  ~Renderer();

  // Clears to scene.background and draws every panel, then the legend, into the bound framebuffer
  // of the given size (the viewport is set to it). Fails for a size outside 1..kMaxImageSide, a
  // map larger than the GL texture limit, or a GL error.
  //
  // Map textures are cached per CostMap object (the shared_ptr in the ImageLayer) and colour map;
  // polyline layers' segment buffers per PolylineLayer::contentId() (in world units, so a new
  // view transform reuses them). Entries not drawn in a frame are released. Treat a shared map as
  // immutable: to change a map, put a new one in the layer.
  [[nodiscard]] Result<void> draw(const Scene& scene, FramebufferSize size);

  [[nodiscard]] const GlInfo& glInfo() const;
  [[nodiscard]] const DrawStats& lastStats() const;

 private:
  struct Impl;
  explicit Renderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace hyposcope::render
