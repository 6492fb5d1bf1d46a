// CRC-32 (IEEE 802.3), table-driven, eight bytes per step ("slicing by 8": table k holds the CRC
// of a byte followed by k zero bytes, so eight table lookups advance the CRC over eight bytes).
// Our own rather than zlib's so the core library links no compression library for checksums (zstd
// is used only for chunk payloads). The writer checksums every chunk it writes, so this is on the
// recording path: one byte per step ran at about 0.4 GB/s here, eight at several times that.
#include <array>
#include <cstring>

#include "hyposcope/trace_codec.hpp"

namespace hyposcope {
namespace {

using Tables = std::array<std::array<std::uint32_t, 256>, 8>;

constexpr Tables makeTables() {
  Tables t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? (0xEDB88320u ^ (c >> 1)) : (c >> 1);
    t[0][i] = c;
  }
  for (std::size_t k = 1; k < 8; ++k) {
    for (std::uint32_t i = 0; i < 256; ++i) t[k][i] = (t[k - 1][i] >> 8) ^ t[0][t[k - 1][i] & 0xFFu];
  }
  return t;
}
constexpr Tables kTables = makeTables();

}  // namespace

std::uint32_t traceCrc32Update(std::uint32_t crc, std::span<const std::uint8_t> bytes) {
  std::uint32_t c = crc ^ 0xFFFFFFFFu;
  const std::uint8_t* p = bytes.data();
  std::size_t n = bytes.size();
  const auto& t = kTables;
  for (; n >= 8; n -= 8, p += 8) {
    // Bytes in stream order; little-endian assembly so the arithmetic is the same on any host.
    const std::uint32_t lo = (static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
                              static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24) ^
                             c;
    const std::uint32_t hi = static_cast<std::uint32_t>(p[4]) | static_cast<std::uint32_t>(p[5]) << 8 |
                             static_cast<std::uint32_t>(p[6]) << 16 | static_cast<std::uint32_t>(p[7]) << 24;
    c = t[7][lo & 0xFFu] ^ t[6][(lo >> 8) & 0xFFu] ^ t[5][(lo >> 16) & 0xFFu] ^ t[4][lo >> 24] ^
        t[3][hi & 0xFFu] ^ t[2][(hi >> 8) & 0xFFu] ^ t[1][(hi >> 16) & 0xFFu] ^ t[0][hi >> 24];
  }
  for (; n > 0; --n, ++p) c = t[0][(c ^ *p) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

std::uint32_t traceCrc32(std::span<const std::uint8_t> bytes) { return traceCrc32Update(0, bytes); }

}  // namespace hyposcope
