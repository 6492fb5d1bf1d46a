// Small datasets on disk for the benchmark tests: random cluttered problems (planner_fixtures)
// written as problem JSON + PNG maps + index.json in a temporary folder, and ways to break them.
#pragma once

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

#include "hyposcope/world/map_io.hpp"
#include "hyposcope/problem/problem.hpp"
#include "planner_fixtures.hpp"

namespace hyposcope::testing {

namespace fs = std::filesystem;

// A folder under the temp directory, removed when the object goes away.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    static std::atomic<int> counter{0};
    path_ = fs::temp_directory_path() / ("hyposcope_" + tag + "_" + std::to_string(::getpid()) +
                                         "_" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// n problems p000.json ... with `maps` maps each (maps/pNNN_hK.yaml + .png), and index.json.
// Planning them without a deadline takes milliseconds, so results are deterministic.
inline void writeTinyDataset(const fs::path& dir, std::size_t n, std::size_t maps = 3,
                             std::uint64_t seed = 7) {
  fs::create_directories(dir / "maps");
  DatasetIndex index;
  index.name = "tiny";
  index.root = dir;
  for (std::size_t i = 0; i < n; ++i) {
    Problem p = randomProblem(seed + i, maps);
    std::string stem = std::to_string(i);
    stem = "p" + std::string(3 - std::min<std::size_t>(3, stem.size()), '0') + stem;
    p.name = stem;
    p.planner.timeLimit = 1.0;
    p.mapPaths.clear();
    for (std::size_t h = 0; h < maps; ++h) {
      const std::string base = stem + "_h" + std::to_string(h);
      const auto w = writeRosMap(p.world.at(h), dir / "maps" / (base + ".yaml"), base + ".png");
      if (!w.ok()) throw std::runtime_error(w.error().message);
      p.mapPaths.push_back("maps/" + base + ".yaml");
    }
    const fs::path file = dir / (stem + ".json");
    if (auto w = writeProblem(p, file); !w.ok()) throw std::runtime_error(w.error().message);
    index.problems.push_back(file);
  }
  if (auto w = writeDatasetIndex(index); !w.ok()) throw std::runtime_error(w.error().message);
}

inline std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

inline void writeAll(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

}  // namespace hyposcope::testing
