// generator.json as the recipe of its dataset: the shipped records give back the shipped files
// byte for byte, an import's record gives back the import (from the recorded map, or from a
// moved one with the same content), and bad records are errors naming the file and the field.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>

#include "temp_dir_test.hpp"
#include "gen/drive.hpp"
#include "hyposcope/gen/generator.hpp"

namespace hyposcope {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using hyposcope::testing::slurp;

using hyposcope::testing::spit;

std::set<std::string> filesUnder(const fs::path& root) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.is_regular_file()) out.insert(fs::relative(e.path(), root).generic_string());
  }
  return out;
}

// Every file of `a` is in `b` with the same bytes, and the other way round.
void expectSameFolder(const fs::path& a, const fs::path& b) {
  const auto fa = filesUnder(a);
  EXPECT_EQ(fa, filesUnder(b));
  for (const auto& f : fa) EXPECT_EQ(slurp(a / f), slurp(b / f)) << f << " differs";
}

// 60 x 20 open cells at 1 m with a wall of trees across x = wallX and a gap in the middle.
std::string openMap(int wallX = 30) {
  std::string s = "type octile\nheight 20\nwidth 60\nmap\n";
  for (int r = 0; r < 20; ++r) {
    std::string row(60, '.');
    if (r < 8 || r > 12) row[static_cast<std::size_t>(wallX)] = 'T';
    s += row + "\n";
  }
  return s;
}

GeneratorParams smallImport() {
  GeneratorParams g = importParams();
  g.name = "open";
  g.seed = 4;
  g.perception.sensorRange = 25.0;
  g.drive.goalAheadMin = 15.0;
  g.drive.goalAheadMax = 20.0;
  return g;
}

class Record : public hyposcope::testing::TempDirTest {
 protected:
  Record() : TempDirTest("record") {}
  // The record at `file` with `edit` applied, written next to it as NAME.
  fs::path edited(const fs::path& file, const std::string& name,
                  const std::function<void(json&)>& edit) {
    json j = json::parse(slurp(file));
    edit(j);
    const fs::path out = dir_ / name;
    spit(out, j.dump(2));
    return out;
  }
};

const fs::path kShipped = fs::path(HYPOSCOPE_SOURCE_DIR) / "datasets";

TEST_F(Record, ShippedDemoComesBackWholeFromItsRecord) {
  const fs::path record = kShipped / "demo" / kGeneratorRecordFile;
  auto r = readGeneratorRecord(record);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->kind, DatasetKind::Field);
  EXPECT_EQ(r->params.name, "demo");
  EXPECT_EQ(gen::paramsToJson(r->params), gen::paramsToJson(demoParams()));
  auto index = regenerateDataset(*r, record, dir_ / "demo");
  ASSERT_TRUE(index.ok()) << index.error().message;
  // Every file, index.json and generator.json included.
  expectSameFolder(dir_ / "demo", kShipped / "demo");
}

// As the preset test in test_generator.cpp, only a few problems (other ones than there): the
// whole of field221 takes about 25 s.
TEST_F(Record, ShippedField221ProblemsComeBackFromItsRecord) {
  const fs::path record = kShipped / "field221" / kGeneratorRecordFile;
  auto r = readGeneratorRecord(record);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->kind, DatasetKind::Field);
  EXPECT_EQ(r->params.seed, 221u);
  RegenerateOptions options;
  options.only = {"d01_c04", "d05_c10"};
  auto index = regenerateDataset(*r, record, dir_ / "f", options);
  ASSERT_TRUE(index.ok()) << index.error().message;
  ASSERT_EQ(index->problems.size(), 2u);
  const auto files = filesUnder(dir_ / "f");
  EXPECT_EQ(files.size(), 2u + 2u * 6u) << "2 problems on 6 maps (d01: c02-c04, d05: c08-c10)";
  for (const auto& f : files) {
    ASSERT_TRUE(fs::exists(kShipped / "field221" / f)) << f << " is generated but not shipped";
    EXPECT_EQ(slurp(dir_ / "f" / f), slurp(kShipped / "field221" / f)) << f << " differs";
  }
}

