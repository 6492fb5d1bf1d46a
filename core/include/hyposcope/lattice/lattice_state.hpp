// A discretised vehicle state on the lattice: position index, heading index and speed index.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>

namespace hyposcope {

inline constexpr int kNumHeadings = 16;

struct LatticeState {
  std::int32_t x = 0;        // lattice column (world x = lattice origin x + x * spacing)
  std::int32_t y = 0;        // lattice row
  std::uint8_t heading = 0;  // 0..kNumHeadings-1, see headingAngle()
  std::uint8_t speed = 0;    // index into LatticeParams::speedLevels
  bool operator==(const LatticeState&) const = default;
};

// A 64-bit key unique for every state with |x|, |y| < 2^23.
[[nodiscard]] inline std::uint64_t packState(const LatticeState& s) {
  const auto ux = static_cast<std::uint64_t>(static_cast<std::uint32_t>(s.x + (1 << 23)) & 0xFFFFFFu);
  const auto uy = static_cast<std::uint64_t>(static_cast<std::uint32_t>(s.y + (1 << 23)) & 0xFFFFFFu);
  return (ux << 40) | (uy << 16) | (static_cast<std::uint64_t>(s.heading) << 8) | s.speed;
}

struct LatticeStateHash {
  std::size_t operator()(const LatticeState& s) const noexcept {
    std::uint64_t k = packState(s);
    k ^= k >> 33;
    k *= 0xff51afd7ed558ccdULL;
    k ^= k >> 33;
    return static_cast<std::size_t>(k);
  }
};

}  // namespace hyposcope
