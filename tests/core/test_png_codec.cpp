// PNG codec: round trips, every colour type normalised to RGBA8, damaged and oversized input.
// Test images of other colour types are written with libpng directly, so the decoder is checked
// against an encoder it does not share code with.
#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>
#include <zlib.h>

#include <cmath>
#include <csetjmp>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "hyposcope/world/cost_map.hpp"
#include "hyposcope/world/png_codec.hpp"

namespace hyposcope {
namespace {

RgbaImage patternImage(int w, int h) {
  RgbaImage img{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 4)};
  std::uint32_t state = 12345;
  for (auto& p : img.pixels) {
    state = state * 1664525u + 1013904223u;
    p = static_cast<std::uint8_t>(state >> 24);
  }
  return img;
}

void appendToVector(png_structp png, png_bytep data, png_size_t n) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + n);
}

// Writes a PNG of the given colour type and bit depth with raw libpng. `rows` holds packed
// samples exactly as libpng expects them (16-bit samples big-endian).
std::vector<std::uint8_t> writeRawPng(int w, int h, int colorType, int bitDepth,
                                      std::vector<std::uint8_t>& rows,
                                      const std::vector<png_color>& palette = {},
                                      const std::vector<png_byte>& trns = {}) {
  std::vector<std::uint8_t> out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  std::vector<png_bytep> rowPtrs(static_cast<std::size_t>(h));
  const std::size_t stride = rows.size() / static_cast<std::size_t>(h);
  for (int y = 0; y < h; ++y) rowPtrs[static_cast<std::size_t>(y)] = rows.data() + stride * y;
  if (setjmp(png_jmpbuf(png)) == 0) {
    png_set_write_fn(png, &out, appendToVector, nullptr);
    png_set_IHDR(png, info, w, h, bitDepth, colorType, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (!palette.empty()) png_set_PLTE(png, info, palette.data(), static_cast<int>(palette.size()));
    if (!trns.empty()) png_set_tRNS(png, info, trns.data(), static_cast<int>(trns.size()), nullptr);
    png_write_info(png, info);
    png_write_image(png, rowPtrs.data());
    png_write_end(png, nullptr);
  } else {
    out.clear();
  }
  png_destroy_write_struct(&png, &info);
  return out;
}

std::uint32_t be32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         p[3];
}

void putBe32(std::vector<std::uint8_t>& v, std::uint32_t x) {
  for (int s = 24; s >= 0; s -= 8) v.push_back(static_cast<std::uint8_t>(x >> s));
}

TEST(PngCodec, RgbaRoundTripIsExact) {
  const RgbaImage img = patternImage(37, 23);
  auto bytes = encodePng(img);
  ASSERT_TRUE(bytes.ok()) << bytes.error().describe();
  auto back = decodePng(*bytes, "mem");
  ASSERT_TRUE(back.ok()) << back.error().describe();
  EXPECT_EQ(*back, img);
}

TEST(PngCodec, FastEffortRoundTripsExactlyAndDiffersFromTheDefault) {
  const RgbaImage img = patternImage(64, 48);
  auto fast = encodePng(img, PngEffort::Fast);
  auto usual = encodePng(img, PngEffort::Default);
  ASSERT_TRUE(fast.ok()) << fast.error().describe();
  ASSERT_TRUE(usual.ok()) << usual.error().describe();
  EXPECT_NE(*fast, *usual);  // other compression settings, so other bytes
  auto back = decodePng(*fast, "mem");
  ASSERT_TRUE(back.ok()) << back.error().describe();
  EXPECT_EQ(*back, img);
  EXPECT_FALSE(encodePng(RgbaImage{}, PngEffort::Fast).ok());
}

TEST(PngCodec, GreyEncoderDecodesToEqualRgbChannels) {
  std::vector<std::uint8_t> grey(16 * 3);
  for (std::size_t i = 0; i < grey.size(); ++i) grey[i] = static_cast<std::uint8_t>(i * 5);
  auto bytes = encodeGrayPng(16, 3, grey);
  ASSERT_TRUE(bytes.ok());
  EXPECT_EQ((*bytes)[25], PNG_COLOR_TYPE_GRAY);  // IHDR colour type: a real grey PNG
  auto back = decodePng(*bytes, "mem");
  ASSERT_TRUE(back.ok());
  for (std::size_t i = 0; i < grey.size(); ++i) {
    EXPECT_EQ(back->pixels[4 * i], grey[i]);
    EXPECT_EQ(back->pixels[4 * i + 1], grey[i]);
    EXPECT_EQ(back->pixels[4 * i + 2], grey[i]);
    EXPECT_EQ(back->pixels[4 * i + 3], 255);
  }
}

