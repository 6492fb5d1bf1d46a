// The GL renderer's glyph atlas: every glyph of the charset stored once, where it says, and a
// string placed on whole pixels with the font's advances.
#include <gtest/gtest.h>

#include "glyph_atlas.hpp"

namespace hyposcope::render {
namespace {

TEST(GlyphAtlas, StoresEveryGlyphBitmapAtItsPlaceWithoutOverlap) {
  const GlyphAtlas atlas(14.0f);
  std::vector<int> owner(static_cast<std::size_t>(atlas.width()) * atlas.height(), -1);
  int index = 0;
  for (char32_t c : fontCharset()) {
    const AtlasGlyph& g = atlas.glyph(c);
    const GlyphBitmap b = rasterizeGlyph(c, 14.0f);
    ASSERT_EQ(g.width, b.width);
    ASSERT_EQ(g.height, b.height);
    ASSERT_LE(g.x + g.width, atlas.width());
    ASSERT_LE(g.y + g.height, atlas.height());
    for (int y = 0; y < g.height; ++y) {
      for (int x = 0; x < g.width; ++x) {
        const std::size_t at = static_cast<std::size_t>(g.y + y) * atlas.width() + g.x + x;
        ASSERT_EQ(owner[at], -1) << "glyphs overlap at U+" << std::hex << static_cast<int>(c);
        owner[at] = index;
        ASSERT_EQ(atlas.pixels()[at], b.coverage[static_cast<std::size_t>(y) * b.width + x]);
      }
    }
    ++index;
  }
  EXPECT_EQ(atlas.glyph(U'\u4E2D').x, atlas.glyph(U'?').x);  // unknown codepoints draw '?'
}

TEST(GlyphAtlas, PlacesAStringOnWholePixelsAlongItsAdvances) {
  const GlyphAtlas atlas(12.0f);
  std::vector<PlacedGlyph> out;
  atlas.place("Hi j", {10.4, 20.6}, out);
  ASSERT_EQ(out.size(), 3u);  // the space has no quad
  const int baseline = 21 + atlas.metrics().ascentPx;
  const AtlasGlyph& h = atlas.glyph(U'H');
  EXPECT_EQ(out[0].x, 10 + h.left);
  EXPECT_EQ(out[0].y, baseline - h.top);
  const AtlasGlyph& i = atlas.glyph(U'i');
  EXPECT_EQ(out[1].x, 10 + h.advancePx + i.left);
  const int penJ = 10 + h.advancePx + i.advancePx + atlas.glyph(U' ').advancePx;
  EXPECT_EQ(out[2].x, penJ + atlas.glyph(U'j').left);
  EXPECT_GT(out[2].y + out[2].height, baseline);  // j descends below the baseline
  EXPECT_EQ(penJ + atlas.glyph(U'j').advancePx - 10, static_cast<int>(textWidthPx("Hi j", 12.0f)));
}

}  // namespace
}  // namespace hyposcope::render
