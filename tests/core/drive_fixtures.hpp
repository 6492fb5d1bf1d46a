// The small drive scenario of the tests, tests/data/drives/block.json: a 40 x 24 m Moving AI map
// (block.map) with walls round it and a block in the middle between two corridors, driven from
// west to east with a small expansion budget, so that a drive takes a second or two.
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace hyposcope::testing {

inline std::filesystem::path blockScenario() {
  return std::filesystem::path(HYPOSCOPE_SOURCE_DIR) / "tests" / "data" / "drives" / "block.json";
}

// A copy of the scenario (and its map) in `dir` under another file name, named `name`.
inline std::filesystem::path copyBlockScenario(const std::filesystem::path& dir, const std::string& name,
                                               const std::string& file) {
  const auto from = blockScenario().parent_path();
  std::filesystem::copy_file(from / "block.map", dir / "block.map", std::filesystem::copy_options::overwrite_existing);
  std::ifstream in(blockScenario());
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text.replace(text.find("\"block\""), 7, "\"" + name + "\"");
  std::ofstream(dir / file) << text;
  return dir / file;
}

}  // namespace hyposcope::testing
