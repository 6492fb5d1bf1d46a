// The dataset index reader (index.json in a folder; the problems it lists must exist there).
#include "fuzz_support.hpp"
#include "hyposcope/problem/problem.hpp"

using namespace hyposcope;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool problemPresent = [] {
    fuzz::writeScratch("p000.json", "{}");
    return true;
  }();
  (void)problemPresent;
  (void)readDatasetIndex(fuzz::writeScratch("index.json", fuzz::asText(data, size)));
  (void)readDatasetIndex(fuzz::scratchDir());
  return 0;
}
