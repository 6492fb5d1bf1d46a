// PNG encoding and decoding with libpng, in memory.
//
// libpng reports errors by longjmp back to a setjmp point. To make that safe in C++, the functions
// that call setjmp (decodeRows, encodeRows) create no object with a non-trivial destructor: every
// vector and string they touch is owned by the caller and passed in by reference, and the caller
// destroys the libpng structs afterwards. A damaged file therefore becomes an Error naming the
// source, never a crash or a leak.
#include "hyposcope/world/png_codec.hpp"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include "hyposcope/world/cost_map.hpp"

namespace hyposcope {
namespace {

constexpr std::size_t kPngSignatureSize = 8;

struct PngErrorState {
  char message[256] = {0};
};

void onPngError(png_structp png, png_const_charp msg) {
  auto* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
  if (state != nullptr) std::snprintf(state->message, sizeof state->message, "%s", msg);
  png_longjmp(png, 1);
}

void onPngWarning(png_structp /*png*/, png_const_charp /*msg*/) {}

struct ReadCursor {
  const std::uint8_t* data = nullptr;
  std::size_t size = 0;
  std::size_t pos = 0;
};

void readFromMemory(png_structp png, png_bytep out, png_size_t length) {
  auto* cursor = static_cast<ReadCursor*>(png_get_io_ptr(png));
  if (cursor->size - cursor->pos < length)
    png_error(png, "unexpected end of data (truncated file)");
  std::memcpy(out, cursor->data + cursor->pos, length);
  cursor->pos += length;
}

void writeToVector(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + length);
}

void flushNothing(png_structp /*png*/) {}

enum class DecodeStatus { Ok, LibpngError, TooLarge };

struct DecodeBuffers {
  RgbaImage image;
  std::vector<png_bytep> rows;
  png_uint_32 width = 0;
  png_uint_32 height = 0;
};

// Calls setjmp; creates no object with a destructor (see the file comment).
DecodeStatus decodeRows(png_structp png, png_infop info, ReadCursor& cursor, DecodeBuffers& buf) {
  if (setjmp(png_jmpbuf(png))) return DecodeStatus::LibpngError;
  png_set_read_fn(png, &cursor, readFromMemory);
  // Lift libpng's own width/height limit (1e6) so that the explicit check below, which names our
  // limits and returns TooLarge, is the one that refuses big images.
  png_set_user_limits(png, PNG_UINT_31_MAX, PNG_UINT_31_MAX);
  png_read_info(png, info);

  buf.width = png_get_image_width(png, info);
  buf.height = png_get_image_height(png, info);
  if (buf.width == 0 || buf.height == 0 || buf.width > kMaxMapSide || buf.height > kMaxMapSide ||
      static_cast<std::int64_t>(buf.width) * buf.height > kMaxMapCells) {
    return DecodeStatus::TooLarge;  // before any pixel buffer is allocated
  }

  // Normalise every colour type and bit depth to 8-bit RGBA.
  const int colorType = png_get_color_type(png, info);
  const int bitDepth = png_get_bit_depth(png, info);
  const bool hasTrns = png_get_valid(png, info, PNG_INFO_tRNS) != 0;
  if (bitDepth == 16) {
#ifdef PNG_READ_SCALE_16_TO_8_SUPPORTED
    png_set_scale_16(png);  // v * 255 / 65535, rounded
#else
    png_set_strip_16(png);
#endif
  }
  if (colorType == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (colorType == PNG_COLOR_TYPE_GRAY && bitDepth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (hasTrns) png_set_tRNS_to_alpha(png);
  if (colorType == PNG_COLOR_TYPE_GRAY || colorType == PNG_COLOR_TYPE_GRAY_ALPHA)
    png_set_gray_to_rgb(png);
  if ((colorType & PNG_COLOR_MASK_ALPHA) == 0 && !hasTrns)
    png_set_filler(png, 0xFF, PNG_FILLER_AFTER);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  if (png_get_rowbytes(png, info) != static_cast<png_size_t>(buf.width) * 4) {
    png_error(png, "unexpected row layout after conversion to RGBA");
  }

  buf.image.width = static_cast<int>(buf.width);
  buf.image.height = static_cast<int>(buf.height);
  buf.image.pixels.resize(static_cast<std::size_t>(buf.width) * buf.height * 4);
  buf.rows.resize(buf.height);
  for (png_uint_32 y = 0; y < buf.height; ++y) {
    buf.rows[y] = buf.image.pixels.data() + static_cast<std::size_t>(y) * buf.width * 4;
  }
  png_read_image(png, buf.rows.data());
  png_read_end(png, nullptr);
  return DecodeStatus::Ok;
}

// Calls setjmp; creates no object with a destructor.
bool encodeRows(png_structp png, png_infop info, int width, int height, int colorType, PngEffort effort,
                std::vector<png_bytep>& rows, std::vector<std::uint8_t>& out) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, &out, writeToVector, flushNothing);
  if (effort == PngEffort::Fast) {
    png_set_compression_level(png, 1);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  }
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               colorType, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  return true;
}

// 8-bit PNG of `channels` bytes per pixel (1 grey, 4 RGBA), row 0 at the top.
Result<std::vector<std::uint8_t>> encodeChannels(int width, int height, int channels,
                                                 std::span<const std::uint8_t> pixels, PngEffort effort) {
  if (width <= 0 || height <= 0) {
    return makeError(ErrorKind::Invalid, "PNG encode: image of " + std::to_string(width) + "x" +
                                             std::to_string(height) +
                                             " pixels, expected at least 1x1");
  }
  if (width > kMaxMapSide || height > kMaxMapSide ||
      static_cast<std::int64_t>(width) * height > kMaxMapCells) {
    return makeError(ErrorKind::TooLarge, "PNG encode: " + std::to_string(width) + "x" +
                                              std::to_string(height) +
                                              " pixels exceeds the size limit");
  }
  const std::size_t rowBytes = static_cast<std::size_t>(width) * channels;
  const std::size_t expected = rowBytes * height;
  if (pixels.size() != expected) {
    return makeError(ErrorKind::Invalid, "PNG encode: " + std::to_string(pixels.size()) +
                                             " bytes of pixels, expected " +
                                             std::to_string(expected));
  }
  PngErrorState state;
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, onPngError, onPngWarning);
  if (png == nullptr)
    return makeError(ErrorKind::Io, "PNG encode: libpng could not allocate a write struct");
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return makeError(ErrorKind::Io, "PNG encode: libpng could not allocate an info struct");
  }
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    // libpng takes non-const row pointers but only reads them when writing.
    rows[static_cast<std::size_t>(y)] =
        const_cast<png_bytep>(pixels.data() + static_cast<std::size_t>(y) * rowBytes);
  }
  std::vector<std::uint8_t> out;
  const int colorType = channels == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGBA;
  const bool ok = encodeRows(png, info, width, height, colorType, effort, rows, out);
  png_destroy_write_struct(&png, &info);
  if (!ok) return makeError(ErrorKind::Io, std::string("PNG encode failed: ") + state.message);
  return out;
}

}  // namespace

