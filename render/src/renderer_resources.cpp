// The renderer's GPU resources: shader programs and vertex arrays (init), map textures, and the
// per-layer segment buffers cached by content id.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "renderer_impl.hpp"
#include "shaders.hpp"

namespace hyposcope::render {

using detail::colorAttrib;
using detail::floatAttrib;
using detail::staticBuffer;
using detail::Stopwatch;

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
  floatAttrib(2, 2, sizeof(GlyphInstance), offsetof(GlyphInstance, u), true);
  colorAttrib(3, sizeof(GlyphInstance), offsetof(GlyphInstance, color), true);
  glBindVertexArray(0);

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

}  // namespace hyposcope::render
