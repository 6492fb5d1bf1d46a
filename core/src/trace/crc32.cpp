// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320). Our own rather than zlib's so the core
// library links no compression library for checksums (zstd is used only for chunk payloads).
//
// The writer checksums every chunk on the planning thread, so this is on the recording path. Two
// implementations, which must agree bit for bit (tests/core/test_trace_codec.cpp):
//  - table-driven, eight bytes per step ("slicing by 8": table k holds the CRC of a byte followed
//    by k zero bytes), ~2 GB/s here but, in the middle of a search, slowed by misses on its 8 KiB
//    of tables;
//  - on x86-64 CPUs with PCLMULQDQ (checked at run time), folding by carry-less multiplication,
//    16 bytes at a time in four independent lanes, with no tables; many times faster.
//
// The folding, derived here so the constants can be checked. Read a byte string as a polynomial
// over GF(2), first bit (bit 0 of byte 0) of highest degree; the CRC register r after the string
// M (no initial value, no final xor) is M(x)·x^32 mod P(x). A 16-byte block X is, as a 128-bit
// lane pair, X = H·x^64 + L, H the first 8 bytes (the low lane). Moving X ahead of D more bits,
// X·x^D = H·x^(D+64) + L·x^D, is congruent mod P to H·(x^(D+64) mod P) + L·(x^D mod P): two
// carry-less 64x32-bit products, each under 96 bits, so the lanes never overflow. In this
// bit order the 128-bit product of a lane with a constant stored as reflect32(C) << 1 (bit j the
// coefficient of x^(32-j)) carries an extra factor x^32, so the constant for a shift by e is
// x^(e-32) mod P. At the end the 16-byte lane X is congruent to the whole prefix M mod P, so
// X·x^32 mod P, the table CRC of X's 16 bytes from register 0, is the CRC of M. An initial
// register value is the same as xoring it into the first four bytes.
#include <array>
#include <cstring>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define HYPOSCOPE_CRC_CLMUL 1
#endif

#include "hyposcope/trace/trace_codec.hpp"
#include "trace/frame.hpp"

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

// The raw register (no complement) after `n` more bytes, by table.
std::uint32_t tableRegister(std::uint32_t c, const std::uint8_t* p, std::size_t n) {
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
  return c;
}

#if defined(HYPOSCOPE_CRC_CLMUL)

// x^e mod P in the folding's constant form: reflect32(x^e mod P) << 1.
constexpr std::uint64_t foldConstant(int e) {
  std::uint64_t r = 1;  // normal bit order: bit d is the coefficient of x^d
  for (int i = 0; i < e; ++i) {
    r <<= 1;
    if (r & (std::uint64_t{1} << 32)) r ^= 0x104C11DB7u;
  }
  std::uint64_t reflected = 0;
  for (int d = 0; d < 32; ++d) {
    if (r & (std::uint64_t{1} << d)) reflected |= std::uint64_t{1} << (31 - d);
  }
  return reflected << 1;
}
// Low lane (H) and high lane (L) constants for moving a block ahead by 512 and by 128 bits.
constexpr std::uint64_t kFold512H = foldConstant(512 + 64 - 32), kFold512L = foldConstant(512 - 32);
constexpr std::uint64_t kFold128H = foldConstant(128 + 64 - 32), kFold128L = foldConstant(128 - 32);
// The constants of Intel's "Fast CRC computation for generic polynomials using PCLMULQDQ" for
// this polynomial, as a check of the derivation above.
static_assert(kFold128H == 0x1751997d0u && kFold128L == 0x0ccaa009eu);
static_assert(kFold512H == 0x154442bd4u && kFold512L == 0x1c6e41596u);

__attribute__((target("pclmul"))) inline __m128i fold(__m128i x, __m128i k, __m128i next) {
  return _mm_xor_si128(_mm_xor_si128(_mm_clmulepi64_si128(x, k, 0x00), _mm_clmulepi64_si128(x, k, 0x11)), next);
}

// The raw register after n >= 64 bytes.
__attribute__((target("pclmul"))) std::uint32_t clmulRegister(std::uint32_t c, const std::uint8_t* p,
                                                              std::size_t n) {
  auto load = [](const std::uint8_t* q) { return _mm_loadu_si128(reinterpret_cast<const __m128i*>(q)); };
  __m128i x0 = _mm_xor_si128(load(p), _mm_cvtsi32_si128(static_cast<int>(c)));
  __m128i x1 = load(p + 16), x2 = load(p + 32), x3 = load(p + 48);
  p += 64;
  n -= 64;
  const __m128i k512 = _mm_set_epi64x(static_cast<long long>(kFold512L), static_cast<long long>(kFold512H));
  for (; n >= 64; n -= 64, p += 64) {
    x0 = fold(x0, k512, load(p));
    x1 = fold(x1, k512, load(p + 16));
    x2 = fold(x2, k512, load(p + 32));
    x3 = fold(x3, k512, load(p + 48));
  }
  // The four lanes are x0·x^384 + x1·x^256 + x2·x^128 + x3: fold them into one.
  const __m128i k128 = _mm_set_epi64x(static_cast<long long>(kFold128L), static_cast<long long>(kFold128H));
  x3 = fold(fold(fold(x0, k128, x1), k128, x2), k128, x3);
  for (; n >= 16; n -= 16, p += 16) x3 = fold(x3, k128, load(p));
  std::uint8_t lane[16];
  _mm_storeu_si128(reinterpret_cast<__m128i*>(lane), x3);
  return tableRegister(tableRegister(0, lane, 16), p, n);
}

const bool kHaveClmul = __builtin_cpu_supports("pclmul");

#endif

}  // namespace

std::uint32_t traceCrc32Update(std::uint32_t crc, std::span<const std::uint8_t> bytes) {
  const std::uint32_t c = crc ^ 0xFFFFFFFFu;
#if defined(HYPOSCOPE_CRC_CLMUL)
  if (bytes.size() >= 64 && kHaveClmul) return clmulRegister(c, bytes.data(), bytes.size()) ^ 0xFFFFFFFFu;
#endif
  return tableRegister(c, bytes.data(), bytes.size()) ^ 0xFFFFFFFFu;
}

std::uint32_t traceCrc32(std::span<const std::uint8_t> bytes) { return traceCrc32Update(0, bytes); }

std::uint32_t trace_detail::crc32ByTables(std::uint32_t crc, std::span<const std::uint8_t> bytes) {
  return tableRegister(crc ^ 0xFFFFFFFFu, bytes.data(), bytes.size()) ^ 0xFFFFFFFFu;
}

bool trace_detail::crc32UsesClmul() {
#if defined(HYPOSCOPE_CRC_CLMUL)
  return kHaveClmul;
#else
  return false;
#endif
}

}  // namespace hyposcope