Result<std::vector<std::uint8_t>> encodePng(const RgbaImage& image) {
  return encodeChannels(image.width, image.height, 4, image.pixels, PngEffort::Default);
}

Result<std::vector<std::uint8_t>> encodePng(const RgbaImage& image, PngEffort effort) {
  return encodeChannels(image.width, image.height, 4, image.pixels, effort);
}

Result<std::vector<std::uint8_t>> encodeGrayPng(int width, int height,
                                                std::span<const std::uint8_t> pixels) {
  return encodeChannels(width, height, 1, pixels, PngEffort::Default);
}

Result<RgbaImage> decodePng(std::span<const std::uint8_t> bytes, const std::string& sourceName) {
  if (bytes.size() < kPngSignatureSize || png_sig_cmp(bytes.data(), 0, kPngSignatureSize) != 0) {
    return makeError(ErrorKind::Parse,
                     sourceName + ": not a PNG file (expected the 8-byte PNG signature)");
  }
  // The IHDR chunk must come first; check its size against the limits before libpng reads on
  // (png_read_info reads every chunk up to the first IDAT).
  if (bytes.size() >= 24 && std::memcmp(bytes.data() + 12, "IHDR", 4) == 0) {
    auto be32 = [&](std::size_t at) {
      return (std::uint32_t{bytes[at]} << 24) | (std::uint32_t{bytes[at + 1]} << 16) |
             (std::uint32_t{bytes[at + 2]} << 8) | std::uint32_t{bytes[at + 3]};
    };
    const std::int64_t w = be32(16);
    const std::int64_t h = be32(20);
    if (w > kMaxMapSide || h > kMaxMapSide || w * h > kMaxMapCells) {
      return makeError(ErrorKind::TooLarge, sourceName + ": PNG of " + std::to_string(w) + "x" +
                                                std::to_string(h) + " pixels exceeds the limit (" +
                                                std::to_string(kMaxMapSide) + " per side, " +
                                                std::to_string(kMaxMapCells) + " pixels)");
    }
  }
  PngErrorState state;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, onPngError, onPngWarning);
  if (png == nullptr)
    return makeError(ErrorKind::Io, sourceName + ": libpng could not allocate a read struct");
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return makeError(ErrorKind::Io, sourceName + ": libpng could not allocate an info struct");
  }
  ReadCursor cursor{bytes.data(), bytes.size(), 0};
  DecodeBuffers buf;
  const DecodeStatus status = decodeRows(png, info, cursor, buf);
  png_destroy_read_struct(&png, &info, nullptr);
  switch (status) {
    case DecodeStatus::Ok:
      return std::move(buf.image);
    case DecodeStatus::TooLarge:
      return makeError(ErrorKind::TooLarge, sourceName + ": PNG of " + std::to_string(buf.width) +
                                                "x" + std::to_string(buf.height) +
                                                " pixels exceeds the limit (" +
                                                std::to_string(kMaxMapSide) + " per side, " +
                                                std::to_string(kMaxMapCells) + " pixels)");
    case DecodeStatus::LibpngError:
      break;
  }
  return makeError(ErrorKind::Corrupt, sourceName + ": damaged PNG: " + state.message);
}

Result<void> writeBytesFile(std::span<const std::uint8_t> bytes,
                            const std::filesystem::path& file) {
  std::ofstream os(file, std::ios::binary | std::ios::trunc);
  if (!os) return makeError(ErrorKind::Io, file.string() + ": cannot open for writing");
  os.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  os.close();
  if (!os) return makeError(ErrorKind::Io, file.string() + ": write failed");
  return {};
}

Result<void> writePngFile(const RgbaImage& image, const std::filesystem::path& file) {
  auto encoded = encodePng(image);
  if (!encoded.ok())
    return makeError(encoded.error().kind, file.string() + ": " + encoded.error().message);
  return writeBytesFile(*encoded, file);
}

}  // namespace hyposcope
