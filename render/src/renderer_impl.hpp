// Renderer::Impl, shared by renderer.cpp (the draw passes) and renderer_resources.cpp (shaders,
// vertex arrays, textures and the per-layer line buffers). Private to the render library.
#pragma once

#include "hyposcope/render/renderer.hpp"

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "draw_lists.hpp"
#include "glyph_atlas.hpp"
#include "gl.hpp"
#include "hyposcope/render/coverage_mask.hpp"

namespace hyposcope::render::detail {


struct CachedTexture {
  std::shared_ptr<const CostMap> map;  // held, so the pointer cannot be reused by another map
  ColorMap colorMap;
  float opacity = 1.0f;
  GLuint texture = 0;
  bool used = false;
};

// A polyline layer's segment records in a GPU buffer, in world units around `origin`. Keyed by
// the layer's content id, so the same layer drawn again (next frame, another panel, a copied
// scene) costs no CPU work and no upload; pan and zoom only change uniforms.
struct CachedLines {
  std::uint64_t contentId = 0;
  Point2 origin;
  GLuint buffer = 0;
  std::size_t bytes = 0;  // the buffer's size
  std::size_t count = 0;
  bool used = false;
};

// A buffer of a layer that left the scene, kept until the end of the frame for a new layer to
// reuse: refilling existing storage costs no allocation or first touch (docs/rendering.md).
struct SpareBuffer {
  GLuint buffer = 0;
  std::size_t bytes = 0;
};

// A coverage mask (coverage_mask.hpp) in a texture, for one run of tree or node layers, drawn
// with one transform relative to the mask's pixels. Reused whole while the same layers (by
// content id) are drawn; when only some changed, the layers that stayed are kept rasterised as
// `stable` and only the others are rasterised over it: stepping through a search changes the
// newest block of nodes, so a step costs that block, not the whole tree (docs/rendering.md).
struct CachedMask {
  std::vector<std::uint64_t> contentIds;  // the run's layers, in order, as last drawn
  std::vector<std::uint64_t> stableIds;   // sorted: the layers rasterised into `stable`
  std::vector<float> stable;              // their transmittance, one factor per pixel
  double scale = 0.0, offsetX = 0.0, offsetY = 0.0;  // the transform, relative to the mask's top-left
  int width = 0, height = 0;
  render::MaskStyle style;
  render::CoverageMask::Box box;  // the covered part, in the mask's pixels: what the texture holds
  GLuint texture = 0;
  bool used = false;  // drawn in this frame
  [[nodiscard]] bool sameView(const CachedMask& o) const {
    return scale == o.scale && offsetX == o.offsetX && offsetY == o.offsetY && width == o.width &&
           height == o.height && style == o.style;
  }
};

class Stopwatch {
 public:
  [[nodiscard]] double ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

inline void floatAttrib(GLuint loc, GLint n, GLsizei stride, std::size_t offset, bool instanced) {
  glEnableVertexAttribArray(loc);
  glVertexAttribPointer(loc, n, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offset));
  glVertexAttribDivisor(loc, instanced ? 1 : 0);
}
inline void colorAttrib(GLuint loc, GLsizei stride, std::size_t offset, bool instanced) {
  glEnableVertexAttribArray(loc);
  glVertexAttribPointer(loc, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, reinterpret_cast<const void*>(offset));
  glVertexAttribDivisor(loc, instanced ? 1 : 0);
}

inline GLuint staticBuffer(const std::vector<float>& data) {
  GLuint b = 0;
  glGenBuffers(1, &b);
  glBindBuffer(GL_ARRAY_BUFFER, b);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
  return b;
}

template <class T>
inline void upload(GLuint vbo, const std::vector<T>& v) {
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(T)), v.data(), GL_STREAM_DRAW);
}

}  // namespace hyposcope::render::detail

