// The trace reader on a file: open (header, metadata, footer index or a recovery scan), every
// chunk decoded, the Trace summaries built (what Trace::load does), and the in-memory reader
// over the same bytes.
#include "fuzz_support.hpp"
#include "hyposcope/trace/trace.hpp"
#include "hyposcope/trace/trace_file.hpp"

using namespace hyposcope;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = fuzz::writeScratch("input.hpstrace", fuzz::asText(data, size));
  if (auto trace = TraceFile::open(file)) {
    for (std::size_t i = 0; i < trace->chunks().size(); ++i) (void)trace->readChunk(i);
    (void)trace->readEvents(trace->eventCount() / 2, trace->eventCount());
    (void)Trace::fromFile(*trace);
  }
  (void)TraceFile::openBytes(std::vector<std::uint8_t>(data, data + size));
  return 0;
}