TEST_F(Record, ImportRecordNamesItsSourcesAndGivesTheImportBack) {
  spit(dir_ / "open.map", openMap());
  ImportSource src;
  src.map = dir_ / "open.map";
  auto made = generateFromMap(smallImport(), src, dir_ / "a");
  ASSERT_TRUE(made.ok()) << made.error().message;
  ASSERT_GE(made->index.problems.size(), 3u);
  const fs::path record = dir_ / "a" / kGeneratorRecordFile;
  const json j = json::parse(slurp(record));
  EXPECT_EQ(j["kind"], "map");
  EXPECT_EQ(j["version"], kGeneratorRecordVersion);
  EXPECT_EQ(j["source"]["map"], (dir_ / "open.map").string());
  EXPECT_EQ(j["source"]["map_hash"].get<std::string>().substr(0, 8), "fnv1a64:");

  auto r = readGeneratorRecord(record);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->kind, DatasetKind::Map);
  EXPECT_EQ(r->params.name, "open");
  auto again = regenerateDataset(*r, record, dir_ / "b");
  ASSERT_TRUE(again.ok()) << again.error().message;
  expectSameFolder(dir_ / "a", dir_ / "b");

  // Moved: the recorded path is gone, so the map must be given; the record keeps its name.
  fs::create_directories(dir_ / "moved");
  fs::rename(dir_ / "open.map", dir_ / "moved" / "open.map");
  auto lost = regenerateDataset(*r, record, dir_ / "c");
  ASSERT_FALSE(lost.ok());
  EXPECT_NE(lost.error().message.find(record.string() + ": source.map: "), std::string::npos)
      << lost.error().message;
  EXPECT_NE(lost.error().message.find("no such file"), std::string::npos);
  EXPECT_NE(lost.error().message.find("--from-map"), std::string::npos);
  RegenerateOptions moved;
  moved.map = dir_ / "moved" / "open.map";
  auto found = regenerateDataset(*r, record, dir_ / "c", moved);
  ASSERT_TRUE(found.ok()) << found.error().message;
  expectSameFolder(dir_ / "a", dir_ / "c");

  // The same content in other bytes is the same map ('@' and 'T' are both obstacles)...
  std::string same = openMap();
  std::replace(same.begin(), same.end(), 'T', '@');
  spit(dir_ / "moved" / "open.map", same);
  ASSERT_TRUE(regenerateDataset(*r, record, dir_ / "e", moved).ok());
  // ...another map under that name is not: the content hash tells.
  spit(dir_ / "moved" / "open.map", openMap(31));
  auto other = regenerateDataset(*r, record, dir_ / "d", moved);
  ASSERT_FALSE(other.ok());
  EXPECT_NE(other.error().message.find(record.string() + ": source.map_hash: "), std::string::npos)
      << other.error().message;
  EXPECT_NE(other.error().message.find(j["source"]["map_hash"].get<std::string>()),
            std::string::npos);
}

TEST_F(Record, ScenarioImportChecksTheScenarioFileToo) {
  spit(dir_ / "open.map", openMap());
  const std::string scen =
      "version 1\n0\topen.map\t60\t20\t5\t10\t55\t10\t50\n1\topen.map\t60\t20\t30\t2\t55\t10\t26\n";
  spit(dir_ / "open.map.scen", scen);
  ImportSource src;
  src.map = dir_ / "open.map";
  src.scen = dir_ / "open.map.scen";
  auto made = generateFromMap(smallImport(), src, dir_ / "a");
  ASSERT_TRUE(made.ok()) << made.error().message;
  ASSERT_EQ(made->index.problems.size(), 1u);
  const fs::path record = dir_ / "a" / kGeneratorRecordFile;
  auto r = readGeneratorRecord(record);
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_TRUE(r->source.scen.has_value());
  auto again = regenerateDataset(*r, record, dir_ / "b");
  ASSERT_TRUE(again.ok()) << again.error().message;
  expectSameFolder(dir_ / "a", dir_ / "b");

  spit(dir_ / "open.map.scen", scen + "2\topen.map\t60\t20\t5\t5\t55\t15\t50\n");
  auto changed = regenerateDataset(*r, record, dir_ / "c");
  ASSERT_FALSE(changed.ok());
  EXPECT_NE(changed.error().message.find(record.string() + ": source.scen_hash: "),
            std::string::npos)
      << changed.error().message;
  fs::remove(dir_ / "open.map.scen");
  auto gone = regenerateDataset(*r, record, dir_ / "c");
  ASSERT_FALSE(gone.ok());
  EXPECT_NE(gone.error().message.find("source.scen: "), std::string::npos) << gone.error().message;
  EXPECT_NE(gone.error().message.find("--scen"), std::string::npos);
}

