#include "hyposcope/overloaded.hpp"
#include "hyposcope/render/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <variant>
#include <vector>

#include "draw_lists.hpp"
#include "font5x7.hpp"
#include "gl.hpp"
#include "shaders.hpp"

namespace hyposcope::render {
namespace {

struct CachedTexture {
  std::shared_ptr<const CostMap> map;  // held, so the pointer cannot be reused by another map
  ColorMap colorMap;
  float opacity = 1.0f;
  GLuint texture = 0;
  bool used = false;
};

void floatAttrib(GLuint loc, GLint n, GLsizei stride, std::size_t offset, bool instanced) {
  glEnableVertexAttribArray(loc);
  glVertexAttribPointer(loc, n, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offset));
  glVertexAttribDivisor(loc, instanced ? 1 : 0);
}
void colorAttrib(GLuint loc, GLsizei stride, std::size_t offset, bool instanced) {
  glEnableVertexAttribArray(loc);
  glVertexAttribPointer(loc, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, reinterpret_cast<const void*>(offset));
  glVertexAttribDivisor(loc, instanced ? 1 : 0);
}

GLuint staticBuffer(const std::vector<float>& data) {
  GLuint b = 0;
  glGenBuffers(1, &b);
  glBindBuffer(GL_ARRAY_BUFFER, b);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
  return b;
}

template <class T>
void upload(GLuint vbo, const std::vector<T>& v) {
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(T)), v.data(), GL_STREAM_DRAW);
}

// A 1-px outline on pixel centres covers whole pixels instead of smearing over two rows.
PixelRect crisp(const PixelRect& r) {
  const double x0 = std::floor(r.x) + 0.5, y0 = std::floor(r.y) + 0.5;
  const double x1 = std::floor(r.x + r.width) - 0.5, y1 = std::floor(r.y + r.height) - 0.5;
  return {x0, y0, std::max(0.0, x1 - x0), std::max(0.0, y1 - y0)};
}

}  // namespace

struct Renderer::Impl {
  GlInfo info;
  DrawStats stats;
  GLuint segProg = 0, markerProg = 0, triProg = 0, imageProg = 0, glyphProg = 0;
  GLint segFb = -1, segDash = -1, markerFb = -1, triFb = -1, imageFb = -1, imageTex = -1, glyphFb = -1, glyphAtlas = -1;
  GLuint segVao = 0, markerVao = 0, triVao = 0, imageVao = 0, glyphVao = 0;
  GLuint segIndices = 0, markerCorners = 0, glyphCorners = 0;
  GLuint segVbo = 0, markerVbo = 0, triVbo = 0, imageVbo = 0, glyphVbo = 0;
  GLuint fontTexture = 0;
  std::vector<CachedTexture> textures;
  // Scratch arrays, reused across layers and frames.
  std::vector<SegmentInstance> segs;
  std::vector<LineVertex> lineVertices;
  std::size_t indexedSegments = 0;  // quads the index buffer covers
  std::vector<MarkerInstance> markers;
  std::vector<TriVertex> tris;
  std::vector<GlyphInstance> glyphs;

  ~Impl() {
    for (GLuint p : {segProg, markerProg, triProg, imageProg, glyphProg})
      if (p) glDeleteProgram(p);
    const GLuint vaos[] = {segVao, markerVao, triVao, imageVao, glyphVao};
    glDeleteVertexArrays(5, vaos);
    const GLuint bufs[] = {segIndices, markerCorners, glyphCorners, segVbo, markerVbo, triVbo, imageVbo, glyphVbo};
    glDeleteBuffers(8, bufs);
    if (fontTexture) glDeleteTextures(1, &fontTexture);
    for (const CachedTexture& t : textures) glDeleteTextures(1, &t.texture);
  }

