// The Moving AI .scen reader (a version line, then one scenario per line).
#include "fuzz_support.hpp"
#include "hyposcope/world/map_io.hpp"

using namespace hyposcope;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)readScenario(fuzz::writeScratch("input.map.scen", fuzz::asText(data, size)));
  return 0;
}
