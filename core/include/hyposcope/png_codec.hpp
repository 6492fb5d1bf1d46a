// PNG encoding and decoding of 8-bit RGBA images in memory (libpng). Used by map I/O, the
// renderer's snapshots and the server. Row 0 is the top of the image.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "hyposcope/result.hpp"

namespace hyposcope {

struct RgbaImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 4 bytes, top row first
  bool operator==(const RgbaImage&) const = default;
};

[[nodiscard]] Result<std::vector<std::uint8_t>> encodePng(const RgbaImage& image);
[[nodiscard]] Result<RgbaImage> decodePng(std::span<const std::uint8_t> bytes, const std::string& sourceName);
[[nodiscard]] Result<void> writePngFile(const RgbaImage& image, const std::filesystem::path& file);

}  // namespace hyposcope
