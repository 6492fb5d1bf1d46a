// The ROS map YAML parser (yaml-cpp underneath, then hyposcope's key rules); a YAML it accepts is
// then read whole, with its image resolved next to it (tests/data/ros_yaml/tiny.pgm is there).
#include "fuzz_support.hpp"
#include "hyposcope/world/map_io.hpp"

using namespace hyposcope;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(fuzz::asText(data, size));
  auto meta = parseRosMapYaml(text, "input.yaml");
  if (meta && meta->image == "tiny.pgm") {
    static const bool copied = [] {
      std::filesystem::copy_file(fuzz::sourceDir() / "tests/data/ros_yaml/tiny.pgm", fuzz::scratchDir() / "tiny.pgm",
                                 std::filesystem::copy_options::overwrite_existing);
      return true;
    }();
    (void)copied;
    (void)readRosMap(fuzz::writeScratch("input.yaml", text));
  }
  return 0;
}
