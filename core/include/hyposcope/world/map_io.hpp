// Reading and writing cost maps in formats people already have.
// ROS map_server YAML + PGM/PNG, Moving AI .map and .scen. Conventions in docs/formats.md.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "hyposcope/world/cost_map.hpp"
#include "hyposcope/base/result.hpp"

namespace hyposcope {

// ---- Grey images (PGM P2/P5, 8- or 16-bit; PNG grey, grey+alpha, RGB, RGBA, palette). Row 0 is the top.
struct GrayImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // row-major, top row first; colour images are averaged to grey
  bool operator==(const GrayImage&) const = default;
};
[[nodiscard]] Result<GrayImage> readImage(const std::filesystem::path& file);  // by content (magic bytes)
[[nodiscard]] Result<void> writePgm(const GrayImage& image, const std::filesystem::path& file);
[[nodiscard]] Result<void> writePng(const GrayImage& image, const std::filesystem::path& file);

// ---- ROS map_server YAML
enum class RosMapMode { Trinary, Scale, Raw };
struct RosMapMeta {
  std::string image;            // as written in the YAML
  double resolution = 0.05;
  Pose2 origin;
  bool negate = false;
  double occupiedThresh = 0.65;
  double freeThresh = 0.196;
  RosMapMode mode = RosMapMode::Trinary;
};
[[nodiscard]] Result<RosMapMeta> parseRosMapYaml(const std::string& text, const std::string& sourceName);
// Reads the YAML and its image and converts occupancy to costs (docs/formats.md, "ROS maps").
[[nodiscard]] Result<CostMap> readRosMap(const std::filesystem::path& yamlFile);
// Writes YAML + image (PGM or PNG by the image extension) so that readRosMap returns the same costs.
[[nodiscard]] Result<void> writeRosMap(const CostMap& map, const std::filesystem::path& yamlFile,
                                       const std::string& imageFileName);

// ---- Moving AI
[[nodiscard]] Result<CostMap> readMovingAiMap(const std::filesystem::path& file, double resolution = 1.0);
[[nodiscard]] Result<void> writeMovingAiMap(const CostMap& map, const std::filesystem::path& file);
struct ScenarioEntry {
  int bucket = 0;
  std::string map;
  int mapWidth = 0, mapHeight = 0;
  int startX = 0, startY = 0, goalX = 0, goalY = 0;  // Moving AI cells: x = column, y = row from the top
  double optimalLength = 0.0;
};
[[nodiscard]] Result<std::vector<ScenarioEntry>> readScenario(const std::filesystem::path& file);
[[nodiscard]] Result<void> writeScenario(const std::vector<ScenarioEntry>& entries, const std::filesystem::path& file);

// ---- Any supported map, chosen by extension: .yaml/.yml (ROS), .map (Moving AI).
[[nodiscard]] Result<CostMap> loadCostMap(const std::filesystem::path& file);

}  // namespace hyposcope
