// ROS map_server maps: a YAML file (read in ros_map_yaml.cpp) plus a PGM or PNG image. The
// conversion follows ROS1 map_server (image_loader.cpp) and is described, with the Nav2
// differences, in docs/formats.md, section "ROS maps".
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hyposcope/world/map_io.hpp"
#include "hyposcope/world/png_codec.hpp"
#include "ros_map_yaml.hpp"

namespace hyposcope {
namespace {

// The image as map_server sees it: per pixel the sum of the averaged channels and the alpha.
struct MapImage {
  int width = 0;
  int height = 0;
  int channels = 1;  // 1 grey (PGM, or a PNG without alpha averaged to grey), 3 RGB, 4 with alpha
  bool hasAlpha = false;  // PNG colour type grey+alpha or RGBA
  RgbaImage rgba;         // when the source is a PNG
  GrayImage gray;         // when the source is a PGM
};

Result<MapImage> loadMapImage(const std::filesystem::path& file) {
  std::ifstream is(file, std::ios::binary);
  if (!is) return makeError(ErrorKind::Io, file.string() + ": cannot open the map image");
  unsigned char head[26] = {0};
  is.read(reinterpret_cast<char*>(head), sizeof head);
  const auto got = is.gcount();
  MapImage img;
  if (got >= 8 && head[0] == 0x89 && head[1] == 'P' && head[2] == 'N' && head[3] == 'G') {
    is.seekg(0);
    is.clear();
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(is)),
                                    std::istreambuf_iterator<char>());
    auto rgba = decodePng(bytes, file.string());
    if (!rgba.ok()) return rgba.error();
    const int colorType = got >= 26 ? head[25] : 0;  // IHDR colour type
    img.hasAlpha = colorType == 4 || colorType == 6;
    img.rgba = std::move(rgba).value();
    img.width = img.rgba.width;
    img.height = img.rgba.height;
    img.channels = (colorType == 2 || colorType == 3 || colorType == 6) ? 3 : 1;
    return img;
  }
  auto gray = readImage(file);
  if (!gray.ok()) return gray.error();
  img.gray = std::move(gray).value();
  img.width = img.gray.width;
  img.height = img.gray.height;
  return img;
}

// Mean of the channels map_server averages, on 0..255; alpha is averaged in for trinary mode.
double pixelMean(const MapImage& img, std::size_t i, RosMapMode mode, int& alpha) {
  alpha = 255;
  if (img.rgba.pixels.empty()) return img.gray.pixels[i];
  const std::uint8_t* p = &img.rgba.pixels[4 * i];
  if (img.hasAlpha) alpha = p[3];
  double sum = img.channels == 3 ? double(p[0]) + p[1] + p[2] : double(p[0]);
  int n = img.channels == 3 ? 3 : 1;
  if (img.hasAlpha && mode == RosMapMode::Trinary) {
    sum = img.channels == 3 ? sum + p[3] : 3.0 * p[0] + p[3];  // SDL expands grey+alpha to RGBA
    n = 4;
  }
  return sum / n;
}

// map_server's 0..100 occupancy value (1..99 between the thresholds) on our cost scale.
std::uint8_t occupancyValueToCost(int value) {
  if (value <= 0) return kFreeCost;
  if (value >= 100) return kLethalCost;
  const long c = std::lround(value * 253.0 / 100.0);
  return static_cast<std::uint8_t>(std::clamp<long>(c, 1, kMaxTraversableCost));
}

}  // namespace

