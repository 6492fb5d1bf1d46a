// The glyphs of fontCharset() at one pixel size, packed into one coverage image for the GL
// renderer (R8 texture), and the placement of a string's glyphs on whole pixels. GL-free.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "hyposcope/scene/font.hpp"

namespace hyposcope::render {

struct AtlasGlyph {
  int x = 0, y = 0;           // top-left texel in the atlas
  int width = 0, height = 0;  // 0 for blanks
  int left = 0, top = 0, advancePx = 0;
};

// One glyph quad: screen rectangle (whole pixels) and the atlas texel at its top-left.
struct PlacedGlyph {
  int x, y, width, height;
  int u, v;
};

class GlyphAtlas {
 public:
  explicit GlyphAtlas(float sizePx);

  [[nodiscard]] const FontMetrics& metrics() const { return metrics_; }
  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  [[nodiscard]] const std::vector<std::uint8_t>& pixels() const { return pixels_; }
  [[nodiscard]] const AtlasGlyph& glyph(char32_t c) const;

  // Glyph quads of `utf8` set from `topLeft` (the top of its line box), pen and baseline on whole
  // pixels so that each screen pixel reads one atlas texel.
  void place(std::string_view utf8, std::array<double, 2> topLeft, std::vector<PlacedGlyph>& out) const;

 private:
  FontMetrics metrics_;
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> pixels_;
  std::unordered_map<char32_t, AtlasGlyph> glyphs_;
};

}  // namespace hyposcope::render