  Result<void> init();
  Result<GLuint> texture(const ImageLayer& l);
  void setFramebuffer(float w, float h);
  void drawSegments(const Dash* dash);
  void drawMarkers();
  void drawTriangles();
  void drawGlyphs();
  Result<void> drawLayer(const Layer& layer, const ViewTransform& t);
  void drawOverlay(const Scene& scene, const Panel& panel, const PanelLayout& pl);
  void drawLegend(const Scene& scene, const std::vector<PanelLayout>& panels);
};

Result<void> Renderer::Impl::init() {
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  if (!version) return makeError(ErrorKind::Unsupported, "no current OpenGL context");
  info.version = version;
  info.renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  if (major * 10 + minor < 33) return makeError(ErrorKind::Unsupported, "OpenGL 3.3 needed, context is " + info.version);
  glGetIntegerv(GL_MAX_SAMPLES, &info.maxSamples);
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &info.maxTextureSize);
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &info.maxRenderbufferSize);

  struct P { GLuint* prog; const char* name; const char* vs; const char* fs; };
  for (const P& p : {P{&segProg, "segment", kSegmentVs, kSegmentFs}, P{&markerProg, "marker", kMarkerVs, kMarkerFs},
                     P{&triProg, "triangle", kTriangleVs, kTriangleFs}, P{&imageProg, "image", kImageVs, kImageFs},
                     P{&glyphProg, "glyph", kGlyphVs, kGlyphFs}}) {
    auto prog = buildProgram(p.name, p.vs, p.fs);
    if (!prog) return prog.error();
    *p.prog = *prog;
  }
  segFb = glGetUniformLocation(segProg, "uFramebuffer");
  segDash = glGetUniformLocation(segProg, "uDash");
  markerFb = glGetUniformLocation(markerProg, "uFramebuffer");
  triFb = glGetUniformLocation(triProg, "uFramebuffer");
  imageFb = glGetUniformLocation(imageProg, "uFramebuffer");
  imageTex = glGetUniformLocation(imageProg, "uImage");
  glyphFb = glGetUniformLocation(glyphProg, "uFramebuffer");
  glyphAtlas = glGetUniformLocation(glyphProg, "uAtlas");

  GLuint vaos[5];
  glGenVertexArrays(5, vaos);
  segVao = vaos[0], markerVao = vaos[1], triVao = vaos[2], imageVao = vaos[3], glyphVao = vaos[4];
  GLuint bufs[5];
  glGenBuffers(5, bufs);
  segVbo = bufs[0], markerVbo = bufs[1], triVbo = bufs[2], imageVbo = bufs[3], glyphVbo = bufs[4];

  glBindVertexArray(segVao);
  glGenBuffers(1, &segIndices);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, segIndices);  // recorded in the VAO
  glBindBuffer(GL_ARRAY_BUFFER, segVbo);
  floatAttrib(0, 2, sizeof(LineVertex), 0, false);
  floatAttrib(1, 1, sizeof(LineVertex), offsetof(LineVertex, dist), false);
  colorAttrib(2, sizeof(LineVertex), offsetof(LineVertex, color), false);

  glBindVertexArray(markerVao);
  markerCorners = staticBuffer({-1, -1, 1, -1, -1, 1, 1, 1});
  floatAttrib(0, 2, 0, 0, false);
  glBindBuffer(GL_ARRAY_BUFFER, markerVbo);
  floatAttrib(1, 4, sizeof(MarkerInstance), 0, true);
  colorAttrib(2, sizeof(MarkerInstance), offsetof(MarkerInstance, fill), true);
  colorAttrib(3, sizeof(MarkerInstance), offsetof(MarkerInstance, outline), true);
  floatAttrib(4, 1, sizeof(MarkerInstance), offsetof(MarkerInstance, shape), true);

  glBindVertexArray(triVao);
  glBindBuffer(GL_ARRAY_BUFFER, triVbo);
  floatAttrib(0, 2, sizeof(TriVertex), 0, false);
  colorAttrib(1, sizeof(TriVertex), offsetof(TriVertex, color), false);

  glBindVertexArray(imageVao);
  glBindBuffer(GL_ARRAY_BUFFER, imageVbo);
  floatAttrib(0, 2, sizeof(TexVertex), 0, false);
  floatAttrib(1, 2, sizeof(TexVertex), offsetof(TexVertex, u), false);

  glBindVertexArray(glyphVao);
  glyphCorners = staticBuffer({0, 0, 1, 0, 0, 1, 1, 1});
  floatAttrib(0, 2, 0, 0, false);
  glBindBuffer(GL_ARRAY_BUFFER, glyphVbo);
  floatAttrib(1, 4, sizeof(GlyphInstance), 0, true);
  colorAttrib(2, sizeof(GlyphInstance), offsetof(GlyphInstance, color), true);
  glBindVertexArray(0);

  const std::vector<std::uint8_t> atlas = buildFontAtlas();
  glGenTextures(1, &fontTexture);
  glBindTexture(GL_TEXTURE_2D, fontTexture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, kGlyphCount * kGlyphCellW, kGlyphCellH, 0, GL_RED, GL_UNSIGNED_BYTE, atlas.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);

  if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
    return makeError(ErrorKind::Unsupported, "renderer setup failed: " + glErrorName(e));
  }
  return {};
}

