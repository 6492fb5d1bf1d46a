#include "hyposcope/scene/font.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>
#include <unordered_map>

// The font file is built into the library (font_data.cpp), so every machine sets text alike and
// nothing is looked up at run time.
extern "C" const unsigned char hyposcope_font_begin[];
extern "C" const unsigned char hyposcope_font_end[];

namespace hyposcope {
namespace {

// Light hinting snaps outlines vertically only: crisp baselines, shapes kept; advances rounded.
constexpr FT_Int32 kLoadFlags = FT_LOAD_TARGET_LIGHT;

int pixelSize(float sizePx) {
  if (!std::isfinite(sizePx)) return 12;
  return std::clamp(static_cast<int>(std::lround(sizePx)), 4, 512);
}

int roundedPixels(FT_Pos v) { return static_cast<int>((v + 32) >> 6); }

std::vector<char32_t> buildCharset() {
  std::vector<char32_t> cs;
  for (char32_t c = 0x20; c < 0x7F; ++c) cs.push_back(c);
  for (char32_t c = 0xA0; c <= 0xFF; ++c) cs.push_back(c);
  for (char32_t c = 0x391; c <= 0x3C9; ++c)
    if (c != 0x3A2) cs.push_back(c);
  for (char32_t c : {0x2013, 0x2014, 0x2022, 0x2026, 0x2190, 0x2191, 0x2192, 0x2193, 0x2212, 0x2264, 0x2265, 0x221E})
    cs.push_back(c);
  return cs;
}

class Typeface {
 public:
  Typeface() {
    if (FT_Init_FreeType(&library_) != 0) throw std::runtime_error("font: FreeType failed to start");
    const auto size = static_cast<FT_Long>(hyposcope_font_end - hyposcope_font_begin);
    if (FT_New_Memory_Face(library_, hyposcope_font_begin, size, 0, &face_) != 0)
      throw std::runtime_error("font: the built-in DejaVu Sans does not load");
  }
  ~Typeface() {
    FT_Done_Face(face_);
    FT_Done_FreeType(library_);
  }
  Typeface(const Typeface&) = delete;
  Typeface& operator=(const Typeface&) = delete;

  FontMetrics metrics(int px) {
    std::lock_guard lock(mutex_);
    return sized(px).metrics;
  }

  int advance(char32_t c, int px) {
    std::lock_guard lock(mutex_);
    Sized& s = sized(px);
    const auto it = s.advances.find(c);
    return it == s.advances.end() ? 0 : it->second;
  }

  GlyphBitmap rasterize(char32_t c, int px) {
    std::lock_guard lock(mutex_);
    setSize(px);
    GlyphBitmap g;
    g.codepoint = c;
    if (FT_Load_Char(face_, c, kLoadFlags | FT_LOAD_RENDER) != 0) return g;
    const FT_GlyphSlot slot = face_->glyph;
    const FT_Bitmap& b = slot->bitmap;
    g.width = static_cast<int>(b.width);
    g.height = static_cast<int>(b.rows);
    g.left = slot->bitmap_left;
    g.top = slot->bitmap_top;
    g.advancePx = roundedPixels(slot->advance.x);
    g.coverage.resize(static_cast<std::size_t>(g.width) * g.height);
    for (int y = 0; y < g.height; ++y) {
      const unsigned char* row = b.buffer + static_cast<std::ptrdiff_t>(y) * b.pitch;
      std::copy(row, row + g.width, g.coverage.begin() + static_cast<std::ptrdiff_t>(y) * g.width);
    }
    return g;
  }

 private:
  struct Sized {
    FontMetrics metrics;
    std::unordered_map<char32_t, int> advances;
  };

  void setSize(int px) {
    if (px == currentSize_) return;
    FT_Set_Pixel_Sizes(face_, 0, static_cast<FT_UInt>(px));
    currentSize_ = px;
  }

  Sized& sized(int px) {
    auto it = sizes_.find(px);
    if (it != sizes_.end()) return it->second;
    setSize(px);
    Sized s;
    const FT_Size_Metrics& m = face_->size->metrics;
    s.metrics = {px, roundedPixels(m.ascender), roundedPixels(m.ascender - m.descender)};
    for (char32_t c : fontCharset()) {
      if (FT_Load_Char(face_, c, kLoadFlags) == 0) s.advances[c] = roundedPixels(face_->glyph->advance.x);
    }
    return sizes_.emplace(px, std::move(s)).first->second;
  }

  std::mutex mutex_;
  FT_Library library_ = nullptr;
  FT_Face face_ = nullptr;
  int currentSize_ = 0;
  std::map<int, Sized> sizes_;
};

Typeface& typeface() {
  static Typeface face;
  return face;
}

bool inCharset(char32_t c) {
  const auto& cs = fontCharset();
  return std::binary_search(cs.begin(), cs.end(), c);
}

}  // namespace

const std::vector<char32_t>& fontCharset() {
  static const std::vector<char32_t> cs = [] {
    auto v = buildCharset();
    std::sort(v.begin(), v.end());
    return v;
  }();
  return cs;
}

std::u32string shapeableText(std::string_view s) {
  std::u32string out;
  out.reserve(s.size());
  std::size_t i = 0;
  while (i < s.size()) {
    const auto lead = static_cast<unsigned char>(s[i]);
    const std::size_t len = lead < 0x80 ? 1 : (lead >> 5) == 0x6 ? 2 : (lead >> 4) == 0xE ? 3 : (lead >> 3) == 0x1E ? 4 : 0;
    char32_t c = len == 1 ? lead : lead & (0x7Fu >> len);
    bool ok = len > 0 && i + len <= s.size();
    for (std::size_t k = 1; ok && k < len; ++k) {
      const auto cont = static_cast<unsigned char>(s[i + k]);
      ok = (cont & 0xC0) == 0x80;
      c = (c << 6) | (cont & 0x3F);
    }
    // A malformed sequence costs one byte and one '?'.
    out.push_back(ok && inCharset(c) ? c : U'?');
    i += ok ? len : 1;
  }
  return out;
}

std::string displayText(std::string_view utf8) {
  std::string out;
  for (const char32_t c : shapeableText(utf8)) {
    if (c < 0x80) {
      out += static_cast<char>(c);
    } else if (c < 0x800) {
      out += static_cast<char>(0xC0 | (c >> 6));
      out += static_cast<char>(0x80 | (c & 0x3F));
    } else {  // the charset stays inside the Basic Multilingual Plane
      out += static_cast<char>(0xE0 | (c >> 12));
      out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (c & 0x3F));
    }
  }
  return out;
}

FontMetrics fontMetrics(float sizePx) { return typeface().metrics(pixelSize(sizePx)); }

GlyphBitmap rasterizeGlyph(char32_t codepoint, float sizePx) {
  return typeface().rasterize(inCharset(codepoint) ? codepoint : U'?', pixelSize(sizePx));
}

double textWidthPx(std::string_view utf8, float sizePx) {
  const int px = pixelSize(sizePx);
  int w = 0;
  for (char32_t c : shapeableText(utf8)) w += typeface().advance(c, px);
  return w;
}

double textHeightPx(float sizePx) { return fontMetrics(sizePx).lineHeightPx; }
double textAscentPx(float sizePx) { return fontMetrics(sizePx).ascentPx; }

}  // namespace hyposcope
