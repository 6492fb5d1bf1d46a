#include "hyposcope/overloaded.hpp"
#include "hyposcope/render/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <optional>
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
// reuse: refilling existing storage costs no allocation, whereas with a fresh 72 MB buffer (a
// million segments) a frame took ~200 ms longer on llvmpipe here (allocation, first touch).
struct SpareBuffer {
  GLuint buffer = 0;
  std::size_t bytes = 0;
};

class Stopwatch {
 public:
  [[nodiscard]] double ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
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
  GLuint fontTexture = 0;
  std::vector<CachedTexture> textures;
  std::vector<CachedLines> lineCache;
  std::vector<SpareBuffer> spareBuffers;
  // Scratch arrays, reused across layers and frames.
  std::vector<SegmentRecord> segs;  // pixel-space overlay segments
  std::vector<SegmentRecord> segsTwice;  // the same, each record twice (the layout drawRecords reads)
  std::vector<MarkerInstance> markers;
  std::vector<TriVertex> tris;
  std::vector<GlyphInstance> glyphs;

  ~Impl() {
    for (GLuint p : {lineProg, lineQuadProg, markerProg, triProg, imageProg, glyphProg})
      if (p) glDeleteProgram(p);
    const GLuint vaos[] = {lineVao, markerVao, triVao, imageVao, glyphVao};
    glDeleteVertexArrays(5, vaos);
    const GLuint bufs[] = {markerCorners, glyphCorners, lineVbo, markerVbo, triVbo, imageVbo, glyphVbo};
    glDeleteBuffers(7, bufs);
    if (fontTexture) glDeleteTextures(1, &fontTexture);
    for (const CachedTexture& t : textures) glDeleteTextures(1, &t.texture);
    for (const CachedLines& c : lineCache) glDeleteBuffers(1, &c.buffer);
    for (const SpareBuffer& b : spareBuffers) glDeleteBuffers(1, &b.buffer);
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

  GLint flags = 0;
  glGetIntegerv(GL_CONTEXT_FLAGS, &flags);
  GLfloat aliased[2] = {1, 1}, smooth[2] = {1, 1};
  glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, aliased);
  glGetFloatv(GL_SMOOTH_LINE_WIDTH_RANGE, smooth);
  // A forward-compatible context refuses widths above 1 (GL 3.3 core, appendix E.2.1).
  info.maxLineWidth = (flags & GL_CONTEXT_FLAG_FORWARD_COMPATIBLE_BIT) ? 1.0f : std::min(aliased[1], smooth[1]);

  const std::string lineVs = std::string("#version 330 core\n") + kLineBody;
  const std::string lineQuadVs = std::string("#version 330 core\n#define HS_QUADS 1\n") + kLineBody;
  struct P { GLuint* prog; const char* name; const char* vs; const char* fs; };
  for (const P& p : {P{&lineProg, "line", lineVs.c_str(), kLineFs}, P{&lineQuadProg, "line (quads)", lineQuadVs.c_str(), kLineFs},
                     P{&markerProg, "marker", kMarkerVs, kMarkerFs},
                     P{&triProg, "triangle", kTriangleVs, kTriangleFs}, P{&imageProg, "image", kImageVs, kImageFs},
                     P{&glyphProg, "glyph", kGlyphVs, kGlyphFs}}) {
    auto prog = buildProgram(p.name, p.vs, p.fs);
    if (!prog) return prog.error();
    *p.prog = *prog;
  }
  for (auto [prog, u] : {std::pair{lineProg, &lineU}, {lineQuadProg, &lineQuadU}}) {
    u->framebuffer = glGetUniformLocation(prog, "uFramebuffer");
    u->origin = glGetUniformLocation(prog, "uOrigin");
    u->scale = glGetUniformLocation(prog, "uScale");
    u->dash = glGetUniformLocation(prog, "uDash");
  }
  markerFb = glGetUniformLocation(markerProg, "uFramebuffer");
  triFb = glGetUniformLocation(triProg, "uFramebuffer");
  imageFb = glGetUniformLocation(imageProg, "uFramebuffer");
  imageTex = glGetUniformLocation(imageProg, "uImage");
  glyphFb = glGetUniformLocation(glyphProg, "uFramebuffer");
  glyphAtlas = glGetUniformLocation(glyphProg, "uAtlas");

