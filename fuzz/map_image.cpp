// The map image readers (PGM P2/P5 and PNG through libpng, chosen by content) and the pixel to
// cost conversion of a ROS map, in each mode: the input is the image file as it is, so shipped
// images are seeds as they are.
#include <string>

#include "fuzz_support.hpp"
#include "hyposcope/world/map_io.hpp"

using namespace hyposcope;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::writeScratch("image", fuzz::asText(data, size));
  static const char* const kModes[] = {"trinary\nnegate: 1", "scale\nfree_thresh: 0.25\noccupied_thresh: 0.9",
                                       "raw", "raw\nhyposcope_raw_costs: 1"};
  for (const char* mode : kModes) {
    const std::string yaml =
        std::string("image: image\nresolution: 0.05\norigin: [-1.5, 2.0, 0.3]\nmode: ") + mode + "\n";
    (void)readRosMap(fuzz::writeScratch("map.yaml", yaml));
  }
  return 0;
}
