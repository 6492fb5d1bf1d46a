// Any supported cost map, chosen by the file extension (case-insensitive).
#include <algorithm>
#include <cctype>
#include <string>

#include "hyposcope/world/map_io.hpp"

namespace hyposcope {

Result<CostMap> loadCostMap(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext == ".yaml" || ext == ".yml") return readRosMap(file);
  if (ext == ".map") return readMovingAiMap(file);
  return makeError(ErrorKind::Unsupported,
                   file.string() + ": unknown map extension '" + ext +
                       "' (expected .yaml or .yml for ROS map_server, .map for Moving AI)");
}

}  // namespace hyposcope
