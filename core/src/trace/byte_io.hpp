// Little-endian byte writing and bounds-checked reading for the trace format. The reader never
// touches a byte outside its span: every read checks the remaining length first and, on failure,
// latches an error (position and reason) and returns zeros from then on.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <vector>

namespace hyposcope::trace_detail {

class ByteWriter {
 public:
  explicit ByteWriter(std::vector<std::uint8_t>& out) : out_(out) {}

  void u8(std::uint8_t v) { out_.push_back(v); }
  void u16(std::uint16_t v) { fixed(v, 2); }
  void u32(std::uint32_t v) { fixed(v, 4); }
  void u64(std::uint64_t v) { fixed(v, 8); }
  void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void boolean(bool v) { out_.push_back(v ? 1 : 0); }
  void varint(std::uint64_t v) {
    while (v >= 0x80) {
      out_.push_back(static_cast<std::uint8_t>(v | 0x80));
      v >>= 7;
    }
    out_.push_back(static_cast<std::uint8_t>(v));
  }
  void zigzag(std::int64_t v) {
    varint((static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63));
  }
  // Node ids: varint(id + 1) modulo 2^32, so kNoNode (0xFFFFFFFF) is the single byte 0.
  void node(std::uint32_t id) { varint(static_cast<std::uint32_t>(id + 1u)); }
  void bytes(std::span<const std::uint8_t> b) {
    if (b.empty()) return;
    const std::size_t n = out_.size();
    out_.resize(n + b.size());  // resize + memcpy: vector::insert trips a GCC 12 -Wstringop-overflow false positive
    std::memcpy(out_.data() + n, b.data(), b.size());
  }
  void text(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    bytes({reinterpret_cast<const std::uint8_t*>(s.data()), s.size()});
  }

 private:
  void fixed(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  std::vector<std::uint8_t>& out_;
};

class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> bytes) : b_(bytes) {}

  [[nodiscard]] bool ok() const { return error_.empty(); }
  [[nodiscard]] const std::string& error() const { return error_; }
  [[nodiscard]] std::size_t errorPos() const { return errorPos_; }
  [[nodiscard]] std::size_t pos() const { return pos_; }
  [[nodiscard]] std::size_t remaining() const { return b_.size() - pos_; }
  [[nodiscard]] bool atEnd() const { return pos_ == b_.size(); }

  void fail(std::string why) {
    if (!ok()) return;
    error_ = std::move(why);
    errorPos_ = pos_;
    pos_ = b_.size();
  }

  std::uint8_t u8() {
    if (!need(1)) return 0;
    return b_[pos_++];
  }
  std::uint16_t u16() { return static_cast<std::uint16_t>(fixed(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(fixed(4)); }
  std::uint64_t u64() { return fixed(8); }
  float f32() { return std::bit_cast<float>(u32()); }
  double f64() { return std::bit_cast<double>(u64()); }
  bool boolean() {
    const std::uint8_t v = u8();
    if (v > 1) fail("boolean byte " + std::to_string(v) + " is neither 0 nor 1");
    return v == 1;
  }
  std::uint64_t varint() {
    std::uint64_t v = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      if (!need(1)) return 0;
      const std::uint8_t byte = b_[pos_++];
      if (shift == 63 && byte > 1) {
        fail("varint overflows 64 bits");
        return 0;
      }
      v |= static_cast<std::uint64_t>(byte & 0x7F) << shift;
      if ((byte & 0x80) == 0) return v;
    }
    fail("varint longer than 10 bytes");
    return 0;
  }
  std::uint32_t varint32(const char* field) {
    const std::uint64_t v = varint();
    if (v > 0xFFFFFFFFull) fail(std::string(field) + " does not fit 32 bits");
    return static_cast<std::uint32_t>(v);
  }
  std::int64_t zigzag() {
    const std::uint64_t u = varint();
    return static_cast<std::int64_t>((u >> 1) ^ (~(u & 1) + 1));
  }
  std::int32_t zigzag32(const char* field) {
    const std::int64_t v = zigzag();
    if (v < INT32_MIN || v > INT32_MAX) fail(std::string(field) + " does not fit 32 bits");
    return static_cast<std::int32_t>(v);
  }
  std::uint32_t node(const char* field) { return varint32(field) - 1u; }
  // An element count for a vector whose elements take at least `minElementBytes` each: refused
  // when the remaining bytes cannot hold it, so a damaged count never drives a large allocation.
  std::size_t count(std::size_t minElementBytes, const char* field) {
    const std::uint64_t n = varint();
    if (!ok()) return 0;
    if (n > remaining() / minElementBytes) {
      fail(std::string(field) + " count " + std::to_string(n) + " exceeds the remaining " +
           std::to_string(remaining()) + " bytes");
      return 0;
    }
    return static_cast<std::size_t>(n);
  }
  std::span<const std::uint8_t> bytes(std::size_t n) {
    if (!need(n)) return {};
    auto s = b_.subspan(pos_, n);
    pos_ += n;
    return s;
  }

 private:
  bool need(std::size_t n) {
    if (!ok()) return false;
    if (n > remaining()) {
      fail("truncated: needs " + std::to_string(n) + " bytes, " + std::to_string(remaining()) + " left");
      return false;
    }
    return true;
  }
  std::uint64_t fixed(int n) {
    if (!need(static_cast<std::size_t>(n))) return 0;
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(b_[pos_ + i]) << (8 * i);
    pos_ += static_cast<std::size_t>(n);
    return v;
  }

  std::span<const std::uint8_t> b_;
  std::size_t pos_ = 0;
  std::size_t errorPos_ = 0;
  std::string error_;
};

}  // namespace hyposcope::trace_detail
