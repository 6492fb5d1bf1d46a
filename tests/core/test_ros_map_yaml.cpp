// The map YAML of ROS maps, read with yaml-cpp as map_server reads it: the key rules and their
// messages, every YAML spelling (the files in tests/data/ros_yaml, and the real maps of
// ../shared/maps re-spelt), and bad input, which must give an error value and never throw.
#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "hyposcope/world/map_io.hpp"
#include "temp_dir_test.hpp"

namespace hyposcope {
namespace {

namespace fs = std::filesystem;
using hyposcope::testing::slurp;

std::string exact(double v) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

TEST(RosMapYaml, ParsesCommentsQuotesDefaultsAndTrailingSpaces) {
  const std::string text =
      "# a map\n"
      "image: \"my map.pgm\"   # quoted, with a space\n"
      "resolution: 0.05   \n"
      "origin: [ -10.5, 3 , 0.25 ]\n"
      "\n";
  auto meta = parseRosMapYaml(text, "m.yaml");
  ASSERT_TRUE(meta.ok()) << meta.error().describe();
  EXPECT_EQ(meta->image, "my map.pgm");
  EXPECT_DOUBLE_EQ(meta->resolution, 0.05);
  EXPECT_EQ(meta->origin, (Pose2{-10.5, 3.0, 0.25}));
  EXPECT_FALSE(meta->negate);
  EXPECT_DOUBLE_EQ(meta->occupiedThresh, 0.65);
  EXPECT_DOUBLE_EQ(meta->freeThresh, 0.196);
  EXPECT_EQ(meta->mode, RosMapMode::Trinary);
  auto full = parseRosMapYaml(
      "image: 'a.png'\nresolution: 1\norigin: [0,0,0]\nnegate: 1\nmode: scale\n"
      "occupied_thresh: 0.9\nfree_thresh: 0.1\n",
      "f.yaml");
  ASSERT_TRUE(full.ok()) << full.error().describe();
  EXPECT_TRUE(full->negate);
  EXPECT_EQ(full->mode, RosMapMode::Scale);
  EXPECT_DOUBLE_EQ(full->occupiedThresh, 0.9);
  EXPECT_DOUBLE_EQ(full->freeThresh, 0.1);
}

void expectError(const std::string& yaml, ErrorKind kind,
                 const std::vector<std::string>& mentions) {
  auto r = parseRosMapYaml(yaml, "bad.yaml");
  ASSERT_FALSE(r.ok()) << yaml;
  EXPECT_EQ(r.error().kind, kind) << yaml << " -> " << r.error().describe();
  EXPECT_NE(r.error().message.find("bad.yaml"), std::string::npos);
  for (const auto& m : mentions)
    EXPECT_NE(r.error().message.find(m), std::string::npos) << r.error().message;
}

TEST(RosMapYaml, MissingResolution) {
  expectError("image: a.pgm\norigin: [0, 0, 0]\n", ErrorKind::Invalid, {"resolution"});
}

TEST(RosMapYaml, NegativeZeroAndNanResolution) {
  expectError("image: a.pgm\nresolution: -0.05\norigin: [0, 0, 0]\n", ErrorKind::Invalid,
              {":2:", "resolution"});
  expectError("image: a.pgm\nresolution: 0\norigin: [0, 0, 0]\n", ErrorKind::Invalid,
              {":2:", "resolution"});
  expectError("image: a.pgm\nresolution: nan\norigin: [0, 0, 0]\n", ErrorKind::Invalid,
              {"resolution", "finite"});
  expectError("image: a.pgm\nresolution: fast\norigin: [0, 0, 0]\n", ErrorKind::Invalid,
              {"resolution"});
}

TEST(RosMapYaml, UnknownModeAndMalformedOrigin) {
  expectError("image: a.pgm\nresolution: 1\norigin: [0, 0, 0]\nmode: fancy\n", ErrorKind::Invalid,
              {":4:", "mode"});
  expectError("image: a.pgm\nresolution: 1\norigin: [0, 0]\n", ErrorKind::Invalid,
              {":3:", "origin"});
  expectError("image: a.pgm\nresolution: 1\norigin: [0, x, 0]\n", ErrorKind::Invalid, {"origin"});
  expectError("image: a.pgm\nresolution: 1\norigin: 0, 0, 0\n", ErrorKind::Parse,
              {"origin", "[x, y, yaw]"});
  expectError("image: a.pgm\nresolution: 1\n", ErrorKind::Invalid, {"origin"});
}

TEST(RosMapYaml, TyposDuplicatesAndBadThresholdsAreErrors) {
  expectError("image: a.pgm\nresolution: 1\norigin: [0,0,0]\nfree_tresh: 0.2\n", ErrorKind::Invalid,
              {"free_tresh"});
  expectError("image: a.pgm\nresolution: 1\nresolution: 2\norigin: [0,0,0]\n", ErrorKind::Invalid,
              {"duplicate"});
  expectError("image: a.pgm\nresolution: 1\norigin: [0,0,0]\nfree_thresh: 0.7\n",
              ErrorKind::Invalid, {"free_thresh"});
  expectError("image: a.pgm\nresolution: 1\norigin: [0,0,0]\nnegate: maybe\n", ErrorKind::Invalid,
              {"negate"});
}

// ---- YAML as yaml-cpp (and so map_server) reads it: the files in tests/data/ros_yaml

const fs::path kYamlData = fs::path(HYPOSCOPE_SOURCE_DIR) / "tests" / "data" / "ros_yaml";

// Every field, exactly, so that two metas compare as text with a readable difference.
std::string metaText(const RosMapMeta& m) {
  return "image '" + m.image + "' resolution " + exact(m.resolution) + " origin (" +
         exact(m.origin.x) + ", " + exact(m.origin.y) + ", " + exact(m.origin.yaw) + ") negate " +
         std::to_string(m.negate) + " occupied " + exact(m.occupiedThresh) + " free " +
         exact(m.freeThresh) + " mode " + std::to_string(static_cast<int>(m.mode));
}

std::vector<fs::path> yamlFilesUnder(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const auto ext = e.path().extension();
    if (e.is_regular_file() && (ext == ".yaml" || ext == ".yml")) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(RosMapYamlStyles, EveryCheckedInSpellingReadsAsTheSameMap) {
  RosMapMeta want;
  want.image = "tiny.pgm";
  want.resolution = 0.5;
  want.origin = Pose2{-1.5, 2.0, 0.5};
  // tiny.pgm's pixels 0, 254, 205 are lethal, free and unknown under the default thresholds. Image
  // row 0 (top first) is CostMap row 2.
  const std::vector<std::vector<int>> costs = {{254, 0, 255, 0}, {0, 0, 254, 0}, {255, 0, 0, 254}};
  const auto files = yamlFilesUnder(kYamlData);
  ASSERT_GE(files.size(), 7u) << "block, flow, commented, quoted and anchor files in " << kYamlData;
  for (const auto& file : files) {
    SCOPED_TRACE(file.filename().string());
    auto meta = parseRosMapYaml(slurp(file), file.string());
    ASSERT_TRUE(meta.ok()) << meta.error().describe();
    EXPECT_EQ(metaText(*meta), metaText(want));
    auto map = readRosMap(file);
    ASSERT_TRUE(map.ok()) << map.error().describe();
    ASSERT_EQ(map->width(), 4);
    ASSERT_EQ(map->height(), 3);
    for (int j = 0; j < 3; ++j) {
      for (int x = 0; x < 4; ++x)
        EXPECT_EQ(map->cellCost(x, 2 - j), costs[j][x]) << "pixel " << x << ", " << j;
    }
  }
}

TEST(RosMapYamlStyles, CrlfLineEndsAndAByteOrderMarkRead) {
  const std::string lf = slurp(kYamlData / "commented.yaml");
  std::string crlf;
  for (char c : lf) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  auto want = parseRosMapYaml(lf, "lf.yaml");
  ASSERT_TRUE(want.ok()) << want.error().describe();
  for (const std::string& text : {crlf, "\xEF\xBB\xBF" + lf, "\xEF\xBB\xBF" + crlf}) {
    auto got = parseRosMapYaml(text, "variant.yaml");
    ASSERT_TRUE(got.ok()) << got.error().describe();
    EXPECT_EQ(metaText(*got), metaText(*want));
  }
  // After a byte order mark the quote check still finds the right quotes.
  auto quoted = parseRosMapYaml("\xEF\xBB\xBF" + slurp(kYamlData / "quoted.yaml"), "bom.yaml");
  ASSERT_TRUE(quoted.ok()) << quoted.error().describe();
  EXPECT_EQ(quoted->image, "tiny.pgm");
  expectError("\xEF\xBB\xBFimage: 'a.pgm\n", ErrorKind::Parse, {":1:", "unterminated"});
}

TEST(RosMapYaml, BlockStyleErrorsNameTheLineOfTheItem) {
  const std::string head = "image: a.pgm\nresolution: 1\norigin:\n";
  expectError(head + "- 0\n- x\n- 0\n", ErrorKind::Invalid, {":5:", "origin", "'x'"});
  expectError(head + "- 0\n- 0\n", ErrorKind::Invalid, {":3:", "origin", "got 2"});
  expectError(head + "  x: 0\n", ErrorKind::Parse, {":3:", "origin", "[x, y, yaw]", "a map"});
  expectError(head + "- 0\n- [1]\n- 0\n", ErrorKind::Invalid, {":5:", "origin", "a sequence"});
  expectError("image: a.pgm\norigin: [0, 0, 0]\nresolution:\n  - 1\n", ErrorKind::Invalid,
              {":3:", "resolution", "a sequence"});
  expectError("image: a.pgm\norigin: [0, 0, 0]\nresolution:\n", ErrorKind::Invalid,
              {":3:", "resolution", "nothing"});
}

TEST(RosMapYaml, MalformedYamlIsAParseErrorNamingTheLine) {
  const std::string rest = "resolution: 1\norigin: [0, 0, 0]\n";
  expectError("image: a.pgm\n\tresolution: 1\norigin: [0, 0, 0]\n", ErrorKind::Parse,
              {":2:", "tab"});
  expectError("image: \"a.pgm\n" + rest, ErrorKind::Parse, {":1:", "image: unterminated"});
  expectError(rest + "image: 'a.pgm\n", ErrorKind::Parse, {":3:", "image: unterminated"});
  expectError("image: a.pgm\nresolution: 1\norigin:\n- 0\n- 0\n- \"0\n", ErrorKind::Parse,
              {":6:", "origin: unterminated"});
  expectError("\"image: a.pgm\n" + rest, ErrorKind::Parse, {":1:", "unterminated"});
  expectError("origin: [0, 0, 0\nimage: a.pgm\nresolution: 1\n", ErrorKind::Parse, {"sequence"});
  expectError("image: \"C:\\maps\\a.pgm\"\n" + rest, ErrorKind::Parse, {":1:", "escape"});
  expectError("image: *nowhere\n" + rest, ErrorKind::Parse, {":1:", "anchor"});
  expectError("image: a.pgm\n" + rest + "---\nimage: b.pgm\n", ErrorKind::Parse,
              {":4:", "document"});
  // yaml-cpp 0.7's LoadAll never returns on these (issue 1040): they must be plain errors.
  expectError("{image: a.pgm, resolution: 1, origin: [0, 0, 0]},", ErrorKind::Parse,
              {":1:", "column 49", "unexpected ','"});
  expectError(",", ErrorKind::Parse, {":1:", "unexpected ','"});
  expectError("- image: a.pgm\n", ErrorKind::Parse, {":1:", "'key: value'", "a sequence"});
  expectError("just words\n", ErrorKind::Parse, {":1:", "'key: value'", "'just words'"});
  expectError("? [a, b]\n: 1\n" + rest, ErrorKind::Parse, {":1:", "key"});
  expectError("", ErrorKind::Invalid, {"missing required key 'image'"});
  expectError("# only a comment\n", ErrorKind::Invalid, {"missing required key 'image'"});
}

TEST(RosMapYaml, DeepNestingHugeNumbersAndWrongShapesAreErrors) {
  const std::string rest = "resolution: 1\norigin: [0, 0, 0]\n";
  expectError("image: " + std::string(100000, '[') + "\n" + rest, ErrorKind::Parse,
              {"nested more deeply"});
  std::string deepBlock = "image:\n";
  for (int i = 0; i < 3000; ++i) deepBlock += "- ";
  expectError(deepBlock + "a\n" + rest, ErrorKind::Parse, {"nested more deeply"});
  expectError("image: a.pgm\nresolution: 1e999\norigin: [0, 0, 0]\n", ErrorKind::Invalid,
              {":2:", "resolution", "finite"});
  expectError("image: a.pgm\nresolution: 1" + std::string(400, '0') + "\norigin: [0, 0, 0]\n",
              ErrorKind::Invalid, {":2:", "finite"});
  expectError("image: a.pgm\nresolution: 1\norigin: [0, -1e999, 0]\n", ErrorKind::Invalid,
              {":3:", "origin", "finite"});
  expectError("image: [a.pgm]\n" + rest, ErrorKind::Invalid, {":1:", "image", "a sequence"});
  expectError("image: {name: a.pgm}\n" + rest, ErrorKind::Invalid, {":1:", "image", "a map"});
  expectError("image:\n" + rest, ErrorKind::Invalid, {":1:", "image", "nothing"});
  expectError("image: a.pgm\n" + rest + "mode: [trinary]\n", ErrorKind::Invalid,
              {":4:", "mode", "a sequence"});
  expectError("image: a.pgm\n" + rest + "negate: [0]\n", ErrorKind::Invalid,
              {":4:", "negate", "a sequence"});
  expectError("image: a.pgm\n" + rest + "free_thresh: {a: 1}\n", ErrorKind::Invalid,
              {":4:", "free_thresh", "a map"});
  expectError("image: a.pgm\nresolution: 1\norigin: &o [*o, 0, 0]\n", ErrorKind::Invalid,
              {":3:", "origin", "a sequence"});
  expectError("image: a.pgm\nresolution: 1\norigin: {x: 0, y: 0, yaw: 0}\n", ErrorKind::Parse,
              {":3:", "origin", "a map"});
  expectError("image: a.pgm\n" + rest + "<<: {mode: raw}\n", ErrorKind::Invalid,
              {":4:", "'<<'", "merge"});
}

// Bad bytes anywhere must give a value or an error naming the file, never an exception or a
// crash: 3000 deterministic mutations of the checked-in files.
TEST(RosMapYaml, MutatedFilesNeverThrow) {
  std::vector<std::string> seeds;
  for (const auto& file : yamlFilesUnder(kYamlData)) seeds.push_back(slurp(file));
  ASSERT_FALSE(seeds.empty());
  const std::string alphabet = std::string("[]{}-:#&*!|>'\"\\,?%@` \t\r\n0.5e-") + '\0' + '\xff';
  std::uint32_t state = 12345;
  auto next = [&state](std::uint32_t n) {
    state = state * 1664525u + 1013904223u;
    return (state >> 8) % n;
  };
  int errors = 0;
  for (int i = 0; i < 3000; ++i) {
    std::string text = seeds[next(static_cast<std::uint32_t>(seeds.size()))];
    for (int k = 1 + static_cast<int>(next(4)); k > 0 && !text.empty(); --k) {
      const std::size_t at = next(static_cast<std::uint32_t>(text.size()));
      const char c = next(4) == 0 ? static_cast<char>(next(256))
                                  : alphabet[next(static_cast<std::uint32_t>(alphabet.size()))];
      switch (next(3)) {
        case 0:
          text[at] = c;
          break;
        case 1:
          text.insert(text.begin() + static_cast<std::ptrdiff_t>(at), c);
          break;
        default:
          text.erase(at, 1 + next(8));
      }
    }
    Result<RosMapMeta> r = makeError(ErrorKind::Io, "not run");
    ASSERT_NO_THROW(r = parseRosMapYaml(text, "fuzz.yaml")) << text;
    if (!r.ok()) {
      ++errors;
      ASSERT_EQ(r.error().message.rfind("fuzz.yaml", 0), 0u) << r.error().message;
    }
  }
  EXPECT_GT(errors, 300) << "the mutations must reach the error paths";
}

// ---- the real maps in ../shared/maps, re-spelt

// The flat "key: value" lines of a real map YAML, split here without the code under test.
std::vector<std::pair<std::string, std::string>> flatEntries(const std::string& text) {
  std::vector<std::pair<std::string, std::string>> out;
  std::istringstream is(text);
  std::string line;
  while (std::getline(is, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto colon = line.find(": ");
    if (colon != std::string::npos) out.emplace_back(line.substr(0, colon), line.substr(colon + 2));
  }
  return out;
}

// "[a, b, c]" -> {"a", "b", "c"}
std::vector<std::string> flowItems(const std::string& flow) {
  std::vector<std::string> out;
  std::stringstream ss(flow.substr(1, flow.size() - 2));
  for (std::string item; std::getline(ss, item, ',');)
    out.push_back(item.substr(item.find_first_not_of(' ')));
  return out;
}

// The same entries in the other spellings a person or a script writes: PyYAML's block style,
// an indented block, one flow map, and comments wherever they may go.
std::vector<std::pair<std::string, std::string>> respell(
    const std::vector<std::pair<std::string, std::string>>& entries) {
  std::string block, indented, flowMap = "{", commented = "# re-spelt with comments\n";
  for (const auto& [key, value] : entries) {
    flowMap += (flowMap.size() > 1 ? ",\n  " : "") + key + ": " + value;
    if (key != "origin") {
      block += key + ": " + value + "\n";
      indented += key + ": " + value + "\n";
      commented += key + ": " + value + "   # " + key + "\n# between keys\n";
      continue;
    }
    block += "origin:\n";
    indented += "origin:\n";
    commented += "origin:  # x, y, yaw\n";
    for (const auto& item : flowItems(value)) {
      block += "- " + item + "\n";
      indented += "    - " + item + "\n";
      commented += "  # next item\n  - " + item + "  # item\n";
    }
  }
  return {{"block", block},
          {"indented", indented},
          {"flow", flowMap + "}\n"},
          {"commented", commented}};
}

class RosMapSharedStyles : public hyposcope::testing::TempDirTest {
 protected:
  RosMapSharedStyles() : TempDirTest("ros_styles") {}
};

// Every map YAML under ../shared/maps reads, and reads the same in every spelling. The re-spelt
// files sit in a temporary folder beside a symbolic link to the real image (never a copy).
TEST_F(RosMapSharedStyles, EveryMapYamlReadsInBlockFlowAndCommentedStyles) {
  const fs::path shared = fs::path(HYPOSCOPE_SOURCE_DIR) / ".." / "shared" / "maps";
  if (!fs::is_directory(shared)) GTEST_SKIP() << "shared map folder " << shared << " is absent";
  const auto files = yamlFilesUnder(shared);
  ASSERT_FALSE(files.empty()) << "no map YAML under " << shared;
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    const std::string text = slurp(file);
    auto original = readRosMap(file);
    ASSERT_TRUE(original.ok()) << original.error().describe();
    auto meta = parseRosMapYaml(text, file.string());
    ASSERT_TRUE(meta.ok()) << meta.error().describe();
    const auto entries = flatEntries(text);
    for (const auto& [key, value] : entries) {
      if (key == "resolution") {
        EXPECT_EQ(meta->resolution, std::strtod(value.c_str(), nullptr));
      } else if (key == "image") {
        EXPECT_EQ(meta->image, value);
      } else if (key == "origin") {
        const auto xyz = flowItems(value);
        ASSERT_EQ(xyz.size(), 3u) << value;
        EXPECT_EQ(meta->origin,
                  (Pose2{std::strtod(xyz[0].c_str(), nullptr), std::strtod(xyz[1].c_str(), nullptr),
                         std::strtod(xyz[2].c_str(), nullptr)}));
      }
    }
    const fs::path dir = dir_ / file.parent_path().filename();
    fs::create_directories(dir);
    const fs::path link = dir / meta->image;
    if (!fs::exists(link)) fs::create_symlink(fs::absolute(file.parent_path() / meta->image), link);
    for (const auto& [style, respelt] : respell(entries)) {
      SCOPED_TRACE(style + ":\n" + respelt);
      const fs::path variant = dir / (file.stem().string() + "_" + style + ".yaml");
      hyposcope::testing::spit(variant, respelt);
      auto again = parseRosMapYaml(respelt, variant.string());
      ASSERT_TRUE(again.ok()) << again.error().describe();
      EXPECT_EQ(metaText(*again), metaText(*meta));
      auto map = readRosMap(variant);
      ASSERT_TRUE(map.ok()) << map.error().describe();
      EXPECT_TRUE(*map == *original);
    }
  }
}

}  // namespace
}  // namespace hyposcope
