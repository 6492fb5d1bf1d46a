// Runs of tree and node layers drawn through CPU coverage masks (coverage_mask.hpp), cached and
// extended incrementally (CachedMask).
#include <algorithm>
#include <array>

#include "renderer_impl.hpp"

namespace hyposcope::render {

using detail::Stopwatch;

namespace {

bool contains(const std::vector<std::uint64_t>& sorted, std::uint64_t id) {
  return std::binary_search(sorted.begin(), sorted.end(), id);
}

}  // namespace

std::size_t Renderer::Impl::drawMaskRun(const std::vector<Layer>& layers, std::size_t first, const ViewTransform& t,
                                        const std::array<int, 4>& rect) {
  CachedMask want;
  want.style = *maskStyleOf(layers[first]);
  want.scale = t.scale;
  want.offsetX = t.offsetX - rect[0];
  want.offsetY = t.offsetY - rect[1];
  want.width = rect[2] - rect[0];
  want.height = rect[3] - rect[1];
  std::vector<std::size_t> run;  // visible layers of the run
  bool named = true;             // every layer has a content id: the mask may be kept
  std::size_t end = first;
  for (; end < layers.size(); ++end) {
    if (!layers[end].visible) continue;  // an invisible layer inside a run draws nothing either way
    const auto style = maskStyleOf(layers[end]);
    if (!style || !(*style == want.style)) break;
    const auto* lines = std::get_if<PolylineLayer>(&layers[end].content);
    const std::uint64_t id = lines ? lines->contentId() : std::get<PointLayer>(layers[end].content).contentId;
    named = named && id != 0;  // an unnamed point layer's markers may differ from frame to frame
    want.contentIds.push_back(id);
    run.push_back(end);
  }
  CachedMask* mask = nullptr;
  if (named) {
    auto exact = std::find_if(masks.begin(), masks.end(),
                              [&](const CachedMask& m) { return m.sameView(want) && m.contentIds == want.contentIds; });
    if (exact != masks.end()) {
      ++stats.treeMasksReused;
      mask = &*exact;
    }
  }
  if (!mask) {
    auto same = std::find_if(masks.begin(), masks.end(), [&](const CachedMask& m) { return !m.used && m.sameView(want); });
    const Stopwatch build;
    const std::vector<std::uint64_t> ids = want.contentIds;  // want moves into the cache below
    std::vector<std::uint64_t> sortedIds = ids;
    std::sort(sortedIds.begin(), sortedIds.end());
    const bool extend = named && same != masks.end() &&
                        std::includes(sortedIds.begin(), sortedIds.end(), same->stableIds.begin(), same->stableIds.end());
    auto rasterise = [&](auto pick, std::vector<float>& transmit) {
      coverageMask.begin(rect[0], rect[1], rect[2], rect[3]);
      for (std::size_t i = 0; i < run.size(); ++i) {
        if (pick(ids[i])) coverageMask.add(layers[run[i]], t);
      }
      coverageMask.rasterise(transmit);
      stats.treeSegments += coverageMask.segments();
      stats.treeMarkers += coverageMask.markers();
    };
    if (!extend) {
      // Keep as stable the layers that were also drawn last time (a layer new since then is the
      // likeliest to change again), all of them the first time.
      want.stableIds.clear();
      if (named) {
        for (std::uint64_t id : sortedIds) {
          if (same == masks.end() || std::find(same->contentIds.begin(), same->contentIds.end(), id) != same->contentIds.end()) {
            want.stableIds.push_back(id);
          }
        }
      }
      want.stable.assign(static_cast<std::size_t>(want.width) * static_cast<std::size_t>(want.height), 1.0f);
      rasterise([&](std::uint64_t id) { return contains(want.stableIds, id); }, want.stable);
      if (same != masks.end()) {
        want.texture = same->texture;
        masks.erase(same);
      } else {
        auto spare = std::find_if(spareMaskTextures.begin(), spareMaskTextures.end(),
                                  [&](const SpareTexture& s) { return s.width == want.width && s.height == want.height; });
        if (spare != spareMaskTextures.end()) {
          want.texture = spare->texture;
          spareMaskTextures.erase(spare);
        } else {
          glGenTextures(1, &want.texture);
        }
      }
      masks.push_back(std::move(want));
      mask = &masks.back();
    } else {
      mask = &*same;
      mask->contentIds = ids;
    }
    // Everything not in the stable part goes over it.
    maskTransmit = mask->stable;
    rasterise([&](std::uint64_t id) { return !contains(mask->stableIds, id); }, maskTransmit);
    // Only the covered part is uploaded and drawn: a search covers a corner of a wide view.
    mask->box = CoverageMask::coveredBox(maskTransmit, mask->width);
    CoverageMask::toRgba(maskTransmit, mask->width, mask->box, mask->style.color.withAlpha(255),
                         maskPixels);  // the alpha is in the coverage
    stats.treeMaskMs += build.ms();
    ++stats.treeMasksBuilt;
    glBindTexture(GL_TEXTURE_2D, mask->texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (!mask->box.empty()) {
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, mask->box.x1 - mask->box.x0, mask->box.y1 - mask->box.y0, 0, GL_RGBA,
                   GL_UNSIGNED_BYTE, maskPixels.data());
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
  mask->used = true;
  if (mask->box.empty()) return end;
  // One quad over the covered part of the panel's pixels, texel (0, 0) at its top-left.
  const auto x0 = static_cast<float>(rect[0] + mask->box.x0), y0 = static_cast<float>(rect[1] + mask->box.y0);
  const auto x1 = static_cast<float>(rect[0] + mask->box.x1), y1 = static_cast<float>(rect[1] + mask->box.y1);
  const std::array<TexVertex, 6> quad{TexVertex{x0, y1, 0, 1}, {x1, y1, 1, 1}, {x1, y0, 1, 0},
                                      {x0, y1, 0, 1}, {x1, y0, 1, 0}, {x0, y0, 0, 0}};
  glUseProgram(imageProg);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, mask->texture);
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
