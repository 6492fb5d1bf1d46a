#include "trace/frame.hpp"

#include <zstd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "hyposcope/trace/trace_codec.hpp"
#include "trace/byte_io.hpp"

namespace hyposcope::trace_detail {
namespace {

std::string hex32(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}

}  // namespace

std::vector<std::uint8_t> encodeFileHeader(std::uint32_t version, const std::string& writer) {
  std::vector<std::uint8_t> out;
  out.reserve(kHeaderFixedSize + writer.size() + 4);  // also silences a GCC 12 -Wstringop-overflow false positive
  ByteWriter w(out);
  for (std::uint8_t b : kTraceFileMagic) w.u8(b);
  w.u32(version);
  const std::string clipped = writer.substr(0, kTraceMaxWriterBytes);
  w.text(clipped);
  w.u32(traceCrc32(out));
  return out;
}

PackedPayload packPayload(std::span<const std::uint8_t> raw, bool compress, int level, void* zstdContext,
                          std::vector<std::uint8_t>& scratch, std::size_t offset) {
  if (compress && !raw.empty()) {
    // `scratch` only grows, so zstd's output needs no zero-filling once it has its size.
    const std::size_t bound = offset + ZSTD_compressBound(raw.size());
    if (scratch.size() < bound) scratch.resize(bound);
    ZSTD_CCtx* ctx = zstdContext ? static_cast<ZSTD_CCtx*>(zstdContext) : ZSTD_createCCtx();
    const std::size_t n =
        ZSTD_compressCCtx(ctx, scratch.data() + offset, scratch.size() - offset, raw.data(), raw.size(), level);
    if (!zstdContext) ZSTD_freeCCtx(ctx);
    if (!ZSTD_isError(n) && n < raw.size()) return {TraceCodec::Zstd, {scratch.data() + offset, n}};
  }
  return {TraceCodec::Raw, raw};
}

std::array<std::uint8_t, kTraceFrameHeaderSize> encodeFrameHeader(TraceFrameType type, const PackedPayload& payload,
                                                                  std::size_t rawSize, std::uint64_t firstSeq,
                                                                  std::uint32_t eventCount) {
  std::array<std::uint8_t, kTraceFrameHeaderSize> h{};
  auto put = [&h](std::size_t at, std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) h[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v >> (8 * i));
  };
  std::memcpy(h.data(), kFrameMagic, 4);
  h[4] = static_cast<std::uint8_t>(type);
  h[5] = static_cast<std::uint8_t>(payload.codec);
  put(8, rawSize, 4);  // bytes 6..7 reserved, 0
  put(12, payload.stored.size(), 4);
  put(16, firstSeq, 8);
  put(24, eventCount, 4);
  put(28, traceCrc32(payload.stored), 4);
  put(32, traceCrc32(std::span<const std::uint8_t>(h.data(), 32)), 4);
  return h;
}

std::vector<std::uint8_t> encodeFrame(TraceFrameType type, std::span<const std::uint8_t> raw,
                                      std::uint64_t firstSeq, std::uint32_t eventCount, bool compress,
                                      int level, void* zstdContext) {
  std::vector<std::uint8_t> scratch;
  const PackedPayload packed = packPayload(raw, compress, level, zstdContext, scratch);
  const auto header = encodeFrameHeader(type, packed, raw.size(), firstSeq, eventCount);
  // One allocation of the frame's size, header and payload copied in. The earlier form, a vector
  // made from the header and then insert() of the payload at end(), allocated twice and made GCC 12
  // (-O1 and up) warn "__builtin_memcpy offset 36 is out of the bounds [0, 36]" [-Warray-bounds].
  // That was a false positive: the warned copy is insert()'s move of the elements after the
  // insertion point, of which there are none at end(); GCC reloads the vector's end pointer after
  // operator new (the returned vector's address has escaped, so the allocation might have changed
  // it) and warns on the branch where that count is not zero, which cannot run. The old form under
  // ASan + UBSan made no bad access, and on a vector that does not escape GCC 12 does not warn.
  std::vector<std::uint8_t> out(header.size() + packed.stored.size());
  std::memcpy(out.data(), header.data(), header.size());
  if (!packed.stored.empty()) std::memcpy(out.data() + header.size(), packed.stored.data(), packed.stored.size());
  return out;
}