Result<CostMap> readRosMap(const std::filesystem::path& yamlFile) {
  const std::string source = yamlFile.string();
  std::ifstream is(yamlFile, std::ios::binary);
  if (!is) return makeError(ErrorKind::Io, source + ": cannot open the map YAML");
  std::stringstream text;
  text << is.rdbuf();
  auto parsed = readRosMapYamlText(text.str(), source);
  if (!parsed.ok()) return parsed.error();
  const RosMapMeta& meta = parsed->meta;
  std::filesystem::path imagePath = meta.image;
  if (imagePath.is_relative()) imagePath = yamlFile.parent_path() / imagePath;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(imagePath, ec)) {
    return makeError(ErrorKind::Io, source + ": image '" + meta.image + "' not found (looked for " +
                                        imagePath.string() + ")");
  }
  auto image = loadMapImage(imagePath);
  if (!image.ok()) return image.error();
  auto created = CostMap::create(image->width, image->height, meta.resolution, meta.origin);
  if (!created.ok())
    return makeError(created.error().kind, source + ": " + created.error().message);
  CostMap map = std::move(created).value();
  auto& cells = map.mutableData();
  const int w = image->width;
  const int h = image->height;
  for (int j = 0; j < h; ++j) {
    const int y = h - 1 - j;  // image row 0 is the top; CostMap row 0 is the bottom
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(j) * w + x;
      int alpha = 255;
      double mean = pixelMean(*image, i, meta.mode, alpha);
      if (meta.negate) mean = 255.0 - mean;
      std::uint8_t cost = kUnknownCost;
      if (meta.mode == RosMapMode::Raw) {
        const int v = static_cast<int>(mean);  // map_server assigns the mean to an int
        if (parsed->rawCosts) {
          cost = static_cast<std::uint8_t>(v);
        } else if (v <= 100) {
          cost = occupancyValueToCost(v);
        } else if (v != 255) {
          return makeError(ErrorKind::Invalid,
                           source + ": mode raw, pixel (" + std::to_string(x) + ", " +
                               std::to_string(j) + ") of " + imagePath.string() + " is " +
                               std::to_string(v) +
                               ": expected 0..100 (occupancy) or 255 (unknown)");
        }
      } else {
        const double occ = (255.0 - mean) / 255.0;
        if (occ > meta.occupiedThresh) {
          cost = kLethalCost;
        } else if (occ < meta.freeThresh) {
          cost = kFreeCost;
        } else if (meta.mode == RosMapMode::Trinary || alpha == 0) {
          cost = kUnknownCost;
        } else {
          const double ratio = (occ - meta.freeThresh) / (meta.occupiedThresh - meta.freeThresh);
          cost = occupancyValueToCost(static_cast<int>(1 + 98 * ratio));
        }
      }
      cells[static_cast<std::size_t>(y) * w + x] = cost;
    }
  }
  return map;
}

Result<void> writeRosMap(const CostMap& map, const std::filesystem::path& yamlFile,
                         const std::string& imageFileName) {
  if (map.empty())
    return makeError(ErrorKind::Invalid, yamlFile.string() + ": cannot write an empty map");
  if (imageFileName.empty() || imageFileName.find_first_of("\"'\n\r#") != std::string::npos) {
    return makeError(ErrorKind::Invalid,
                     yamlFile.string() + ": image name '" + imageFileName +
                         "': expected a non-empty name without quotes, '#' or line breaks");
  }
  const std::string ext = std::filesystem::path(imageFileName).extension().string();
  if (ext != ".pgm" && ext != ".png") {
    return makeError(ErrorKind::Unsupported, yamlFile.string() + ": image name '" + imageFileName +
                                                 "': expected a .pgm or .png extension");
  }
  const auto hist = map.histogram();
  std::size_t special = hist[kFreeCost] + hist[kLethalCost] + hist[kUnknownCost];
  const bool trinary = special == map.cellCount();
  const int w = map.width();
  const int h = map.height();
  GrayImage img;
  img.width = w;
  img.height = h;
  img.pixels.resize(map.cellCount());
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const std::uint8_t c = map.cellCostUnchecked(x, y);
      std::uint8_t px = c;  // raw with hyposcope_raw_costs: the pixel is the cost
      if (trinary) px = c == kFreeCost ? 254 : c == kLethalCost ? 0 : 205;  // map_saver's values
      img.pixels[static_cast<std::size_t>(h - 1 - y) * w + x] = px;
    }
  }
  const std::filesystem::path imagePath = yamlFile.parent_path() / imageFileName;
  auto written = ext == ".pgm" ? writePgm(img, imagePath) : writePng(img, imagePath);
  if (!written.ok()) return written;
  std::ostringstream y;
  y << "# written by hyposcope; see docs/formats.md, \"ROS maps\"\n";
  y << "image: \"" << imageFileName << "\"\n";
  y << "mode: " << (trinary ? "trinary" : "raw") << "\n";
  y << "resolution: " << formatShortestDouble(map.resolution()) << "\n";
  y << "origin: [" << formatShortestDouble(map.origin().x) << ", "
    << formatShortestDouble(map.origin().y) << ", " << formatShortestDouble(map.origin().yaw)
    << "]\n";
  y << "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  if (!trinary)
    y << kRawCostsKey << ": 1  # pixel values are hyposcope costs 0..255, not occupancy 0..100\n";
  std::ofstream os(yamlFile, std::ios::binary | std::ios::trunc);
  if (!os) return makeError(ErrorKind::Io, yamlFile.string() + ": cannot open for writing");
  os << y.str();
  os.close();
  if (!os) return makeError(ErrorKind::Io, yamlFile.string() + ": write failed");
  return {};
}

}  // namespace hyposcope
