// Grey images for map I/O: PGM (P2 plain, P5 binary, maxval 1..65535) and PNG (any colour type),
// detected by their magic bytes, never by the file name. See docs/formats.md.
#include <cctype>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>

#include "hyposcope/world/cost_map.hpp"
#include "hyposcope/world/map_io.hpp"
#include "hyposcope/world/png_codec.hpp"

namespace hyposcope {
namespace {

Result<std::vector<std::uint8_t>> readAllBytes(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    return makeError(ErrorKind::Io, file.string() + ": no such file (expected a PGM or PNG image)");
  }
  std::ifstream is(file, std::ios::binary);
  if (!is) return makeError(ErrorKind::Io, file.string() + ": cannot open for reading");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(is)),
                                  std::istreambuf_iterator<char>());
  if (is.bad()) return makeError(ErrorKind::Io, file.string() + ": read failed");
  return bytes;
}

// A cursor over a PGM header or plain raster: skips whitespace and '#' comments, reads unsigned
// decimal numbers without overflow.
class PgmScanner {
 public:
  PgmScanner(const std::vector<std::uint8_t>& bytes, std::size_t pos) : bytes_(bytes), pos_(pos) {}

  void skipSpaceAndComments() {
    while (pos_ < bytes_.size()) {
      const char c = static_cast<char>(bytes_[pos_]);
      if (c == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n' && bytes_[pos_] != '\r') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        ++pos_;
      } else {
        return;
      }
    }
  }

  // Reads a decimal number; false when none is there. Values above `cap` set `overflow`.
  bool number(std::int64_t cap, std::int64_t& value, bool& overflow) {
    skipSpaceAndComments();
    value = 0;
    overflow = false;
    const std::size_t start = pos_;
    while (pos_ < bytes_.size() && std::isdigit(bytes_[pos_])) {
      if (value <= cap) value = value * 10 + (bytes_[pos_] - '0');
      ++pos_;
    }
    if (value > cap) overflow = true;
    if (pos_ == start) return false;
    // A number must end at whitespace, a comment or the end of the data.
    return pos_ == bytes_.size() || std::isspace(bytes_[pos_]) || bytes_[pos_] == '#';
  }

  [[nodiscard]] std::size_t pos() const { return pos_; }
  void advance() { ++pos_; }
  [[nodiscard]] bool atEnd() const { return pos_ >= bytes_.size(); }

 private:
  const std::vector<std::uint8_t>& bytes_;
  std::size_t pos_;
};

std::uint8_t scaleTo8(std::int64_t v, std::int64_t maxval) {
  if (maxval == 255) return static_cast<std::uint8_t>(v);
  return static_cast<std::uint8_t>((v * 255 + maxval / 2) / maxval);  // rounded to nearest
}

Result<GrayImage> parsePgm(const std::vector<std::uint8_t>& bytes, const std::string& name) {
  const bool plain = bytes[1] == '2';
  PgmScanner scan(bytes, 2);
  std::int64_t width = 0, height = 0, maxval = 0;
  bool overflow = false;
  const std::int64_t sideCap = std::int64_t{1} << 40;
  if (!scan.number(sideCap, width, overflow) || !scan.number(sideCap, height, overflow)) {
    return makeError(ErrorKind::Parse,
                     name +
                         ": bad PGM header: expected 'P2' or 'P5', then width and height "
                         "as decimal numbers");
  }
  if (!scan.number(65535, maxval, overflow) || overflow || maxval < 1) {
    return makeError(ErrorKind::Parse, name +
                                           ": bad PGM header: expected maxval in 1..65535 after " +
                                           std::to_string(width) + "x" + std::to_string(height));
  }
  if (width <= 0 || height <= 0) {
    return makeError(ErrorKind::Invalid,
                     name + ": PGM of " + std::to_string(width) + "x" + std::to_string(height) +
                         " pixels: expected at least one pixel in each direction");
  }
  if (width > kMaxMapSide || height > kMaxMapSide || width * height > kMaxMapCells) {
    return makeError(ErrorKind::TooLarge,
                     name + ": PGM of " + std::to_string(width) + "x" + std::to_string(height) +
                         " pixels exceeds the limit (" + std::to_string(kMaxMapSide) +
                         " per side, " + std::to_string(kMaxMapCells) + " pixels)");
  }
  const std::size_t count = static_cast<std::size_t>(width * height);
  GrayImage img;
  img.width = static_cast<int>(width);
  img.height = static_cast<int>(height);
  if (!plain) {
    // Exactly one whitespace byte separates maxval from the raster.
    if (scan.atEnd() || !std::isspace(bytes[scan.pos()])) {
      return makeError(ErrorKind::Parse,
                       name + ": bad PGM header: expected one whitespace byte after maxval");
    }
    scan.advance();
    const std::size_t bytesPerSample = maxval < 256 ? 1 : 2;
    const std::size_t need = count * bytesPerSample;
    const std::size_t have = bytes.size() - scan.pos();
    if (have < need) {
      return makeError(ErrorKind::Parse, name + ": truncated PGM: expected " +
                                             std::to_string(need) + " bytes of pixel data for " +
                                             std::to_string(width) + "x" + std::to_string(height) +
                                             ", found " + std::to_string(have));
    }
    img.pixels.resize(count);
    const std::uint8_t* p = bytes.data() + scan.pos();
    for (std::size_t i = 0; i < count; ++i) {
      const std::int64_t v =
          bytesPerSample == 1 ? p[i] : (std::int64_t{p[2 * i]} << 8) | p[2 * i + 1];
      if (v > maxval) {
        return makeError(ErrorKind::Parse, name + ": PGM pixel " + std::to_string(i) +
                                               " has value " + std::to_string(v) +
                                               ", above maxval " + std::to_string(maxval));
      }
      img.pixels[i] = scaleTo8(v, maxval);
    }
    return img;
  }
  img.pixels.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    std::int64_t v = 0;
    if (!scan.number(maxval, v, overflow)) {
      if (scan.atEnd()) {
        return makeError(ErrorKind::Parse, name + ": truncated PGM: expected " +
                                               std::to_string(count) + " pixel values, found " +
                                               std::to_string(i));
      }
      return makeError(ErrorKind::Parse,
                       name + ": PGM pixel " + std::to_string(i) + ": expected a decimal number");
    }
    if (overflow) {
      return makeError(ErrorKind::Parse, name + ": PGM pixel " + std::to_string(i) +
                                             " is above maxval " + std::to_string(maxval));
    }
    img.pixels[i] = scaleTo8(v, maxval);
  }
  return img;
}