TEST(PngCodec, DecodesGreyAlphaRgbAndSixteenBit) {
  // grey + alpha, 8-bit
  std::vector<std::uint8_t> ga = {10, 200, 20, 0, 30, 255};
  auto gaPng = writeRawPng(3, 1, PNG_COLOR_TYPE_GRAY_ALPHA, 8, ga);
  auto gaImg = decodePng(gaPng, "ga");
  ASSERT_TRUE(gaImg.ok()) << gaImg.error().describe();
  EXPECT_EQ(gaImg->pixels,
            (std::vector<std::uint8_t>{10, 10, 10, 200, 20, 20, 20, 0, 30, 30, 30, 255}));
  // RGB, 8-bit: alpha filled opaque
  std::vector<std::uint8_t> rgb = {1, 2, 3, 4, 5, 6};
  auto rgbImg = decodePng(writeRawPng(2, 1, PNG_COLOR_TYPE_RGB, 8, rgb), "rgb");
  ASSERT_TRUE(rgbImg.ok());
  EXPECT_EQ(rgbImg->pixels, (std::vector<std::uint8_t>{1, 2, 3, 255, 4, 5, 6, 255}));
  // grey, 16-bit: scaled to 8 bits, v * 255 / 65535 rounded
  const std::uint16_t samples[] = {0, 257, 40000, 65535};
  std::vector<std::uint8_t> g16;
  for (std::uint16_t s : samples) {
    g16.push_back(static_cast<std::uint8_t>(s >> 8));
    g16.push_back(static_cast<std::uint8_t>(s & 0xFF));
  }
  auto g16Img = decodePng(writeRawPng(4, 1, PNG_COLOR_TYPE_GRAY, 16, g16), "g16");
  ASSERT_TRUE(g16Img.ok());
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(g16Img->pixels[4 * i], std::lround(samples[i] * 255.0 / 65535.0)) << i;
  }
  // grey, 1-bit: expanded to 0 / 255
  std::vector<std::uint8_t> g1 = {0b10100000};
  auto g1Img = decodePng(writeRawPng(3, 1, PNG_COLOR_TYPE_GRAY, 1, g1), "g1");
  ASSERT_TRUE(g1Img.ok());
  EXPECT_EQ(g1Img->pixels[0], 255);
  EXPECT_EQ(g1Img->pixels[4], 0);
  EXPECT_EQ(g1Img->pixels[8], 255);
}

TEST(PngCodec, DecodesPaletteWithTransparency) {
  const std::vector<png_color> palette = {{255, 0, 0}, {0, 128, 255}};
  const std::vector<png_byte> trns = {64};  // entry 0 partly transparent, entry 1 opaque
  std::vector<std::uint8_t> idx = {0, 1, 1};
  auto img = decodePng(writeRawPng(3, 1, PNG_COLOR_TYPE_PALETTE, 8, idx, palette, trns), "pal");
  ASSERT_TRUE(img.ok()) << img.error().describe();
  EXPECT_EQ(img->pixels,
            (std::vector<std::uint8_t>{255, 0, 0, 64, 0, 128, 255, 255, 0, 128, 255, 255}));
}

TEST(PngCodec, EveryTruncationIsAnErrorNamingTheSource) {
  auto bytes = encodePng(patternImage(20, 20));
  ASSERT_TRUE(bytes.ok());
  for (std::size_t n = 0; n < bytes->size(); n += 7) {
    std::vector<std::uint8_t> cut(bytes->begin(), bytes->begin() + static_cast<std::ptrdiff_t>(n));
    auto r = decodePng(cut, "cut.png");
    ASSERT_FALSE(r.ok()) << "truncated at " << n;
    EXPECT_TRUE(r.error().kind == ErrorKind::Corrupt || r.error().kind == ErrorKind::Parse) << n;
    EXPECT_NE(r.error().message.find("cut.png"), std::string::npos);
  }
}

TEST(PngCodec, FlippedBytesNeverCrash) {
  auto bytes = encodePng(patternImage(16, 16));
  ASSERT_TRUE(bytes.ok());
  int errors = 0;
  for (std::size_t i = 8; i < bytes->size(); ++i) {
    std::vector<std::uint8_t> bad = *bytes;
    bad[i] ^= 0x5A;
    auto r = decodePng(bad, "flip.png");
    if (!r.ok()) ++errors;
  }
  // Every chunk is CRC-checked, so nearly every flip is detected.
  EXPECT_GT(errors, static_cast<int>(bytes->size()) / 2);
}

TEST(PngCodec, NotAPngIsAParseError) {
  const std::vector<std::uint8_t> text = {'P',  '5', '\n', '1', ' ',  '1',
                                          '\n', '2', '5',  '5', '\n', 0};
  auto r = decodePng(text, "x.pgm");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::Parse);
}

TEST(PngCodec, HugeDimensionsAreRefusedBeforeAllocating) {
  // A hand-made PNG whose IHDR claims 100000 x 100000 pixels and holds no pixel data.
  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::vector<std::uint8_t> ihdr = {'I', 'H', 'D', 'R'};
  putBe32(ihdr, 100000);
  putBe32(ihdr, 100000);
  ihdr.insert(ihdr.end(), {8, 0, 0, 0, 0});
  putBe32(png, 13);
  png.insert(png.end(), ihdr.begin(), ihdr.end());
  putBe32(png, static_cast<std::uint32_t>(crc32(0, ihdr.data(), static_cast<uInt>(ihdr.size()))));
  ASSERT_EQ(be32(png.data() + 16), 100000u);
  auto r = decodePng(png, "huge.png");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::TooLarge) << r.error().describe();
  EXPECT_NE(r.error().message.find("100000x100000"), std::string::npos);
}

TEST(PngCodec, EncodeRefusesInconsistentImages) {
  EXPECT_EQ(encodePng(RgbaImage{2, 2, std::vector<std::uint8_t>(15)}).error().kind,
            ErrorKind::Invalid);
  EXPECT_EQ(encodePng(RgbaImage{0, 2, {}}).error().kind, ErrorKind::Invalid);
  EXPECT_EQ(encodePng(RgbaImage{static_cast<int>(kMaxMapSide) + 1, 1, {}}).error().kind,
            ErrorKind::TooLarge);
}

TEST(PngCodec, WritePngFileWritesDecodableFile) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("hyposcope_png_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const RgbaImage img = patternImage(9, 4);
  ASSERT_TRUE(writePngFile(img, dir / "a.png").ok());
  std::ifstream is(dir / "a.png", std::ios::binary);
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(is)),
                                  std::istreambuf_iterator<char>());
  auto back = decodePng(bytes, "a.png");
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(*back, img);
  EXPECT_EQ(writePngFile(img, dir / "no_such_dir" / "a.png").error().kind, ErrorKind::Io);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hyposcope