Result<FrameHeader> parseFrameHeader(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < kTraceFrameHeaderSize) {
    return makeError(ErrorKind::Corrupt, "truncated frame header (" + std::to_string(bytes.size()) + " of " +
                                             std::to_string(kTraceFrameHeaderSize) + " bytes)");
  }
  ByteReader r(bytes.first(kTraceFrameHeaderSize));
  auto magic = r.bytes(4);
  if (std::memcmp(magic.data(), kFrameMagic, 4) != 0) return makeError(ErrorKind::Corrupt, "no frame magic");
  FrameHeader h;
  const std::uint8_t type = r.u8();
  const std::uint8_t codec = r.u8();
  const std::uint16_t reserved = r.u16();
  h.rawSize = r.u32();
  h.storedSize = r.u32();
  h.firstSeq = r.u64();
  h.eventCount = r.u32();
  h.payloadCrc = r.u32();
  const std::uint32_t headerCrc = r.u32();
  const std::uint32_t actual = traceCrc32(bytes.first(kTraceFrameHeaderSize - 4));
  if (headerCrc != actual) {
    return makeError(ErrorKind::Corrupt, "frame header CRC mismatch (stored " + hex32(headerCrc) + ", computed " +
                                             hex32(actual) + ")");
  }
  if (type < 1 || type > 4) return makeError(ErrorKind::Corrupt, "unknown frame type " + std::to_string(type));
  if (codec > 1) return makeError(ErrorKind::Corrupt, "unknown payload codec " + std::to_string(codec));
  if (reserved != 0) return makeError(ErrorKind::Corrupt, "reserved frame bytes are not zero");
  h.type = static_cast<TraceFrameType>(type);
  h.codec = static_cast<TraceCodec>(codec);
  if (h.rawSize > kTraceMaxFramePayload || h.storedSize > kTraceMaxFramePayload) {
    return makeError(ErrorKind::Corrupt, "frame payload size " + std::to_string(std::max(h.rawSize, h.storedSize)) +
                                             " exceeds the limit " + std::to_string(kTraceMaxFramePayload));
  }
  if (h.codec == TraceCodec::Raw && h.rawSize != h.storedSize) {
    return makeError(ErrorKind::Corrupt, "raw frame with stored size " + std::to_string(h.storedSize) +
                                             " != raw size " + std::to_string(h.rawSize));
  }
  return h;
}

Result<std::vector<std::uint8_t>> unpackPayload(const FrameHeader& h, std::span<const std::uint8_t> stored) {
  if (stored.size() != h.storedSize) {
    return makeError(ErrorKind::Corrupt, "payload has " + std::to_string(stored.size()) + " bytes, header says " +
                                             std::to_string(h.storedSize));
  }
  const std::uint32_t crc = traceCrc32(stored);
  if (crc != h.payloadCrc) {
    return makeError(ErrorKind::Corrupt, "payload CRC mismatch (stored " + hex32(h.payloadCrc) + ", computed " +
                                             hex32(crc) + ")");
  }
  if (h.codec == TraceCodec::Raw) return std::vector<std::uint8_t>(stored.begin(), stored.end());
  const unsigned long long declared = ZSTD_getFrameContentSize(stored.data(), stored.size());
  if (declared != h.rawSize) {
    return makeError(ErrorKind::Corrupt, "zstd payload does not declare the header's raw size " +
                                             std::to_string(h.rawSize));
  }
  std::vector<std::uint8_t> raw(h.rawSize);
  const std::size_t n = ZSTD_decompress(raw.data(), raw.size(), stored.data(), stored.size());
  if (ZSTD_isError(n)) return makeError(ErrorKind::Corrupt, std::string("zstd: ") + ZSTD_getErrorName(n));
  if (n != h.rawSize) {
    return makeError(ErrorKind::Corrupt, "zstd payload decompressed to " + std::to_string(n) + " bytes, expected " +
                                             std::to_string(h.rawSize));
  }
  return raw;
}

std::vector<std::uint8_t> encodeTrailer(const Trailer& t) {
  std::vector<std::uint8_t> out;
  ByteWriter w(out);
  w.u64(t.footerOffset);
  w.u64(t.bookmarksOffset);
  w.u32(traceCrc32(out));
  w.bytes(kTrailerMagic);
  return out;
}

