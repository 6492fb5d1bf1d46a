// CRC-32 (IEEE 802.3), table-driven, one byte per step. Our own rather than zlib's so the core
// library links no compression library for checksums (zstd is used only for chunk payloads).
#include <array>

#include "hyposcope/trace_codec.hpp"

namespace hyposcope {
namespace {

constexpr std::array<std::uint32_t, 256> makeTable() {
  std::array<std::uint32_t, 256> t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? (0xEDB88320u ^ (c >> 1)) : (c >> 1);
    t[i] = c;
  }
  return t;
}
constexpr auto kTable = makeTable();

}  // namespace

std::uint32_t traceCrc32Update(std::uint32_t crc, std::span<const std::uint8_t> bytes) {
  std::uint32_t c = crc ^ 0xFFFFFFFFu;
  for (std::uint8_t b : bytes) c = kTable[(c ^ b) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

std::uint32_t traceCrc32(std::span<const std::uint8_t> bytes) { return traceCrc32Update(0, bytes); }

}  // namespace hyposcope
