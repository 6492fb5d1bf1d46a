// Format version 1's event records (docs/trace_format.md, "Event record, version 1"), read and no
// longer written: every record is the kind (a u8), zigzag(seq - previous seq) with the first record
// relative to the chunk's first seq, varint context, time, then every field in declaration order.
// No other chunk state and no padding. tests/data/traces/trace_v1.hpstrace is a file of them.
#include <string>
#include <utility>

#include "trace/byte_io.hpp"
#include "trace/event_codec_internal.hpp"

namespace hyposcope::trace_detail {

Result<void> decodeRecordsV1(ByteReader& r, std::uint64_t firstSeq, std::uint32_t count, const std::string& where,
                             std::vector<Event>& events) {
  std::uint64_t prev = firstSeq;
  std::int64_t prevNs = 0;
  for (std::uint32_t i = 0; i < count; ++i) {
    const std::size_t start = r.pos();
    const std::uint8_t kind = r.u8();
    Event e;
    if (r.ok() && kind >= kEventKindCount) r.fail("unknown event kind " + std::to_string(kind));
    e.seq = prev + static_cast<std::uint64_t>(r.zigzag());
    e.context = r.varint32("context");
    e.time = decodeTime(r, prevNs);
    if (r.ok()) e.payload = decodeFields(kind, r);
    if (!r.ok()) return recordError(where, i, start, r);
    prev = e.seq;
    events.push_back(std::move(e));
  }
  return {};
}

}  // namespace hyposcope::trace_detail
