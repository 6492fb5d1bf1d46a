#include "glyph_atlas.hpp"

#include <algorithm>
#include <cmath>

namespace hyposcope::render {

GlyphAtlas::GlyphAtlas(float sizePx) : metrics_(fontMetrics(sizePx)) {
  std::vector<GlyphBitmap> bitmaps;
  for (char32_t c : fontCharset()) bitmaps.push_back(rasterizeGlyph(c, static_cast<float>(metrics_.sizePx)));
  // Shelf packing in charset order, one texel of padding so neighbours never bleed.
  constexpr int kPad = 1;
  width_ = std::max(256, 16 * (metrics_.sizePx + 2 * kPad));
  int x = 0, y = 0, shelf = 0;
  for (const GlyphBitmap& b : bitmaps) {
    if (x + b.width + kPad > width_) {
      x = 0;
      y += shelf + kPad;
      shelf = 0;
    }
    glyphs_[b.codepoint] = {x, y, b.width, b.height, b.left, b.top, b.advancePx};
    x += b.width + kPad;
    shelf = std::max(shelf, b.height);
  }
  height_ = y + shelf + kPad;
  pixels_.assign(static_cast<std::size_t>(width_) * height_, 0);
  for (const GlyphBitmap& b : bitmaps) {
    const AtlasGlyph& g = glyphs_[b.codepoint];
    for (int row = 0; row < b.height; ++row)
      std::copy_n(b.coverage.begin() + static_cast<std::ptrdiff_t>(row) * b.width, b.width,
                  pixels_.begin() + static_cast<std::ptrdiff_t>(g.y + row) * width_ + g.x);
  }
}

const AtlasGlyph& GlyphAtlas::glyph(char32_t c) const {
  const auto it = glyphs_.find(c);
  return it != glyphs_.end() ? it->second : glyphs_.at(U'?');
}

void GlyphAtlas::place(std::string_view utf8, std::array<double, 2> topLeft, std::vector<PlacedGlyph>& out) const {
  int pen = static_cast<int>(std::lround(topLeft[0]));
  const int baseline = static_cast<int>(std::lround(topLeft[1])) + metrics_.ascentPx;
  for (char32_t c : shapeableText(utf8)) {
    const AtlasGlyph& g = glyph(c);
    if (g.width > 0 && g.height > 0) out.push_back({pen + g.left, baseline - g.top, g.width, g.height, g.x, g.y});
    pen += g.advancePx;
  }
}

}  // namespace hyposcope::render