GrayImage rgbaToGray(const RgbaImage& rgba) {
  GrayImage g;
  g.width = rgba.width;
  g.height = rgba.height;
  g.pixels.resize(static_cast<std::size_t>(rgba.width) * rgba.height);
  for (std::size_t i = 0; i < g.pixels.size(); ++i) {
    const unsigned sum =
        unsigned{rgba.pixels[4 * i]} + rgba.pixels[4 * i + 1] + rgba.pixels[4 * i + 2];
    g.pixels[i] = static_cast<std::uint8_t>((sum + 1) / 3);  // mean of R, G, B rounded to nearest
  }
  return g;
}

Result<void> checkImage(const GrayImage& image, const std::filesystem::path& file) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() !=
          static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height)) {
    return makeError(ErrorKind::Invalid,
                     file.string() + ": image of " + std::to_string(image.width) + "x" +
                         std::to_string(image.height) + " with " +
                         std::to_string(image.pixels.size()) +
                         " pixels: expected at least 1x1 and width*height pixels");
  }
  if (image.width > kMaxMapSide || image.height > kMaxMapSide ||
      static_cast<std::int64_t>(image.width) * image.height > kMaxMapCells) {
    return makeError(ErrorKind::TooLarge, file.string() + ": image exceeds the size limit");
  }
  return {};
}

}  // namespace

Result<GrayImage> readImage(const std::filesystem::path& file) {
  auto bytes = readAllBytes(file);
  if (!bytes.ok()) return bytes.error();
  const std::vector<std::uint8_t>& b = *bytes;
  const std::string name = file.string();
  if (b.size() >= 8 && b[0] == 0x89 && b[1] == 'P' && b[2] == 'N' && b[3] == 'G') {
    auto rgba = decodePng(b, name);
    if (!rgba.ok()) return rgba.error();
    return rgbaToGray(*rgba);
  }
  if (b.size() >= 2 && b[0] == 'P' && (b[1] == '2' || b[1] == '5')) return parsePgm(b, name);
  if (b.size() >= 2 && b[0] == 'P' && b[1] >= '1' && b[1] <= '7') {
    return makeError(ErrorKind::Unsupported,
                     name + ": Netpbm type P" + std::string(1, static_cast<char>(b[1])) +
                         " is not supported (expected grey PGM P2 or P5, or PNG)");
  }
  return makeError(ErrorKind::Parse,
                   name + ": unknown image format (expected PGM 'P2'/'P5' or PNG magic bytes)");
}

Result<void> writePgm(const GrayImage& image, const std::filesystem::path& file) {
  if (auto r = checkImage(image, file); !r.ok()) return r;
  const std::string header =
      "P5\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n255\n";
  std::vector<std::uint8_t> bytes(header.begin(), header.end());
  bytes.insert(bytes.end(), image.pixels.begin(), image.pixels.end());
  return writeBytesFile(bytes, file);
}

Result<void> writePng(const GrayImage& image, const std::filesystem::path& file) {
  if (auto r = checkImage(image, file); !r.ok()) return r;
  auto encoded = encodeGrayPng(image.width, image.height, image.pixels);
  if (!encoded.ok())
    return makeError(encoded.error().kind, file.string() + ": " + encoded.error().message);
  return writeBytesFile(*encoded, file);
}

}  // namespace hyposcope
