// Grey image I/O: PGM P2/P5 (8- and 16-bit, comments), PNG, detection by magic bytes, bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "temp_dir_test.hpp"
#include "hyposcope/world/map_io.hpp"
#include "hyposcope/world/png_codec.hpp"

namespace hyposcope {
namespace {

namespace fs = std::filesystem;

class ImageIo : public hyposcope::testing::TempDirTest {
 protected:
  ImageIo() : TempDirTest("image") {}
};

GrayImage ramp(int w, int h) {
  GrayImage g{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h)};
  for (std::size_t i = 0; i < g.pixels.size(); ++i)
    g.pixels[i] = static_cast<std::uint8_t>((i * 37) % 256);
  return g;
}

TEST_F(ImageIo, PgmRoundTrip) {
  const GrayImage img = ramp(31, 17);
  ASSERT_TRUE(writePgm(img, dir_ / "a.pgm").ok());
  auto back = readImage(dir_ / "a.pgm");
  ASSERT_TRUE(back.ok()) << back.error().describe();
  EXPECT_EQ(*back, img);
}

TEST_F(ImageIo, PngRoundTrip) {
  const GrayImage img = ramp(13, 29);
  ASSERT_TRUE(writePng(img, dir_ / "a.png").ok());
  auto back = readImage(dir_ / "a.png");
  ASSERT_TRUE(back.ok()) << back.error().describe();
  EXPECT_EQ(*back, img);
}

TEST_F(ImageIo, DetectsFormatByContentNotName) {
  const GrayImage img = ramp(5, 4);
  ASSERT_TRUE(writePng(img, dir_ / "really_png.pgm").ok());
  auto back = readImage(dir_ / "really_png.pgm");
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(*back, img);
}

TEST_F(ImageIo, PlainPgmWithCommentsAndSmallMaxval) {
  auto f = write("p2.pgm", "P2\n# a comment\n3 2 # trailing comment\n15\n0 1 2\n# mid\n7 14 15\n");
  auto img = readImage(f);
  ASSERT_TRUE(img.ok()) << img.error().describe();
  ASSERT_EQ(img->width, 3);
  ASSERT_EQ(img->height, 2);
  const int raw[] = {0, 1, 2, 7, 14, 15};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(img->pixels[i], std::lround(raw[i] * 255.0 / 15.0)) << i;
}

TEST_F(ImageIo, SixteenBitBinaryPgmIsScaled) {
  const std::uint16_t v[] = {0, 1000, 32768, 65535};
  std::string bytes = "P5\n4 1\n65535\n";
  for (std::uint16_t s : v) {
    bytes.push_back(static_cast<char>(s >> 8));
    bytes.push_back(static_cast<char>(s & 0xFF));
  }
  auto img = readImage(write("p16.pgm", bytes));
  ASSERT_TRUE(img.ok()) << img.error().describe();
  for (int i = 0; i < 4; ++i) EXPECT_EQ(img->pixels[i], std::lround(v[i] * 255.0 / 65535.0)) << i;
}

TEST_F(ImageIo, TruncatedPgmIsAnErrorNamingFileAndExpectedSize) {
  auto img = readImage(write("trunc.pgm", "P5\n10 10\n255\n" + std::string(57, 'x')));
  ASSERT_FALSE(img.ok());
  EXPECT_EQ(img.error().kind, ErrorKind::Parse);
  EXPECT_NE(img.error().message.find("trunc.pgm"), std::string::npos);
  EXPECT_NE(img.error().message.find("100"), std::string::npos) << img.error().message;
  EXPECT_NE(img.error().message.find("57"), std::string::npos) << img.error().message;
  auto plain = readImage(write("trunc2.pgm", "P2\n3 3\n255\n1 2 3 4\n"));
  ASSERT_FALSE(plain.ok());
  EXPECT_NE(plain.error().message.find("truncated"), std::string::npos) << plain.error().message;
}

TEST_F(ImageIo, BadHeadersAreParseErrors) {
  for (const char* text :
       {"P5\nabc 10\n255\n", "P5\n10\n", "P5\n4 4\n0\n", "P5\n4 4\n70000\n", "P5 4 4 255"}) {
    auto img = readImage(write("bad.pgm", text));
    ASSERT_FALSE(img.ok()) << text;
    EXPECT_EQ(img.error().kind, ErrorKind::Parse) << text << ": " << img.error().describe();
    EXPECT_NE(img.error().message.find("bad.pgm"), std::string::npos);
  }
  auto value = readImage(write("over.pgm", "P2\n2 1\n10\n3 11\n"));
  ASSERT_FALSE(value.ok());
  EXPECT_NE(value.error().message.find("maxval"), std::string::npos);
}

TEST_F(ImageIo, HugeHeaderIsRefusedBeforeAllocating) {
  auto img = readImage(write("huge.pgm", "P5\n100000 100000\n255\n"));
  ASSERT_FALSE(img.ok());
  EXPECT_EQ(img.error().kind, ErrorKind::TooLarge);
  EXPECT_NE(img.error().message.find("100000x100000"), std::string::npos);
  auto absurd = readImage(write("absurd.pgm", "P5\n99999999999999999999 2\n255\n"));
  ASSERT_FALSE(absurd.ok());
  EXPECT_EQ(absurd.error().kind, ErrorKind::TooLarge);
}

TEST_F(ImageIo, ZeroPixelImageIsInvalid) {
  auto img = readImage(write("zero.pgm", "P5\n0 5\n255\n"));
  ASSERT_FALSE(img.ok());
  EXPECT_EQ(img.error().kind, ErrorKind::Invalid);
  EXPECT_EQ(writePgm(GrayImage{}, dir_ / "empty.pgm").error().kind, ErrorKind::Invalid);
}

TEST_F(ImageIo, ColourPngIsAveragedToGrey) {
  RgbaImage rgba{3, 1, {30, 60, 91, 255, 255, 0, 0, 128, 1, 1, 2, 0}};
  ASSERT_TRUE(writePngFile(rgba, dir_ / "c.png").ok());
  auto img = readImage(dir_ / "c.png");
  ASSERT_TRUE(img.ok());
  for (int i = 0; i < 3; ++i) {
    const double mean =
        (rgba.pixels[4 * i] + rgba.pixels[4 * i + 1] + rgba.pixels[4 * i + 2]) / 3.0;
    EXPECT_EQ(img->pixels[i], std::lround(mean)) << i;
  }
}

TEST_F(ImageIo, UnknownAndUnsupportedFormats) {
  EXPECT_EQ(readImage(write("x.bmp", "BM....")).error().kind, ErrorKind::Parse);
  EXPECT_EQ(readImage(write("x.ppm", "P6\n1 1\n255\nabc")).error().kind, ErrorKind::Unsupported);
  EXPECT_EQ(readImage(write("empty.pgm", "")).error().kind, ErrorKind::Parse);
  auto missing = readImage(dir_ / "missing.pgm");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().kind, ErrorKind::Io);
  EXPECT_NE(missing.error().message.find("missing.pgm"), std::string::npos);
}

