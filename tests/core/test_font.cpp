// The pictures' typeface: metrics that lay text out, antialiased glyphs, and text that every
// writer shows alike.
#include <gtest/gtest.h>

#include <algorithm>
#include <thread>
#include <vector>

#include "hyposcope/scene/font.hpp"

namespace hyposcope {
namespace {

int coverageSum(const GlyphBitmap& g) {
  int s = 0;
  for (auto v : g.coverage) s += v;
  return s;
}

TEST(Font, WidthIsTheSumOfTheGlyphAdvancesAndProportional) {
  EXPECT_EQ(textWidthPx("", 12.0f), 0.0);
  int sum = 0;
  for (char c : std::string("Goal 12 m")) sum += rasterizeGlyph(static_cast<char32_t>(c), 12.0f).advancePx;
  EXPECT_EQ(textWidthPx("Goal 12 m", 12.0f), sum);
  // A proportional face: three W are much wider than three i (a monospace font would tie).
  EXPECT_GT(textWidthPx("WWW", 12.0f), 2.0 * textWidthPx("iii", 12.0f));
}

TEST(Font, ScalesWithTheSize) {
  const double w12 = textWidthPx("GEGRH vs VEH", 12.0f), w24 = textWidthPx("GEGRH vs VEH", 24.0f);
  EXPECT_NEAR(w24 / w12, 2.0, 0.25);
  EXPECT_GT(textHeightPx(24.0f), 1.7 * textHeightPx(12.0f));
  const FontMetrics m = fontMetrics(12.4f);
  EXPECT_EQ(m.sizePx, 12);
  EXPECT_GT(m.ascentPx, 0);
  EXPECT_GT(m.lineHeightPx, m.ascentPx);  // room for descenders
}

TEST(Font, GlyphsAreAntialiasedCoverageNotOnOffBits) {
  const GlyphBitmap a = rasterizeGlyph(U'a', 16.0f);
  ASSERT_GT(a.width, 0);
  ASSERT_EQ(a.coverage.size(), static_cast<std::size_t>(a.width * a.height));
  const bool partial = std::any_of(a.coverage.begin(), a.coverage.end(), [](auto v) { return v > 20 && v < 235; });
  EXPECT_TRUE(partial) << "expected grey edge pixels";
  EXPECT_GT(coverageSum(rasterizeGlyph(U'W', 32.0f)), 3 * coverageSum(rasterizeGlyph(U'W', 16.0f)));
  const GlyphBitmap space = rasterizeGlyph(U' ', 16.0f);
  EXPECT_EQ(coverageSum(space), 0);
  EXPECT_GT(space.advancePx, 0);
  // Descender below the baseline, cap above it.
  const GlyphBitmap p = rasterizeGlyph(U'p', 16.0f);
  EXPECT_GT(p.height, p.top);
}

TEST(Font, TextOutsideTheCharsetAndMalformedUtf8BecomeQuestionMarks) {
  EXPECT_EQ(shapeableText("eps \xCE\xB5 = 2"), U"eps \u03B5 = 2");          // Greek epsilon kept
  EXPECT_EQ(shapeableText("a\xF0\x9F\x98\x80" "b"), U"a?b");                // emoji: not in the face's set
  EXPECT_EQ(shapeableText("x\xC3"), U"x?");                                 // cut sequence
  EXPECT_EQ(shapeableText("\xFF\xFEz"), U"??z");                             // stray bytes
  EXPECT_EQ(shapeableText("tab\there"), U"tab?here");                       // control characters
  EXPECT_EQ(displayText("\xCE\xB5 \xE2\x86\x92 g\xFF"), "\xCE\xB5 \xE2\x86\x92 g?");
  EXPECT_EQ(textWidthPx("\xFF", 12.0f), textWidthPx("?", 12.0f));
}

TEST(Font, ConcurrentCallersGetTheSameAnswers) {
  const std::vector<std::string> words{"SH", "VEH", "PEH", "GEH", "GEGRH", "10 m", "\xCE\xB5=1.5"};
  std::vector<double> expected;
  for (const auto& w : words) expected.push_back(textWidthPx(w, 13.0f));
  std::vector<std::thread> threads;
  std::vector<int> mismatches(4, 0);
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int rep = 0; rep < 200; ++rep) {
        const float size = static_cast<float>(9 + (rep + t) % 9);
        (void)rasterizeGlyph(U'g', size);
        for (std::size_t i = 0; i < words.size(); ++i)
          if (textWidthPx(words[i], 13.0f) != expected[i]) ++mismatches[t];
      }
    });
  }
  for (auto& th : threads) th.join();
  for (int m : mismatches) EXPECT_EQ(m, 0);
}

}  // namespace
}  // namespace hyposcope