bool parseTrailer(std::span<const std::uint8_t> bytes, Trailer& out) {
  if (bytes.size() != kTraceTrailerSize) return false;
  if (std::memcmp(bytes.data() + 20, kTrailerMagic, 4) != 0) return false;
  ByteReader r(bytes);
  out.footerOffset = r.u64();
  out.bookmarksOffset = r.u64();
  return r.u32() == traceCrc32(bytes.first(16));
}

std::vector<std::uint8_t> encodeFooter(const std::vector<FooterEntry>& entries) {
  std::vector<std::uint8_t> out;
  ByteWriter w(out);
  std::uint64_t total = 0;
  for (const auto& e : entries) total += e.eventCount;
  w.u32(static_cast<std::uint32_t>(kEventKindCount));
  w.u32(static_cast<std::uint32_t>(entries.size()));
  w.u64(total);
  for (const auto& e : entries) {
    w.u64(e.offset);
    w.u64(e.firstSeq);
    w.u32(e.eventCount);
    for (std::uint32_t c : e.kindCounts) w.u32(c);
  }
  return out;
}

Result<std::vector<FooterEntry>> decodeFooter(std::span<const std::uint8_t> raw) {
  ByteReader r(raw);
  const std::uint32_t kinds = r.u32();
  const std::uint32_t n = r.u32();
  const std::uint64_t total = r.u64();
  if (!r.ok()) return makeError(ErrorKind::Corrupt, "footer: " + r.error());
  if (kinds != kEventKindCount) {
    return makeError(ErrorKind::Corrupt, "footer lists " + std::to_string(kinds) + " event kinds, the format has " +
                                             std::to_string(kEventKindCount));
  }
  const std::size_t entrySize = 20 + 4 * kEventKindCount;
  if (r.remaining() != static_cast<std::size_t>(n) * entrySize) {
    return makeError(ErrorKind::Corrupt, "footer size does not match its " + std::to_string(n) + " entries");
  }
  std::vector<FooterEntry> entries(n);
  std::uint64_t sum = 0;
  for (auto& e : entries) {
    e.offset = r.u64();
    e.firstSeq = r.u64();
    e.eventCount = r.u32();
    std::uint64_t kindSum = 0;
    for (auto& c : e.kindCounts) kindSum += (c = r.u32());
    if (kindSum != e.eventCount) return makeError(ErrorKind::Corrupt, "footer kind counts do not add up");
    sum += e.eventCount;
  }
  if (sum != total) return makeError(ErrorKind::Corrupt, "footer event total does not match its entries");
  return entries;
}

std::vector<std::uint8_t> encodeBookmarks(const std::vector<TraceBookmark>& marks) {
  std::vector<std::uint8_t> out;
  ByteWriter w(out);
  w.u32(static_cast<std::uint32_t>(marks.size()));
  for (const auto& m : marks) {
    w.text(m.name.substr(0, kTraceMaxBookmarkName));
    w.u64(m.eventIndex);
  }
  return out;
}

Result<std::vector<TraceBookmark>> decodeBookmarks(std::span<const std::uint8_t> raw) {
  ByteReader r(raw);
  const std::uint32_t n = r.u32();
  if (r.ok() && n > r.remaining() / 12) return makeError(ErrorKind::Corrupt, "bookmark count exceeds the frame");
  std::vector<TraceBookmark> marks;
  marks.reserve(n);
  for (std::uint32_t i = 0; i < n && r.ok(); ++i) {
    const std::uint32_t len = r.u32();
    if (len > kTraceMaxBookmarkName) r.fail("bookmark name longer than " + std::to_string(kTraceMaxBookmarkName));
    auto name = r.bytes(len);
    const std::uint64_t index = r.u64();
    if (r.ok()) marks.push_back({std::string(name.begin(), name.end()), index});
  }
  if (r.ok() && !r.atEnd()) r.fail("bytes left over after the bookmarks");
  if (!r.ok()) return makeError(ErrorKind::Corrupt, "bookmarks: " + r.error());
  return marks;
}

void* newZstdContext() { return ZSTD_createCCtx(); }
void freeZstdContext(void* ctx) { ZSTD_freeCCtx(static_cast<ZSTD_CCtx*>(ctx)); }

}  // namespace hyposcope::trace_detail