Result<GLuint> Renderer::Impl::texture(const ImageLayer& l) {
  for (CachedTexture& t : textures) {
    if (t.map == l.map && t.colorMap == l.colorMap && t.opacity == l.opacity) {
      t.used = true;
      return t.texture;
    }
  }
  const CostMap& m = *l.map;
  if (m.width() > info.maxTextureSize || m.height() > info.maxTextureSize) {
    return makeError(ErrorKind::TooLarge, "map of " + std::to_string(m.width()) + "x" + std::to_string(m.height()) +
                                              " cells exceeds the GL texture limit of " +
                                              std::to_string(info.maxTextureSize));
  }
  const RgbaImage img = colorizeCostMap(m, l.colorMap, l.opacity);
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img.width, img.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.pixels.data());
  // Nearest: a cell is a crisp square, as in the paper's figures.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  textures.push_back({l.map, l.colorMap, l.opacity, tex, true});
  ++stats.textureUploads;
  return tex;
}

void Renderer::Impl::setFramebuffer(float w, float h) {
  for (auto [prog, loc] : {std::pair{segProg, segFb}, {markerProg, markerFb}, {triProg, triFb},
                           {imageProg, imageFb}, {glyphProg, glyphFb}}) {
    glUseProgram(prog);
    glUniform2f(loc, w, h);
  }
}

void Renderer::Impl::drawSegments(const Dash* dash) {
  if (segs.empty()) return;
  glUseProgram(segProg);
  glUniform2f(segDash, dash ? dash->onPx : 0.0f, dash ? dash->offPx : 0.0f);
  glBindVertexArray(segVao);
  if (segs.size() > indexedSegments) {  // grow the shared quad index pattern (never shrinks)
    const std::size_t n = std::max(segs.size(), 2 * indexedSegments);
    std::vector<std::uint32_t> idx(n * 6);
    for (std::size_t k = 0; k < n; ++k) {
      const auto b = static_cast<std::uint32_t>(4 * k);
      const std::uint32_t q[6] = {b, b + 1, b + 2, b + 2, b + 1, b + 3};
      std::copy(q, q + 6, idx.begin() + static_cast<std::ptrdiff_t>(6 * k));
    }
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(idx.size() * sizeof(std::uint32_t)), idx.data(),
                 GL_STATIC_DRAW);
    indexedSegments = n;
  }
  expandSegments(segs, lineVertices);
  upload(segVbo, lineVertices);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(segs.size() * 6), GL_UNSIGNED_INT, nullptr);
  stats.segments += segs.size();
  segs.clear();
}

void Renderer::Impl::drawMarkers() {
  if (markers.empty()) return;
  glUseProgram(markerProg);
  glBindVertexArray(markerVao);
  upload(markerVbo, markers);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(markers.size()));
  stats.markers += markers.size();
  markers.clear();
}

