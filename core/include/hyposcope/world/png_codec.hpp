// PNG encoding and decoding of 8-bit RGBA images in memory (libpng). Used by map I/O, the
// renderer's snapshots and the server. Row 0 is the top of the image.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "hyposcope/base/result.hpp"

namespace hyposcope {

struct RgbaImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 4 bytes, top row first
  bool operator==(const RgbaImage&) const = default;
};

[[nodiscard]] Result<std::vector<std::uint8_t>> encodePng(const RgbaImage& image);
// How hard libpng works. Default: zlib level 6 with adaptive row filters (what files get). Fast:
// level 1 with the Up filter, for images made on request (the server's snapshots): several times
// faster on a search snapshot at about the same size (docs/server.md, "Measured").
enum class PngEffort : std::uint8_t { Default, Fast };
[[nodiscard]] Result<std::vector<std::uint8_t>> encodePng(const RgbaImage& image, PngEffort effort);
[[nodiscard]] Result<RgbaImage> decodePng(std::span<const std::uint8_t> bytes,
                                          const std::string& sourceName);
[[nodiscard]] Result<void> writePngFile(const RgbaImage& image, const std::filesystem::path& file);

// An 8-bit single-channel (grey) PNG: width * height bytes, top row first. Map images are written
// this way because ROS map_server averages an alpha channel into the grey value in trinary mode.
[[nodiscard]] Result<std::vector<std::uint8_t>> encodeGrayPng(int width, int height,
                                                              std::span<const std::uint8_t> pixels);
// Writes bytes to a file (binary, truncating); the error names the file.
[[nodiscard]] Result<void> writeBytesFile(std::span<const std::uint8_t> bytes,
                                          const std::filesystem::path& file);

}  // namespace hyposcope
