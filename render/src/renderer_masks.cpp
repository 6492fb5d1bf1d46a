// Runs of tree and node layers drawn through CPU coverage masks (coverage_mask.hpp), cached.
#include <algorithm>
#include <array>

#include "renderer_impl.hpp"

namespace hyposcope::render {

using detail::Stopwatch;

std::size_t Renderer::Impl::drawMaskRun(const std::vector<Layer>& layers, std::size_t first, const ViewTransform& t,
                                        const std::array<int, 4>& rect) {
  CachedMask want;
  want.style = *maskStyleOf(layers[first]);
  want.scale = t.scale;
  want.offsetX = t.offsetX - rect[0];
  want.offsetY = t.offsetY - rect[1];
  want.width = rect[2] - rect[0];
  want.height = rect[3] - rect[1];
  std::size_t end = first;
  bool named = true;
  for (; end < layers.size(); ++end) {
    if (!layers[end].visible) continue;  // an invisible layer inside a run draws nothing either way
    const auto style = maskStyleOf(layers[end]);
    if (!style || !(*style == want.style)) break;
    const auto* lines = std::get_if<PolylineLayer>(&layers[end].content);
    const std::uint64_t id = lines ? lines->contentId() : std::get<PointLayer>(layers[end].content).contentId;
    named = named && id != 0;  // an unnamed point layer's markers may differ from frame to frame
    want.contentIds.push_back(id);
  }
  auto cached = std::find_if(masks.begin(), masks.end(), [&](const CachedMask& m) { return named && m.sameAs(want); });
  if (cached != masks.end()) {
    ++stats.treeMasksReused;
  } else {
    const Stopwatch build;
    coverageMask.begin(rect[0], rect[1], rect[2], rect[3]);
    for (std::size_t i = first; i < end; ++i) {
      if (layers[i].visible) coverageMask.add(layers[i], t);
    }
    coverageMask.finish(want.style.color.withAlpha(255), maskPixels);  // the alpha is in the coverage
    stats.treeMaskMs += build.ms();
    stats.treeSegments += coverageMask.segments();
    stats.treeMarkers += coverageMask.markers();
    ++stats.treeMasksBuilt;
    // The texture of a mask the last frame left, when one has this size: no new allocation.
    auto spare = std::find_if(spareMaskTextures.begin(), spareMaskTextures.end(),
                              [&](const SpareTexture& s) { return s.width == want.width && s.height == want.height; });
    GLuint tex = 0;
    if (spare != spareMaskTextures.end()) {
      tex = spare->texture;
      spareMaskTextures.erase(spare);
    } else {
      glGenTextures(1, &tex);
    }
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, coverageMask.width(), coverageMask.height(), 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, maskPixels.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    want.texture = tex;
    masks.push_back(std::move(want));
    cached = masks.end() - 1;
  }
  cached->used = true;
  // One quad over the panel's pixels, texel (0, 0) at its top-left.
  const auto x0 = static_cast<float>(rect[0]), y0 = static_cast<float>(rect[1]);
  const auto x1 = static_cast<float>(rect[2]), y1 = static_cast<float>(rect[3]);
  const std::array<TexVertex, 6> quad{TexVertex{x0, y1, 0, 1}, {x1, y1, 1, 1}, {x1, y0, 1, 0},
                                      {x0, y1, 0, 1}, {x1, y0, 1, 0}, {x0, y0, 0, 0}};
  glUseProgram(imageProg);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, cached->texture);
  glUniform1i(imageTex, 0);
  glBindVertexArray(imageVao);
  glBindBuffer(GL_ARRAY_BUFFER, imageVbo);
  glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad.data(), GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, 6);
  return end;
}

void Renderer::Impl::releaseUnusedMasks() {
  // Textures of masks this frame did not draw wait for the next frame's new masks; older spares go.
  constexpr std::size_t kKeptSpares = 8;
  for (const SpareTexture& s : spareMaskTextures) glDeleteTextures(1, &s.texture);
  spareMaskTextures.clear();
  for (std::size_t i = masks.size(); i-- > 0;) {
    if (masks[i].used) continue;
    if (spareMaskTextures.size() < kKeptSpares) {
      spareMaskTextures.push_back({masks[i].texture, masks[i].width, masks[i].height});
    } else {
      glDeleteTextures(1, &masks[i].texture);
    }
    masks.erase(masks.begin() + static_cast<std::ptrdiff_t>(i));
  }
}

}  // namespace hyposcope::render
