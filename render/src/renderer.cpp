#include "hyposcope/base/overloaded.hpp"
#include "hyposcope/render/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <optional>
#include <variant>
#include <vector>

#include "draw_lists.hpp"
#include "gl.hpp"
#include "shaders.hpp"

#include "renderer_impl.hpp"

namespace hyposcope::render {
namespace {

using detail::colorAttrib;
using detail::floatAttrib;
using detail::Stopwatch;
using detail::upload;

// A 1-px outline on pixel centres covers whole pixels instead of smearing over two rows.
PixelRect crisp(const PixelRect& r) {
  const double x0 = std::floor(r.x) + 0.5, y0 = std::floor(r.y) + 0.5;
  const double x1 = std::floor(r.x + r.width) - 0.5, y1 = std::floor(r.y + r.height) - 0.5;
  return {x0, y0, std::max(0.0, x1 - x0), std::max(0.0, y1 - y0)};
}

}  // namespace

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

Renderer::Impl::TextBatch& Renderer::Impl::textBatch(float sizePx) {
  const int px = fontMetrics(sizePx).sizePx;
  for (const auto& b : text)
    if (b->atlas.metrics().sizePx == px) return *b;
  auto b = std::make_unique<TextBatch>(TextBatch{GlyphAtlas(static_cast<float>(px)), 0, {}});
  glGenTextures(1, &b->texture);
  glBindTexture(GL_TEXTURE_2D, b->texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, b->atlas.width(), b->atlas.height(), 0, GL_RED, GL_UNSIGNED_BYTE,
               b->atlas.pixels().data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  text.push_back(std::move(b));
  return *text.back();
}

void Renderer::Impl::appendText(std::string_view utf8, std::array<double, 2> topLeft, float sizePx, Rgba color) {
  TextBatch& batch = textBatch(sizePx);
  placed.clear();
  batch.atlas.place(utf8, topLeft, placed);
  const Rgba8 c = rgba8(color);
  for (const PlacedGlyph& g : placed)
    batch.glyphs.push_back({static_cast<float>(g.x), static_cast<float>(g.y), static_cast<float>(g.width),
                            static_cast<float>(g.height), static_cast<float>(g.u), static_cast<float>(g.v), c});
}

void Renderer::Impl::drawGlyphs() {
  for (const auto& batch : text) {
    if (batch->glyphs.empty()) continue;
    glUseProgram(glyphProg);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, batch->texture);
    glUniform1i(glyphAtlas, 0);
    glBindVertexArray(glyphVao);
    upload(glyphVbo, batch->glyphs);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(batch->glyphs.size()));
    stats.glyphs += batch->glyphs.size();
    batch->glyphs.clear();
  }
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
                   for (const TextLabel& label : l.labels)
                     appendText(label.text, labelTopLeft(label, t), label.sizePx, label.color);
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
               scene.layout.textPx, kBlack);
  }
  if (panel.scaleBar) {
    const ScaleBarLayout sb = scaleBarLayout(pl, scene.layout.textPx);
    appendRect(sb.box, kScaleBarBoxColor, tris);
    drawTriangles();  // under the bar and its label
    appendSegment({sb.from[0], sb.from[1] - 4}, sb.from, 2.0f, kBlack, segs);
    appendSegment(sb.from, sb.to, 2.0f, kBlack, segs);
    appendSegment(sb.to, {sb.to[0], sb.to[1] - 4}, 2.0f, kBlack, segs);
    appendText(sb.label, sb.labelTopLeft, scene.layout.textPx, kBlack);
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
    appendText(e.label, lay->rows[i].textTopLeft, scene.layout.textPx, {0, 0, 0, 255});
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
  for (CachedMask& m : d.masks) m.used = false;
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
    const auto& layers = scene.panels[i].layers;
    for (std::size_t k = 0; k < layers.size();) {
      if (!layers[k].visible) {
        ++k;
      } else if (d.options.treeMasks && maskStyleOf(layers[k])) {
        k = d.drawMaskRun(layers, k, layouts[i].transform, {x0, y0, x1, y1});
      } else {
        result = d.drawLayer(layers[k], layouts[i].transform);
        if (!result) break;
        ++k;
      }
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
  d.releaseUnusedMasks();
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