void Renderer::Impl::drawTriangles() {
  if (tris.empty()) return;
  glUseProgram(triProg);
  glBindVertexArray(triVao);
  upload(triVbo, tris);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(tris.size()));
  stats.triangles += tris.size() / 3;
  tris.clear();
}

void Renderer::Impl::drawGlyphs() {
  if (glyphs.empty()) return;
  glUseProgram(glyphProg);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, fontTexture);
  glUniform1i(glyphAtlas, 0);
  glBindVertexArray(glyphVao);
  upload(glyphVbo, glyphs);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(glyphs.size()));
  stats.glyphs += glyphs.size();
  glyphs.clear();
}

Result<void> Renderer::Impl::drawLayer(const Layer& layer, const ViewTransform& t) {
  Result<void> result;
  std::visit(Overloaded{
                 [&](const ImageLayer& l) {
                   if (!l.map || l.map->empty()) return;
                   auto tex = texture(l);
                   if (!tex) {
                     result = tex.error();
                     return;
                   }
                   const auto quad = imageQuad(*l.map, t);
                   glUseProgram(imageProg);
                   glActiveTexture(GL_TEXTURE0);
                   glBindTexture(GL_TEXTURE_2D, *tex);
                   glUniform1i(imageTex, 0);
                   glBindVertexArray(imageVao);
                   glBindBuffer(GL_ARRAY_BUFFER, imageVbo);
                   glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad.data(), GL_STREAM_DRAW);
                   glDrawArrays(GL_TRIANGLES, 0, 6);
                   ++stats.images;
                 },
                 [&](const PolylineLayer& l) {
                   appendPolylines(l, t, segs);
                   drawSegments(l.style.dash ? &*l.style.dash : nullptr);
                 },
                 [&](const PointLayer& l) {
                   appendMarkers(l, t, markers);
                   drawMarkers();
                 },
                 [&](const PolygonLayer& l) {
                   appendPolygonFills(l, t, tris);
                   drawTriangles();
                   appendPolygonOutlines(l, t, segs);
                   drawSegments(nullptr);
                 },
                 [&](const TextLayer& l) {
                   appendLabels(l, t, glyphs);
                   drawGlyphs();
                 },
             },
             layer.content);
  return result;
}

void Renderer::Impl::drawOverlay(const Scene& scene, const Panel& panel, const PanelLayout& pl) {
  constexpr Rgba kBlack{0, 0, 0, 255};
  appendRectOutline(crisp(pl.viewport), 1.0f, {68, 68, 68, 255}, segs);
  if (!panel.title.empty()) {
    const double w = textWidthPx(panel.title, scene.layout.textPx);
    appendText(panel.title,
               {pl.title.x + (pl.title.width - w) / 2, pl.title.y + (pl.title.height - textHeightPx(scene.layout.textPx)) / 2},
               scene.layout.textPx, kBlack, glyphs);
  }
  if (panel.scaleBar) {
    const ScaleBarLayout sb = scaleBarLayout(pl);
    appendSegment({sb.from[0], sb.from[1] - 4}, sb.from, 2.0f, kBlack, segs);
    appendSegment(sb.from, sb.to, 2.0f, kBlack, segs);
    appendSegment(sb.to, {sb.to[0], sb.to[1] - 4}, 2.0f, kBlack, segs);
    appendText(sb.label, {sb.from[0], sb.from[1] - 6 - textHeightPx(scene.layout.textPx)}, scene.layout.textPx, kBlack, glyphs);
  }
  drawSegments(nullptr);
  drawGlyphs();
}

