// The benchmark journal reader (runs.partial.jsonl: a header line, session and run lines, maybe an
// incomplete last line), then the resume check against a header of its own.
#include "bench/journal.hpp"
#include "fuzz_support.hpp"

using namespace hyposcope;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto journal = bench::readJournal(fuzz::writeScratch("runs.partial.jsonl", fuzz::asText(data, size)));
  if (journal && journal->has_value()) {
    const bench::JournalContents& contents = **journal;
    (void)bench::journalMismatch(contents, contents.header, RunEnvironment{}, {"p000.json", "p001.json"});
  }
  return 0;
}
