// The Moving AI .map reader (header, then H rows of W terrain characters).
#include "fuzz_support.hpp"
#include "hyposcope/world/map_io.hpp"

using namespace hyposcope;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)readMovingAiMap(fuzz::writeScratch("input.map", fuzz::asText(data, size)), 0.5);
  return 0;
}
