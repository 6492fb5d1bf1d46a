// Moving AI grid benchmark maps (.map) and scenarios (.scen), movingai.com/benchmarks/formats.html.
// Conventions in docs/formats.md, "Moving AI maps and scenarios".
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hyposcope/world/map_io.hpp"
#include "hyposcope/world/png_codec.hpp"

namespace hyposcope {
namespace {

// Swamp ('S') is passable at a cost: the middle of the traversable range.
constexpr std::uint8_t kSwampCost = 128;

Result<std::vector<std::string>> readLines(const std::filesystem::path& file, const char* what) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    return makeError(ErrorKind::Io,
                     file.string() + ": no such file (expected a Moving AI " + what + ")");
  }
  std::ifstream is(file, std::ios::binary);
  if (!is) return makeError(ErrorKind::Io, file.string() + ": cannot open for reading");
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(is, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();  // CRLF files
    lines.push_back(std::move(line));
  }
  if (is.bad()) return makeError(ErrorKind::Io, file.string() + ": read failed");
  return lines;
}

Error lineError(ErrorKind kind, const std::filesystem::path& file, std::size_t index,
                const std::string& what) {
  return makeError(kind, file.string() + ":" + std::to_string(index + 1) + ": " + what);
}

bool parseInt(std::string_view s, std::int64_t& out) {
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

bool parseReal(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(out);
}

std::vector<std::string> splitFields(const std::string& line, bool tabs) {
  std::vector<std::string> fields;
  if (tabs) {
    std::string field;
    std::stringstream ss(line);
    while (std::getline(ss, field, '\t')) fields.push_back(field);
    if (!line.empty() && line.back() == '\t') fields.emplace_back();
  } else {
    std::istringstream ss(line);
    std::string field;
    while (ss >> field) fields.push_back(field);
  }
  return fields;
}

bool isBlank(const std::string& s) {
  return s.find_first_not_of(" \t") == std::string::npos;
}

std::string formatReal(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace

Result<CostMap> readMovingAiMap(const std::filesystem::path& file, double resolution) {
  auto read = readLines(file, "map");
  if (!read.ok()) return read.error();
  const std::vector<std::string>& lines = *read;
  std::int64_t width = -1, height = -1;
  std::size_t i = 0;
  bool sawType = false;
  // Header: "type octile", "height H", "width W" (either order), then "map".
  for (; i < lines.size(); ++i) {
    std::istringstream ss(lines[i]);
    std::string key, value, extra;
    ss >> key >> value >> extra;
    if (key == "map" && value.empty()) break;
    if (!extra.empty() || value.empty()) {
      return lineError(
          ErrorKind::Parse, file, i,
          "expected 'type octile', 'height H', 'width W' or 'map', got '" + lines[i] + "'");
    }
    if (key == "type") {
      if (value != "octile") {
        return lineError(ErrorKind::Unsupported, file, i,
                         "map type '" + value + "' (expected octile)");
      }
      sawType = true;
    } else if (key == "height" || key == "width") {
      std::int64_t v = 0;
      if (!parseInt(value, v) || v <= 0) {
        return lineError(ErrorKind::Invalid, file, i,
                         key + ": expected a positive integer, got '" + value + "'");
      }
      (key == "height" ? height : width) = v;
    } else {
      return lineError(ErrorKind::Parse, file, i, "unknown header line '" + lines[i] + "'");
    }
  }
  if (i == lines.size())
    return makeError(ErrorKind::Parse, file.string() + ": no 'map' line ending the header");
  if (!sawType || width < 0 || height < 0) {
    return lineError(ErrorKind::Parse, file, i,
                     "header must give 'type octile', 'height H' and 'width W' before 'map'");
  }
  if (width > kMaxMapSide || height > kMaxMapSide || width * height > kMaxMapCells) {
    return makeError(ErrorKind::TooLarge, file.string() + ": map of " + std::to_string(width) +
                                              "x" + std::to_string(height) +
                                              " cells exceeds the limit (" +
                                              std::to_string(kMaxMapSide) + " per side, " +
                                              std::to_string(kMaxMapCells) + " cells)");
  }
  const std::size_t first = i + 1;
  if (lines.size() - first < static_cast<std::size_t>(height)) {
    return makeError(ErrorKind::Parse, file.string() + ": expected " + std::to_string(height) +
                                           " map rows after line " + std::to_string(i + 1) +
                                           ", found " + std::to_string(lines.size() - first));
  }
  for (std::size_t k = first + static_cast<std::size_t>(height); k < lines.size(); ++k) {
    if (!isBlank(lines[k])) {
      return lineError(ErrorKind::Parse, file, k,
                       "more than height = " + std::to_string(height) + " map rows");
    }
  }
  auto created =
      CostMap::create(static_cast<int>(width), static_cast<int>(height), resolution, Pose2{});
  if (!created.ok())
    return makeError(created.error().kind, file.string() + ": " + created.error().message);
  CostMap map = std::move(created).value();
  auto& cells = map.mutableData();
  for (std::int64_t row = 0; row < height; ++row) {
    const std::size_t li = first + static_cast<std::size_t>(row);
    const std::string& s = lines[li];
    if (static_cast<std::int64_t>(s.size()) != width) {
      return lineError(ErrorKind::Parse, file, li,
                       "map row of " + std::to_string(s.size()) +
                           " characters, expected width = " + std::to_string(width));
    }
    const std::size_t y = static_cast<std::size_t>(height - 1 - row);  // Moving AI row 0 is the top
    for (std::int64_t x = 0; x < width; ++x) {
      std::uint8_t cost = 0;
      switch (s[static_cast<std::size_t>(x)]) {
        case '.':
        case 'G':
          cost = kFreeCost;
          break;
        case '@':
        case 'O':
        case 'T':
        case 'W':
          cost = kLethalCost;
          break;
        case 'S':
          cost = kSwampCost;
          break;
        default:
          return lineError(ErrorKind::Parse, file, li,
                           "column " + std::to_string(x + 1) + ": unknown map character '" +
                               std::string(1, s[static_cast<std::size_t>(x)]) +
                               "' (expected . G @ O T S W)");
      }
      cells[y * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)] = cost;
    }
  }
  return map;
}

Result<void> writeMovingAiMap(const CostMap& map, const std::filesystem::path& file) {
  if (map.empty())
    return makeError(ErrorKind::Invalid, file.string() + ": cannot write an empty map");
  std::string out = "type octile\nheight " + std::to_string(map.height()) + "\nwidth " +
                    std::to_string(map.width()) + "\nmap\n";
  out.reserve(out.size() + map.cellCount() + static_cast<std::size_t>(map.height()));
  for (int row = 0; row < map.height(); ++row) {
    const int y = map.height() - 1 - row;
    for (int x = 0; x < map.width(); ++x) {
      const std::uint8_t c = map.cellCostUnchecked(x, y);
      // Nearest of free (0), swamp (128) and blocked (254); ties go to the costlier class and
      // unknown (255) is blocked.
      out.push_back(c < 64 ? '.' : c < 191 ? 'S' : '@');
    }
    out.push_back('\n');
  }
  return writeBytesFile({reinterpret_cast<const std::uint8_t*>(out.data()), out.size()}, file);
}

Result<std::vector<ScenarioEntry>> readScenario(const std::filesystem::path& file) {
  auto read = readLines(file, "scenario");
  if (!read.ok()) return read.error();
  const std::vector<std::string>& lines = *read;
  if (lines.empty())
    return makeError(ErrorKind::Parse, file.string() + ": empty file (expected 'version 1')");
  std::istringstream head(lines[0]);
  std::string word, version, extra;
  head >> word >> version >> extra;
  if (word != "version" || !extra.empty()) {
    return lineError(ErrorKind::Parse, file, 0,
                     "expected 'version 1' or 'version 1.0', got '" + lines[0] + "'");
  }
  bool tabs = false;
  if (version == "1") {
    tabs = true;  // the current dialect: TAB-separated, map names may contain spaces
  } else if (version != "1.0") {
    return lineError(ErrorKind::Version, file, 0,
                     "scenario version '" + version + "' (expected 1 or 1.0)");
  }
  std::vector<ScenarioEntry> entries;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (isBlank(lines[i])) continue;
    const auto f = splitFields(lines[i], tabs);
    if (f.size() != 9) {
      return lineError(ErrorKind::Parse, file, i,
                       "expected 9 " + std::string(tabs ? "tab" : "whitespace") +
                           "-separated fields (bucket map W H sx sy gx gy length), found " +
                           std::to_string(f.size()));
    }
    std::int64_t v[8] = {0};
    static const char* kNames[] = {"bucket",  "",        "map width", "map height",
                                   "start x", "start y", "goal x",    "goal y"};
    for (int k : {0, 2, 3, 4, 5, 6, 7}) {
      if (!parseInt(f[static_cast<std::size_t>(k)], v[k]) || v[k] < 0 || v[k] > kMaxMapSide) {
        return lineError(ErrorKind::Parse, file, i,
                         std::string(kNames[k]) + ": expected an integer in 0.." +
                             std::to_string(kMaxMapSide) + ", got '" +
                             f[static_cast<std::size_t>(k)] + "'");
      }
    }
    if (v[2] == 0 || v[3] == 0 || v[4] >= v[2] || v[6] >= v[2] || v[5] >= v[3] || v[7] >= v[3]) {
      return lineError(ErrorKind::Invalid, file, i,
                       "start and goal must lie inside the " + f[2] + "x" + f[3] + " map");
    }
    ScenarioEntry e;
    if (!parseReal(f[8], e.optimalLength) || e.optimalLength < 0.0) {
      return lineError(ErrorKind::Parse, file, i,
                       "optimal length: expected a finite number >= 0, got '" + f[8] + "'");
    }
    e.bucket = static_cast<int>(v[0]);
    e.map = f[1];
    e.mapWidth = static_cast<int>(v[2]);
    e.mapHeight = static_cast<int>(v[3]);
    e.startX = static_cast<int>(v[4]);
    e.startY = static_cast<int>(v[5]);
    e.goalX = static_cast<int>(v[6]);
    e.goalY = static_cast<int>(v[7]);
    entries.push_back(std::move(e));
  }
  return entries;
}

Result<void> writeScenario(const std::vector<ScenarioEntry>& entries,
                           const std::filesystem::path& file) {
  std::string out = "version 1\n";
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const ScenarioEntry& e = entries[i];
    if (e.map.empty() || e.map.find_first_of("\t\r\n") != std::string::npos) {
      return makeError(ErrorKind::Invalid,
                       file.string() + ": entry " + std::to_string(i) +
                           ": map name must be non-empty without tabs or line breaks");
    }
    if (!std::isfinite(e.optimalLength)) {
      return makeError(ErrorKind::Invalid, file.string() + ": entry " + std::to_string(i) +
                                               ": optimal length must be finite");
    }
    out += std::to_string(e.bucket) + '\t' + e.map + '\t' + std::to_string(e.mapWidth) + '\t' +
           std::to_string(e.mapHeight) + '\t' + std::to_string(e.startX) + '\t' +
           std::to_string(e.startY) + '\t' + std::to_string(e.goalX) + '\t' +
           std::to_string(e.goalY) + '\t' + formatReal(e.optimalLength) + '\n';
  }
  return writeBytesFile({reinterpret_cast<const std::uint8_t*>(out.data()), out.size()}, file);
}

}  // namespace hyposcope
