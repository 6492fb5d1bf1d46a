// The one typeface of every picture: DejaVu Sans, built into the library and read with FreeType.
// Its metrics lay labels out here in core (legend boxes, titles, scale bars), its glyph bitmaps fill
// the renderer's atlas, and the SVG writer names the same family, so PNG and SVG agree.
// Thread-safe: the server lays out and renders scenes on several threads at once.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace hyposcope {

inline constexpr const char* kFontFamily = "DejaVu Sans";

struct FontMetrics {
  int sizePx = 0;      // the em size the text is set in (whole pixels: hinting works on them)
  int ascentPx = 0;    // baseline below the top of the line
  int lineHeightPx = 0;
};

// A glyph's antialiased coverage (one byte per pixel, row 0 at the top) and its placement
// relative to the pen on the baseline.
struct GlyphBitmap {
  char32_t codepoint = 0;
  int width = 0, height = 0;
  int left = 0;  // pen x to the bitmap's left column
  int top = 0;   // baseline up to the bitmap's top row
  int advancePx = 0;
  std::vector<std::uint8_t> coverage;
};

// The codepoints pictures can show: printable ASCII, Latin-1, Greek, and a few symbols
// (en dash, bullet, arrows, <=, >=). Anything else is drawn as '?'.
[[nodiscard]] const std::vector<char32_t>& fontCharset();

[[nodiscard]] FontMetrics fontMetrics(float sizePx);
[[nodiscard]] GlyphBitmap rasterizeGlyph(char32_t codepoint, float sizePx);

// UTF-8 to codepoints, each outside fontCharset() (and each malformed byte) replaced by '?'.
[[nodiscard]] std::u32string shapeableText(std::string_view utf8);
// The same text back as UTF-8: what PNG and SVG both show (the SVG writer writes this).
[[nodiscard]] std::string displayText(std::string_view utf8);

[[nodiscard]] double textWidthPx(std::string_view utf8, float sizePx);
[[nodiscard]] double textHeightPx(float sizePx);
[[nodiscard]] double textAscentPx(float sizePx);

}  // namespace hyposcope