  GLuint vaos[5];
  glGenVertexArrays(5, vaos);
  lineVao = vaos[0], markerVao = vaos[1], triVao = vaos[2], imageVao = vaos[3], glyphVao = vaos[4];
  GLuint bufs[5];
  glGenBuffers(5, bufs);
  lineVbo = bufs[0], markerVbo = bufs[1], triVbo = bufs[2], imageVbo = bufs[3], glyphVbo = bufs[4];
  // lineVao's attribute arrays point at a different buffer per draw (drawRecords).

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

const CachedLines& Renderer::Impl::cachedLines(const PolylineLayer& l) {
  for (CachedLines& c : lineCache) {
    if (c.contentId == l.contentId()) {
      c.used = true;
      ++stats.lineBuffersReused;
      return c;
    }
  }
  CachedLines c;
  c.contentId = l.contentId();
  c.used = true;
  const std::size_t capacity = 2 * l.segmentCount();
  const std::size_t bytes = capacity * sizeof(SegmentRecord);
  // The smallest spare that is big enough and not more than twice the size, else a new buffer.
  auto spare = spareBuffers.end();
  for (auto it = spareBuffers.begin(); it != spareBuffers.end(); ++it) {
    if (it->bytes >= bytes && it->bytes <= 2 * bytes + 65536 && (spare == spareBuffers.end() || it->bytes < spare->bytes)) spare = it;
  }
  if (spare != spareBuffers.end()) {
    c.buffer = spare->buffer;
    c.bytes = spare->bytes;
    spareBuffers.erase(spare);
    glBindBuffer(GL_ARRAY_BUFFER, c.buffer);
    ++stats.lineBuffersRecycled;
  } else {
    glGenBuffers(1, &c.buffer);
    glBindBuffer(GL_ARRAY_BUFFER, c.buffer);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), nullptr, GL_STATIC_DRAW);
    c.bytes = bytes;
  }
  // Written straight into the buffer's storage: no scratch copy of a million records. (No
  // invalidate flag: the driver then maps the storage it has instead of allocating another.)
  void* mem = capacity ? glMapBufferRange(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), GL_MAP_WRITE_BIT) : nullptr;
  if (mem) {
    const Stopwatch build;
    c.origin = recordOrigin(l);
    c.count = writePolylineRecords(l, c.origin, static_cast<SegmentRecord*>(mem));
    stats.buildMs += build.ms();
    if (!glUnmapBuffer(GL_ARRAY_BUFFER)) c.count = 0;  // storage lost (GL 3.3 core 2.9.3): draw nothing
  }
  ++stats.lineBuffersBuilt;
  lineCache.push_back(c);
  return lineCache.back();
}

void Renderer::Impl::retireLineBuffers(const Scene& scene) {
  for (CachedLines& c : lineCache) c.used = false;
  for (const Panel& panel : scene.panels) {
    for (const Layer& layer : panel.layers) {
      const auto* l = std::get_if<PolylineLayer>(&layer.content);
      if (!l || !layer.visible) continue;
      for (CachedLines& c : lineCache) c.used |= c.contentId == l->contentId();
    }
  }
  for (std::size_t i = lineCache.size(); i-- > 0;) {
    if (lineCache[i].used) continue;
    spareBuffers.push_back({lineCache[i].buffer, lineCache[i].bytes});
    lineCache.erase(lineCache.begin() + static_cast<std::ptrdiff_t>(i));
  }
  for (CachedLines& c : lineCache) c.used = false;  // set again as layers are drawn
}

void Renderer::Impl::setFramebuffer(float w, float h) {
  for (auto [prog, loc] : {std::pair{lineProg, lineU.framebuffer}, {lineQuadProg, lineQuadU.framebuffer},
                           {markerProg, markerFb}, {triProg, triFb}, {imageProg, imageFb}, {glyphProg, glyphFb}}) {
    glUseProgram(prog);
    glUniform2f(loc, w, h);
  }
}

