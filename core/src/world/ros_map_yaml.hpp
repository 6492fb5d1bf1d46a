// The YAML half of a ROS map, read with yaml-cpp as map_server reads it; the rules (keys, ranges,
// messages) are in docs/formats.md, section "ROS maps", "The YAML file".
#pragma once

#include <string>

#include "hyposcope/base/result.hpp"
#include "hyposcope/world/map_io.hpp"

namespace hyposcope {

// hyposcope's own YAML key: in mode raw, pixel values are costs 0..255 on our scale (written by
// writeRosMap when the costs cannot be expressed in trinary mode). map_server ignores it.
inline constexpr const char* kRawCostsKey = "hyposcope_raw_costs";

struct RosMapYaml {
  RosMapMeta meta;
  bool rawCosts = false;  // hyposcope_raw_costs
};

// Shortest text that reads back as the same double (std::to_chars), for YAML values and messages.
[[nodiscard]] std::string formatShortestDouble(double v);

// Never throws: yaml-cpp's exceptions become Parse errors naming `source` and the line.
[[nodiscard]] Result<RosMapYaml> readRosMapYamlText(const std::string& text,
                                                    const std::string& source);

}  // namespace hyposcope