TEST_F(ImageIo, GarbageNeverCrashes) {
  std::uint32_t state = 7;
  for (int n = 0; n < 200; ++n) {
    std::string bytes = n % 2 ? "P5\n" : "P2\n";
    for (int i = 0; i < n; ++i) {
      state = state * 1103515245u + 12345u;
      bytes.push_back(static_cast<char>(" 0123456789#\n\xff"[state % 15]));
    }
    (void)readImage(write("g.pgm", bytes));  // any result, no crash, no exception
  }
}

const fs::path kSharedMaps = fs::path(HYPOSCOPE_SOURCE_DIR) / ".." / "shared" / "maps";

TEST(ImageIoShared, StagePngsDecode) {
  if (!fs::is_directory(kSharedMaps))
    GTEST_SKIP() << "shared map folder " << kSharedMaps << " is absent";
  // Sizes as reported by file(1) for the shared bitmaps.
  auto autolab = readImage(kSharedMaps / "stage" / "autolab.png");  // 1-bit grey
  ASSERT_TRUE(autolab.ok()) << autolab.error().describe();
  EXPECT_EQ(autolab->width, 809);
  EXPECT_EQ(autolab->height, 689);
  for (std::uint8_t p : autolab->pixels) ASSERT_TRUE(p == 0 || p == 255);
  auto cave = readImage(kSharedMaps / "stage" / "cave.png");
  ASSERT_TRUE(cave.ok());
  EXPECT_EQ(cave->width, 500);
  EXPECT_EQ(cave->height, 500);
}

TEST(ImageIoShared, RosPgmsDecodeWithTheirHeaderSizes) {
  if (!fs::is_directory(kSharedMaps))
    GTEST_SKIP() << "shared map folder " << kSharedMaps << " is absent";
  auto img = readImage(kSharedMaps / "ros" / "nav2_bringup" / "depot.pgm");
  ASSERT_TRUE(img.ok()) << img.error().describe();
  EXPECT_EQ(img->width, 604);
  EXPECT_EQ(img->height, 307);
  // P5 8-bit: the file is the header followed by exactly width*height bytes.
  std::ifstream is(kSharedMaps / "ros" / "nav2_bringup" / "depot.pgm", std::ios::binary);
  std::string all((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
  const std::string tail = all.substr(all.size() - img->pixels.size());
  EXPECT_EQ(std::string(img->pixels.begin(), img->pixels.end()), tail);
}

}  // namespace
}  // namespace hyposcope
