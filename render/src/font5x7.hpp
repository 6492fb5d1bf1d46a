// A built-in 5x7 bitmap font (printable ASCII) for titles, labels and the legend, drawn in a 6x8
// cell; rows 7 holds descenders. Glyph metrics match textWidthPx()/textHeightPx() in scene.hpp.
#pragma once

#include <cstdint>
#include <vector>

namespace hyposcope::render {

inline constexpr int kGlyphCellW = 6;
inline constexpr int kGlyphCellH = 8;
inline constexpr int kGlyphCount = 95;  // ' ' .. '~'

// Index of the glyph for a byte; anything outside printable ASCII draws as '?'.
[[nodiscard]] int glyphIndex(char c);
// One byte per texel (0 or 255), kGlyphCount * kGlyphCellW wide and kGlyphCellH high, row 0 at top.
[[nodiscard]] std::vector<std::uint8_t> buildFontAtlas();
// True when the glyph lights texel (x, y) of its cell (tests use it to check the table).
[[nodiscard]] bool glyphPixel(int glyph, int x, int y);

}  // namespace hyposcope::render
