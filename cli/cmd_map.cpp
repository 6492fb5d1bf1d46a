// hyposcope map info FILE [--json] [--resolution M]: what a map file holds, as the planner will
// see it (size, placement in the world and a cost histogram).
#include <array>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "args.hpp"
#include "commands.hpp"
#include "hyposcope/world/map_io.hpp"

namespace hyposcope::cli {
namespace {

constexpr const char* kMapHelp =
    "Usage: hyposcope map <subcommand> [options]\n\n"
    "Subcommands:\n"
    "  info FILE   print format, size, resolution, origin, world bounds and a cost histogram\n\n"
    "Run 'hyposcope map info --help' for its options.\n";

constexpr const char* kInfoHelp =
    "Usage: hyposcope map info FILE [--json] [--resolution M]\n\n"
    "FILE is a ROS map_server YAML (.yaml/.yml, with its PGM/PNG image) or a Moving AI map "
    "(.map).\n\n"
    "Options:\n"
    "  --json           print one JSON object instead of text\n"
    "  --resolution M   metres per cell for a Moving AI map (default 1)\n"
    "  --help           show this help\n\n"
    "Exit codes: 0 success, 1 the file could not be read, 2 bad usage.\n";

struct CostBin {
  const char* key;    // JSON name
  const char* label;  // text label
  int lo;
  int hi;
};

// Free, four costly bins, lethal and unknown: every cost 0..255 falls in exactly one bin.
constexpr std::array<CostBin, 7> kBins = {{{"free", "free (0)", 0, 0},
                                           {"costly_1_63", "costly 1-63", 1, 63},
                                           {"costly_64_127", "costly 64-127", 64, 127},
                                           {"costly_128_191", "costly 128-191", 128, 191},
                                           {"costly_192_253", "costly 192-253", 192, 253},
                                           {"lethal", "lethal (254)", 254, 254},
                                           {"unknown", "unknown (255)", 255, 255}}};

std::string rosModeName(RosMapMode m) {
  switch (m) {
    case RosMapMode::Trinary:
      return "trinary";
    case RosMapMode::Scale:
      return "scale";
    case RosMapMode::Raw:
      return "raw";
  }
  return "?";
}

std::string lowerExtension(const std::string& file) {
  std::string ext = std::filesystem::path(file).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// A one-line description of the file's format; for ROS maps it includes the conversion settings.
std::string describeFormat(const std::string& file) {
  const std::string ext = lowerExtension(file);
  if (ext == ".map") return "Moving AI octile map";
  std::ifstream is(file, std::ios::binary);
  std::stringstream ss;
  ss << is.rdbuf();
  auto meta = parseRosMapYaml(ss.str(), file);
  if (!meta.ok()) return "ROS map_server YAML";
  std::ostringstream os;
  os << "ROS map_server YAML (image " << meta->image << ", mode " << rosModeName(meta->mode)
     << ", negate " << (meta->negate ? 1 : 0) << ", occupied_thresh " << meta->occupiedThresh
     << ", free_thresh " << meta->freeThresh << ")";
  return os.str();
}

std::string percent(std::size_t n, std::size_t total) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f%%",
                total == 0 ? 0.0 : 100.0 * static_cast<double>(n) / static_cast<double>(total));
  return buf;
}

int runInfo(const Argv& argv) {
  Args args(argv, {"resolution"}, {"json"});
  if (!args.ok()) return usageError("map info", args.error());
  if (args.help()) {
    std::cout << kInfoHelp;
    return 0;
  }
  if (args.positional().size() != 1) return usageError("map info", "expected exactly one FILE");
  const std::string file = args.positional()[0];
  const auto resolution = args.number("resolution");
  if (!args.ok()) return usageError("map info", args.error());
  if (resolution && lowerExtension(file) != ".map") {
    return usageError("map info",
                      "--resolution applies to Moving AI .map files only (a ROS YAML has its own)");
  }
  auto map = resolution ? readMovingAiMap(file, *resolution) : loadCostMap(file);
  if (!map.ok()) {
    std::cerr << "hyposcope map info: " << map.error().describe() << "\n";
    return 1;
  }
  const CostMap& m = *map;
  const auto hist = m.histogram();
  std::array<std::size_t, kBins.size()> counts{};
  for (std::size_t b = 0; b < kBins.size(); ++b) {
    for (int c = kBins[b].lo; c <= kBins[b].hi; ++c) counts[b] += hist[static_cast<std::size_t>(c)];
  }
  const Bounds2 bounds = m.worldBounds();
  const std::string format = describeFormat(file);
  if (args.has("json")) {
    nlohmann::json j;
    j["file"] = file;
    j["format"] = lowerExtension(file) == ".map" ? "movingai" : "ros";
    j["format_description"] = format;
    j["width_cells"] = m.width();
    j["height_cells"] = m.height();
    j["cells"] = m.cellCount();
    j["resolution"] = m.resolution();
    j["width_m"] = m.width() * m.resolution();
    j["height_m"] = m.height() * m.resolution();
    j["origin"] = {{"x", m.origin().x}, {"y", m.origin().y}, {"yaw", m.origin().yaw}};
    j["bounds"] = {{"min_x", bounds.minX},
                   {"min_y", bounds.minY},
                   {"max_x", bounds.maxX},
                   {"max_y", bounds.maxY}};
    nlohmann::json h = nlohmann::json::object();
    for (std::size_t b = 0; b < kBins.size(); ++b) {
      h[kBins[b].key] = {{"min_cost", kBins[b].lo},
                         {"max_cost", kBins[b].hi},
                         {"count", counts[b]},
                         {"percent", m.cellCount() == 0 ? 0.0
                                                        : 100.0 * static_cast<double>(counts[b]) /
                                                              static_cast<double>(m.cellCount())}};
    }
    j["histogram"] = h;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << "file:        " << file << "\n"
            << "format:      " << format << "\n"
            << "size:        " << m.width() << " x " << m.height() << " cells (" << m.cellCount()
            << "), " << m.width() * m.resolution() << " x " << m.height() * m.resolution() << " m\n"
            << "resolution:  " << m.resolution() << " m/cell\n"
            << "origin:      x " << m.origin().x << ", y " << m.origin().y << ", yaw "
            << m.origin().yaw << "\n"
            << "bounds:      x " << bounds.minX << " .. " << bounds.maxX << ", y " << bounds.minY
            << " .. " << bounds.maxY << " m\n"
            << "costs:\n";
  for (std::size_t b = 0; b < kBins.size(); ++b) {
    char line[96];
    std::snprintf(line, sizeof line, "  %-16s %12zu  %8s\n", kBins[b].label, counts[b],
                  percent(counts[b], m.cellCount()).c_str());
    std::cout << line;
  }
  return 0;
}

}  // namespace

int runMap(const Argv& argv) {
  if (argv.empty()) return usageError("map", "expected a subcommand (info)");
  if (argv[0] == "info") return runInfo(Argv(argv.begin() + 1, argv.end()));
  Args args(argv, {}, {});
  if (args.help()) {
    std::cout << kMapHelp;
    return 0;
  }
  return usageError("map", "unknown subcommand '" + argv[0] + "' (expected info)");
}

}  // namespace hyposcope::cli