void Renderer::Impl::drawLegend(const Scene& scene, const std::vector<PanelLayout>& panels) {
  const auto lay = legendLayout(scene, panels);
  if (!lay) return;
  constexpr Rgba kBorder{68, 68, 68, 255};
  appendRect(lay->box, {255, 255, 255, 230}, tris);
  drawTriangles();
  appendRectOutline(crisp(lay->box), 1.0f, kBorder, segs);
  for (std::size_t i = 0; i < lay->rows.size(); ++i) {
    const LegendEntry& e = scene.legend.entries[i];
    const PixelRect& sw = lay->rows[i].swatch;
    const double cy = sw.y + sw.height / 2;
    switch (e.kind) {
      case LegendKind::Line: appendSegment({sw.x, cy}, {sw.x + sw.width, cy}, 3.0f, e.color, segs); break;
      case LegendKind::Marker: {
        Marker m;
        m.radiusPx = static_cast<float>(sw.height / 2 - 1);
        m.color = e.color;
        appendMarker({sw.x + sw.width / 2, cy}, m, markers);
        break;
      }
      case LegendKind::Patch:
        appendRect(sw, e.color, tris);
        appendRectOutline(sw, 1.0f, kBorder, segs);
        break;
    }
    appendText(e.label, lay->rows[i].textTopLeft, scene.layout.textPx, {0, 0, 0, 255}, glyphs);
  }
  drawTriangles();
  drawSegments(nullptr);
  drawMarkers();
  drawGlyphs();
}

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;
Renderer::~Renderer() = default;

Result<Renderer> Renderer::create() {
  auto impl = std::make_unique<Impl>();
  if (auto r = impl->init(); !r) return r.error();
  return Renderer(std::move(impl));
}

const GlInfo& Renderer::glInfo() const { return impl_->info; }
const DrawStats& Renderer::lastStats() const { return impl_->stats; }

Result<void> Renderer::draw(const Scene& scene, FramebufferSize size) {
  if (auto ok = checkImageSize(size.width, size.height); !ok) return ok.error();
  Impl& d = *impl_;
  d.stats = {};
  while (glGetError() != GL_NO_ERROR) {
  }
  glViewport(0, 0, size.width, size.height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glClearColor(scene.background.r / 255.0f, scene.background.g / 255.0f, scene.background.b / 255.0f,
               scene.background.a / 255.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  d.setFramebuffer(static_cast<float>(size.width), static_cast<float>(size.height));
  for (CachedTexture& t : d.textures) t.used = false;

  const auto layouts = layoutPanels(scene, size.width, size.height);
  Result<void> result;
  for (std::size_t i = 0; i < layouts.size() && result.ok(); ++i) {
    const PixelRect& vp = layouts[i].viewport;
    // Pixels whose centres lie inside the viewport; GL's scissor origin is the bottom-left.
    const int x0 = static_cast<int>(std::floor(vp.x + 0.5)), x1 = static_cast<int>(std::floor(vp.x + vp.width + 0.5));
    const int y0 = static_cast<int>(std::floor(vp.y + 0.5)), y1 = static_cast<int>(std::floor(vp.y + vp.height + 0.5));
    glEnable(GL_SCISSOR_TEST);
    glScissor(x0, size.height - y1, std::max(0, x1 - x0), std::max(0, y1 - y0));
    for (const Layer& layer : scene.panels[i].layers) {
      if (!layer.visible) continue;
      result = d.drawLayer(layer, layouts[i].transform);
      if (!result) break;
    }
    glDisable(GL_SCISSOR_TEST);
    if (result) d.drawOverlay(scene, scene.panels[i], layouts[i]);
  }
  if (result) d.drawLegend(scene, layouts);
  glBindVertexArray(0);
  glUseProgram(0);

  for (std::size_t i = d.textures.size(); i-- > 0;) {
    if (d.textures[i].used) continue;
    glDeleteTextures(1, &d.textures[i].texture);
    d.textures.erase(d.textures.begin() + static_cast<std::ptrdiff_t>(i));
  }
  if (!result) return result;
  if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
    return makeError(e == GL_OUT_OF_MEMORY ? ErrorKind::TooLarge : ErrorKind::Invalid,
                     "drawing the scene raised " + glErrorName(e));
  }
  return {};
}

}  // namespace hyposcope::render