TEST_F(Record, BadRecordsNameTheFileAndTheField) {
  const fs::path demo = kShipped / "demo" / kGeneratorRecordFile;
  auto expectError = [&](const fs::path& file, const std::string& field, ErrorKind kind) {
    auto r = readGeneratorRecord(file);
    ASSERT_FALSE(r.ok()) << "expected an error about " << field;
    EXPECT_EQ(r.error().kind, kind) << r.error().message;
    EXPECT_NE(r.error().message.find(file.string()), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find(field), std::string::npos) << r.error().message;
  };
  expectError(dir_ / "none.json", "no such file", ErrorKind::Io);
  spit(dir_ / "broken.json", "{\"format\": \"hyposcope-generator\",");
  expectError(dir_ / "broken.json", "invalid JSON", ErrorKind::Parse);
  expectError(edited(demo, "v1.json", [](json& j) { j["version"] = 1; }), "\"version\" is 1",
              ErrorKind::Version);
  expectError(edited(demo, "fmt.json", [](json& j) { j["format"] = "hyposcope-bench"; }),
              "\"format\"", ErrorKind::Version);
  expectError(edited(demo, "kind.json", [](json& j) { j["kind"] = "forest"; }),
              "kind: unknown kind 'forest'", ErrorKind::Invalid);
  expectError(edited(demo, "nokind.json", [](json& j) { j.erase("kind"); }), "kind: missing",
              ErrorKind::Invalid);
  expectError(edited(demo, "noseed.json", [](json& j) { j.erase("seed"); }), "seed: missing",
              ErrorKind::Invalid);
  expectError(edited(demo, "seed.json", [](json& j) { j["seed"] = -3; }), "seed: expected",
              ErrorKind::Invalid);
  expectError(edited(demo, "name.json", [](json& j) { j["name"] = "../up"; }),
              "name: ", ErrorKind::Invalid);
  expectError(edited(demo, "noparam.json", [](json& j) { j["params"].erase("field.rocks"); }),
              "params.field.rocks: missing", ErrorKind::Invalid);
  expectError(edited(demo, "range.json", [](json& j) { j["params"]["drive.hypotheses"] = 40; }),
              "params.drive.hypotheses: ", ErrorKind::Invalid);
  expectError(edited(demo, "text.json", [](json& j) { j["params"]["field.width"] = "wide"; }),
              "params.field.width: expected a number", ErrorKind::Invalid);
  expectError(edited(demo, "extra.json", [](json& j) { j["params"]["field.rockz"] = 3; }),
              "params.field.rockz: unknown key", ErrorKind::Invalid);
  expectError(edited(demo, "top.json", [](json& j) { j["sead"] = 3; }), "sead: unknown key",
              ErrorKind::Invalid);

  // An import's record: every source field is checked as well.
  spit(dir_ / "open.map", openMap());
  ImportSource src;
  src.map = dir_ / "open.map";
  ASSERT_TRUE(generateFromMap(smallImport(), src, dir_ / "a").ok());
  const fs::path imported = dir_ / "a" / kGeneratorRecordFile;
  ASSERT_TRUE(readGeneratorRecord(imported).ok());
  expectError(edited(imported, "nohash.json", [](json& j) { j["source"].erase("map_hash"); }),
              "source.map_hash: missing", ErrorKind::Invalid);
  expectError(edited(imported, "nosource.json", [](json& j) { j.erase("source"); }),
              "source: missing", ErrorKind::Invalid);
  expectError(edited(imported, "nomap.json", [](json& j) { j["source"]["map"] = ""; }),
              "source.map: empty", ErrorKind::Invalid);
  expectError(edited(imported, "res.json", [](json& j) { j["source"]["resolution"] = 0; }),
              "source.resolution: must be > 0", ErrorKind::Invalid);
  expectError(edited(imported, "limit.json", [](json& j) { j["source"]["limit"] = 1.5; }),
              "source.limit: expected an integer", ErrorKind::Invalid);
  // A field record with a source (or the other way round) has a key its kind does not know.
  expectError(edited(imported, "asfield.json", [](json& j) { j["kind"] = "field"; }),
              "cycles: unknown key", ErrorKind::Invalid);
}

}  // namespace
}  // namespace hyposcope
