#include "trace/frame_reader.hpp"

#include <cstring>
#include <span>

#include "hyposcope/trace/trace_codec.hpp"
#include "trace/byte_io.hpp"

namespace hyposcope::trace_detail {

Error FrameReader::corrupt(std::uint64_t offset, const std::string& what) const {
  return makeError(ErrorKind::Corrupt, "trace '" + name + "': " + what + " at offset " + std::to_string(offset));
}

Result<FrameHeader> FrameReader::headerAt(std::uint64_t offset, std::uint64_t limit) const {
  std::uint8_t buf[kTraceFrameHeaderSize];
  if (offset > limit || limit - offset < kTraceFrameHeaderSize || !src.read(offset, buf, sizeof buf)) {
    return corrupt(offset, "truncated frame header");
  }
  auto h = parseFrameHeader(buf);
  if (!h) return corrupt(offset, h.error().message);
  if (h->storedSize > limit - offset - kTraceFrameHeaderSize) {
    return corrupt(offset, "frame of " + std::to_string(h->storedSize) + " payload bytes runs past byte " +
                               std::to_string(limit));
  }
  return h;
}

Result<std::vector<std::uint8_t>> FrameReader::payloadAt(std::uint64_t offset, const FrameHeader& h) const {
  std::vector<std::uint8_t> stored(h.storedSize);  // bounded by the source size (headerAt)
  if (!src.read(offset + kTraceFrameHeaderSize, stored.data(), stored.size())) {
    return corrupt(offset, "unreadable frame payload");
  }
  auto raw = unpackPayload(h, stored);
  if (!raw) return corrupt(offset, raw.error().message);
  return raw;
}

Result<TraceFileHead> readTraceFileHead(const FrameReader& reader, bool* incomplete) {
  const Source& src = reader.src;
  const std::string& name = reader.name;
  const std::uint64_t size = src.size();
  bool short_ = false;
  auto truncated = [&](std::uint64_t offset, const std::string& what) {
    short_ = true;
    return reader.corrupt(offset, what);
  };
  auto result = [&]() -> Result<TraceFileHead> {
    TraceFileHead head;
    std::uint8_t fixed[kHeaderFixedSize];
    if (size < 8 || !src.read(0, fixed, 8) || std::memcmp(fixed, kTraceFileMagic.data(), 8) != 0) {
      if (size < 8 && src.read(0, fixed, size) && std::memcmp(fixed, kTraceFileMagic.data(), size) == 0) {
        if (size == 0) short_ = true;
        if (size > 0) return truncated(0, "truncated header (" + std::to_string(size) + " bytes)");
      }
      return makeError(ErrorKind::Parse, "trace '" + name + "': not a hyposcope trace (no HPSTRACE magic at offset 0)");
    }
    if (size < sizeof fixed || !src.read(0, fixed, sizeof fixed)) return truncated(0, "truncated header");
    ByteReader r(fixed);
    (void)r.bytes(8);
    head.version = r.u32();
    const std::uint32_t writerLen = r.u32();
    if (head.version < kTraceOldestReadVersion || head.version > kTraceFormatVersion) {
      return makeError(ErrorKind::Version,
                       "trace '" + name + "': format version " + std::to_string(head.version) +
                           (head.version > kTraceFormatVersion ? " is newer than" : " is not known to") +
                           " this reader (it reads versions " + std::to_string(kTraceOldestReadVersion) + " to " +
                           std::to_string(kTraceFormatVersion) + "); written by a different hyposcope");
    }
    if (writerLen > kTraceMaxWriterBytes) return reader.corrupt(12, "writer string length " + std::to_string(writerLen));
    const std::uint64_t headerSize = sizeof fixed + writerLen + 4;
    if (size < headerSize) return truncated(0, "truncated header");
    std::vector<std::uint8_t> header(headerSize);
    if (!src.read(0, header.data(), header.size())) return reader.corrupt(0, "unreadable header");
    const std::span<const std::uint8_t> hs(header);
    ByteReader hr{hs.subspan(headerSize - 4)};
    if (hr.u32() != traceCrc32(hs.first(headerSize - 4))) return reader.corrupt(0, "header CRC mismatch");
    head.writer.assign(header.begin() + sizeof fixed, header.begin() + sizeof fixed + writerLen);

    if (size - headerSize < kTraceFrameHeaderSize) return truncated(headerSize, "truncated frame header");
    auto mh = reader.headerAt(headerSize, size);
    if (!mh) {
      std::uint8_t buf[kTraceFrameHeaderSize];
      // A valid header whose payload is not all there yet: the writer is still writing it.
      if (src.read(headerSize, buf, sizeof buf) && parseFrameHeader(buf).ok()) short_ = true;
      return mh.error();
    }
    if (mh->type != TraceFrameType::Metadata) return reader.corrupt(headerSize, "expected the metadata frame");
    auto raw = reader.payloadAt(headerSize, *mh);
    if (!raw) return raw.error();
    head.metadata = nlohmann::json::parse(raw->begin(), raw->end(), nullptr, false);
    if (head.metadata.is_discarded()) return reader.corrupt(headerSize, "metadata is not valid JSON");
    head.eventsStart = headerSize + kTraceFrameHeaderSize + mh->storedSize;
    return head;
  }();
  if (incomplete) *incomplete = !result.ok() && short_;
  return result;
}

}  // namespace hyposcope::trace_detail