namespace hyposcope::render {

using detail::CachedLines;
using detail::CachedMask;
using detail::CachedTexture;
using render::CoverageMask;
using detail::SpareBuffer;

struct Renderer::Impl {
  RendererOptions options;
  GlInfo info;
  DrawStats stats;
  GLuint lineProg = 0, lineQuadProg = 0, markerProg = 0, triProg = 0, imageProg = 0, glyphProg = 0;
  struct LineUniforms {
    GLint framebuffer = -1, origin = -1, scale = -1, dash = -1;
  } lineU, lineQuadU;
  GLint markerFb = -1, triFb = -1, imageFb = -1, imageTex = -1, glyphFb = -1, glyphAtlas = -1;
  GLuint lineVao = 0, markerVao = 0, triVao = 0, imageVao = 0, glyphVao = 0;
  GLuint markerCorners = 0, glyphCorners = 0;
  GLuint lineVbo = 0, markerVbo = 0, triVbo = 0, imageVbo = 0, glyphVbo = 0;
  std::vector<CachedTexture> textures;
  std::vector<CachedLines> lineCache;
  std::vector<SpareBuffer> spareBuffers;
  std::vector<CachedMask> masks;
  struct SpareTexture {
    GLuint texture = 0;
    int width = 0, height = 0;
  };
  std::vector<SpareTexture> spareMaskTextures;  // of masks the last frame did not draw
  CoverageMask coverageMask;         // scratch for building masks
  std::vector<std::uint8_t> maskPixels;
  std::vector<float> maskTransmit;
  // Scratch arrays, reused across layers and frames.
  std::vector<SegmentRecord> segs;  // pixel-space overlay segments
  std::vector<SegmentRecord> segsTwice;  // the same, each record twice (the layout drawRecords reads)
  std::vector<MarkerInstance> markers;
  std::vector<TriVertex> tris;
  // Text, one batch per font size: its atlas, the atlas's texture and the glyphs waiting to draw.
  struct TextBatch {
    GlyphAtlas atlas;
    GLuint texture = 0;
    std::vector<GlyphInstance> glyphs;
  };
  std::vector<std::unique_ptr<TextBatch>> text;
  std::vector<PlacedGlyph> placed;  // scratch

  ~Impl() {
    for (GLuint p : {lineProg, lineQuadProg, markerProg, triProg, imageProg, glyphProg})
      if (p) glDeleteProgram(p);
    const GLuint vaos[] = {lineVao, markerVao, triVao, imageVao, glyphVao};
    glDeleteVertexArrays(5, vaos);
    const GLuint bufs[] = {markerCorners, glyphCorners, lineVbo, markerVbo, triVbo, imageVbo, glyphVbo};
    glDeleteBuffers(7, bufs);
    for (const auto& b : text) glDeleteTextures(1, &b->texture);
    for (const CachedTexture& t : textures) glDeleteTextures(1, &t.texture);
    for (const CachedLines& c : lineCache) glDeleteBuffers(1, &c.buffer);
    for (const SpareBuffer& b : spareBuffers) glDeleteBuffers(1, &b.buffer);
    for (const CachedMask& m : masks) glDeleteTextures(1, &m.texture);
    for (const SpareTexture& s : spareMaskTextures) glDeleteTextures(1, &s.texture);
  }

  Result<void> init();
  Result<GLuint> texture(const ImageLayer& l);
  // Before drawing: line buffers of layers the scene no longer has become spares.
  void retireLineBuffers(const Scene& scene);
  const CachedLines& cachedLines(const PolylineLayer& l);
  void setFramebuffer(float w, float h);
  // Draws count records from buffer. constColor / constHalfWidth replace the records' own
  // colour / half width (then the attribute arrays stay off); maxHalfWidth sizes the GL lines.
  void drawRecords(GLuint buffer, std::size_t count, std::array<double, 2> originPx, std::array<float, 2> scale,
                   const Dash* dash, std::optional<Rgba> constColor, std::optional<float> constHalfWidth,
                   float maxHalfWidth);
  void drawSegments(const Dash* dash);
  void drawMarkers();
  void drawTriangles();
  TextBatch& textBatch(float sizePx);
  void appendText(std::string_view utf8, std::array<double, 2> topLeft, float sizePx, Rgba color);
  void drawGlyphs();
  Result<void> drawLayer(const Layer& layer, const ViewTransform& t);
  // Draws layers[first..] that form one run of layers of one MaskStyle through a coverage mask
  // over the panel's pixels; returns the index after the run.
  std::size_t drawMaskRun(const std::vector<Layer>& layers, std::size_t first, const ViewTransform& t,
                          const std::array<int, 4>& rect);
  void releaseUnusedMasks();
  void drawOverlay(const Scene& scene, const Panel& panel, const PanelLayout& pl);
  void drawLegend(const Scene& scene, const std::vector<PanelLayout>& panels);
};

}  // namespace hyposcope::render