void Renderer::Impl::drawRecords(GLuint buffer, std::size_t count, std::array<double, 2> originPx,
                                 std::array<float, 2> scale, const Dash* dash, std::optional<Rgba> constColor,
                                 std::optional<float> constHalfWidth, float maxHalfWidth) {
  if (count == 0) return;
  // 2 sqrt(2) hw + 2: the parallelogram of an aliased wide line then holds the coverage
  // footprint at any angle (see kLineBody).
  const float lineWidth = 2.8285f * maxHalfWidth + 2.001f;
  const bool wide = options.lines == LineTechnique::WideLines ||
                    (options.lines == LineTechnique::Auto && lineWidth <= info.maxLineWidth);
  const LineUniforms& u = wide ? lineU : lineQuadU;
  glUseProgram(wide ? lineProg : lineQuadProg);
  glUniform2f(u.origin, static_cast<float>(originPx[0]), static_cast<float>(originPx[1]));
  glUniform2f(u.scale, scale[0], scale[1]);
  glUniform2f(u.dash, dash ? dash->onPx : 0.0f, dash ? dash->offPx : 0.0f);
  glBindVertexArray(lineVao);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  // Wide lines read one record per vertex; quads one per instance, skipping the second copy.
  const bool perVertex = wide;
  const GLsizei stride = (perVertex ? 1 : 2) * static_cast<GLsizei>(sizeof(SegmentRecord));
  floatAttrib(0, 4, stride, offsetof(SegmentRecord, x0), !perVertex);
  floatAttrib(1, 3, stride, offsetof(SegmentRecord, dist0), !perVertex);
  // A disabled array reads the current generic attribute value: one value for the whole draw.
  if (constHalfWidth) {
    glDisableVertexAttribArray(2);
    glVertexAttrib1f(2, *constHalfWidth);
  } else {
    floatAttrib(2, 1, stride, offsetof(SegmentRecord, halfWidth), !perVertex);
  }
  if (constColor) {
    glDisableVertexAttribArray(3);
    glVertexAttrib4f(3, constColor->r / 255.0f, constColor->g / 255.0f, constColor->b / 255.0f, constColor->a / 255.0f);
  } else {
    colorAttrib(3, stride, offsetof(SegmentRecord, color), !perVertex);
  }
  if (wide) {  // one record per vertex (each is stored twice)
    glLineWidth(lineWidth);
    glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(2 * count));
  } else {  // one instance per record pair
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(count));
  }
  stats.segments += count;
}

void Renderer::Impl::drawSegments(const Dash* dash) {
  if (segs.empty()) return;
  float maxHw = 0.0f;
  segsTwice.clear();
  for (const SegmentRecord& r : segs) {
    maxHw = std::max(maxHw, r.halfWidth);
    segsTwice.insert(segsTwice.end(), {r, r});
  }
  upload(lineVbo, segsTwice);
  drawRecords(lineVbo, segs.size(), {0.0, 0.0}, {1.0f, 1.0f}, dash, std::nullopt, std::nullopt, maxHw);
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
                   if (l.polylineCount() == 0) return;
                   const CachedLines& c = cachedLines(l);
                   const float hw = std::max(l.style.widthPx, 1.0f) / 2.0f;
                   const auto s = static_cast<float>(t.scale);
                   drawRecords(c.buffer, c.count, t.toPixel(c.origin), {s, -s}, l.style.dash ? &*l.style.dash : nullptr,
                               l.hasPerPolylineColors() ? std::nullopt : std::optional<Rgba>(l.style.color), hw, hw);
                 },
                 [&](const PointLayer& l) {
                   const Stopwatch build;
                   appendMarkers(l, t, markers);
                   stats.buildMs += build.ms();
                   drawMarkers();
                 },
                 [&](const PolygonLayer& l) {
                   const Stopwatch build;
                   appendPolygonFills(l, t, tris);
                   appendPolygonOutlines(l, t, segs);
                   stats.buildMs += build.ms();
                   drawTriangles();
                   drawSegments(nullptr);
                 },
                 [&](const TextLayer& l) {
                   const Stopwatch build;
                   appendLabels(l, t, glyphs);
                   stats.buildMs += build.ms();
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
    const ScaleBarLayout sb = scaleBarLayout(pl, scene.layout.textPx);
    appendRect(sb.box, kScaleBarBoxColor, tris);
    drawTriangles();  // under the bar and its label
    appendSegment({sb.from[0], sb.from[1] - 4}, sb.from, 2.0f, kBlack, segs);
    appendSegment(sb.from, sb.to, 2.0f, kBlack, segs);
    appendSegment(sb.to, {sb.to[0], sb.to[1] - 4}, 2.0f, kBlack, segs);
    appendText(sb.label, sb.labelTopLeft, scene.layout.textPx, kBlack, glyphs);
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

Result<Renderer> Renderer::create(RendererOptions options) {
  auto impl = std::make_unique<Impl>();
  impl->options = options;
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
  d.retireLineBuffers(scene);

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

  for (std::size_t i = d.lineCache.size(); i-- > 0;) {  // not drawn after all (an error)
    if (d.lineCache[i].used) continue;
    glDeleteBuffers(1, &d.lineCache[i].buffer);
    d.lineCache.erase(d.lineCache.begin() + static_cast<std::ptrdiff_t>(i));
  }
  for (const SpareBuffer& b : d.spareBuffers) glDeleteBuffers(1, &b.buffer);  // no memory kept idle
  d.spareBuffers.clear();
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
