// The dataset generator: determinism, its parameter table, and the shipped demo and field221
// datasets equal what it generates.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>

#include "temp_dir_test.hpp"
#include "gen/drive.hpp"
#include "hyposcope/gen/generator.hpp"
#include "hyposcope/world/map_io.hpp"
#include "hyposcope/base/rng.hpp"
#include "hyposcope/lattice/search_space.hpp"

namespace hyposcope {
namespace {

namespace fs = std::filesystem;

using hyposcope::testing::slurp;

fs::path tempDir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("hyposcope_gen_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

TEST(Rng, KnownValuesOnEveryMachine) {
  // SplitMix64's published first outputs for seed 0 pin the integer stream.
  Rng r(0);
  EXPECT_EQ(r.next(), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(r.next(), 0x6e789e6aa1b965f4ULL);
  Rng u(42);
  for (int i = 0; i < 1000; ++i) {
    const double x = u.uniform();
    ASSERT_GE(x, 0.0);
    ASSERT_LT(x, 1.0);
  }
}

TEST(Generator, ShippedDemoDatasetIsWhatTheGeneratorWrites) {
  const fs::path shipped = fs::path(HYPOSCOPE_SOURCE_DIR) / "datasets" / "demo";
  const fs::path out = tempDir("demo");
  auto index = generateDataset(demoParams(), out);
  ASSERT_TRUE(index.ok()) << index.error().message;
  std::set<std::string> generated;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    if (!e.is_regular_file()) continue;
    const auto rel = fs::relative(e.path(), out).string();
    generated.insert(rel);
    ASSERT_TRUE(fs::exists(shipped / rel)) << rel << " is generated but not shipped";
    EXPECT_EQ(slurp(e.path()), slurp(shipped / rel))
        << rel << " differs from the generator's output";
  }
  for (const auto& e : fs::recursive_directory_iterator(shipped)) {
    if (e.is_regular_file()) {
      EXPECT_TRUE(generated.count(fs::relative(e.path(), shipped).string())) << e.path();
    }
  }
  fs::remove_all(out);
}

TEST(Generator, MapsOfSuccessiveCyclesDisagree) {
  const GeneratorParams params = demoParams();
  const Field field = generateField(params.field, 7);
  const Pose2 robot{20.0, 24.0, 0.0};
  const CostMap a = perceive(field, params.perception, robot, {}, 7, 0);
  const CostMap b = perceive(field, params.perception, robot, {}, 7, 1);
  ASSERT_EQ(a.cellCount(), b.cellCount());
  std::size_t lethalA = 0, disagree = 0;
  for (std::size_t i = 0; i < a.cellCount(); ++i) {
    const bool la = a.data()[i] == kLethalCost;
    const bool lb = b.data()[i] == kLethalCost;
    lethalA += la;
    disagree += la != lb;
  }
  EXPECT_GT(lethalA, 100u);
  EXPECT_GT(disagree, lethalA / 20)
      << "flicker, phantoms and outline noise must make the maps differ";
  // Same cycle, same seed: the same map.
  EXPECT_EQ(perceive(field, params.perception, robot, {}, 7, 0), a);
  // Beyond the sensor range everything is unknown.
  const auto far = a.costAt(63.0, 47.0);
  ASSERT_TRUE(far.has_value());
  EXPECT_EQ(*far, kUnknownCost);
}

// Every regular file under `root`, relative, sorted.
std::set<std::string> filesUnder(const fs::path& root) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.is_regular_file()) out.insert(fs::relative(e.path(), root).string());
  }
  return out;
}

// A small field dataset that generates in well under a second.
GeneratorParams smallParams() {
  GeneratorParams g = demoParams();
  g.name = "small";
  g.seed = 99;
  g.drives = 2;
  g.drive.cycles = 4;
  g.drive.goalAheadMax = 35.0;
  g.perception.footprintClear = 1.5;
  return g;
}

TEST(Generator, SameSeedSameBytesOtherSeedOtherMaps) {
  const fs::path a = tempDir("det_a");
  const fs::path b = tempDir("det_b");
  const fs::path c = tempDir("det_c");
  ASSERT_TRUE(generateDataset(smallParams(), a).ok());
  ASSERT_TRUE(generateDataset(smallParams(), b).ok());
  GeneratorParams other = smallParams();
  other.seed = 100;
  ASSERT_TRUE(generateDataset(other, c).ok());
  const auto files = filesUnder(a);
  ASSERT_EQ(files, filesUnder(b));
  EXPECT_EQ(files.size(), 2u + 4u + 2u * 4u * 2u)
      << "index, generator.json, 2x2 problems, 2x4 maps (yaml + png)";
  for (const auto& f : files) EXPECT_EQ(slurp(a / f), slurp(b / f)) << f;
  ASSERT_EQ(files, filesUnder(c));
  int differ = 0;
  for (const auto& f : files) differ += f.ends_with(".png") && slurp(a / f) != slurp(c / f);
  EXPECT_EQ(differ, 8) << "another seed gives other maps";
  for (const auto& d : {a, b, c}) fs::remove_all(d);
}

TEST(Generator, ParameterTableRoundTripsAndChecksRanges) {
  GeneratorParams g = field221Params();
  std::set<std::string> names;
  for (const auto& s : generatorParamSpecs()) {
    EXPECT_TRUE(names.insert(s.name).second) << s.name << " declared twice";
    EXPECT_FALSE(s.help.empty()) << s.name;
    const double v = s.get(g);
    EXPECT_GE(v, s.min) << s.name << ": field221 uses a value outside the declared range";
    EXPECT_LE(v, s.max) << s.name;
    // Setting a different in-range value changes exactly this parameter.
    const double other = s.integer ? (v + 1 <= s.max ? v + 1 : v - 1) : (v + (s.max - v) / 2);
    GeneratorParams h = g;
    ASSERT_TRUE(setGeneratorParam(h, s.name, other).ok()) << s.name;
    EXPECT_EQ(s.get(h), other) << s.name;
    for (const auto& t : generatorParamSpecs()) {
      if (t.name != s.name) {
        EXPECT_EQ(t.get(h), t.get(g)) << "setting " << s.name << " changed " << t.name;
      }
    }
  }
  EXPECT_TRUE(names.count("perception.sensor_range"));
  EXPECT_TRUE(names.count("vehicle.width"));

  EXPECT_FALSE(setGeneratorParam(g, "perception.sensor_rang", 10).ok());
  const auto low = setGeneratorParam(g, "perception.rock_detection", 1.5);
  ASSERT_FALSE(low.ok());
  EXPECT_NE(low.error().message.find("perception.rock_detection"), std::string::npos)
      << low.error().message;
  EXPECT_FALSE(setGeneratorParam(g, "drive.cycles", 2.5).ok()) << "integers only";
  EXPECT_FALSE(setGeneratorParam(g, "field.width", std::nan("")).ok());

  ASSERT_TRUE(applyGeneratorSettings(g, "perception.sensor_range=30,drive.hypotheses=2").ok());
  EXPECT_EQ(g.perception.sensorRange, 30.0);
  EXPECT_EQ(g.drive.hypotheses, 2);
  EXPECT_FALSE(applyGeneratorSettings(g, "perception.sensor_range").ok());
  EXPECT_FALSE(applyGeneratorSettings(g, "perception.sensor_range=abc").ok());
  EXPECT_FALSE(applyGeneratorSettings(g, "perception.sensor_range=3x").ok());
  EXPECT_FALSE(applyGeneratorSettings(g, "=3").ok());
  EXPECT_FALSE(applyGeneratorSettings(g, "drive.cycles=5,").ok())
      << "a trailing comma is an empty item";
}

TEST(Generator, DocsDescribeEveryParameter) {
  const std::string doc = slurp(fs::path(HYPOSCOPE_SOURCE_DIR) / "docs" / "datasets.md");
  ASSERT_FALSE(doc.empty());
  for (const auto& s : generatorParamSpecs()) {
    EXPECT_NE(doc.find("| `" + s.name + "` |"), std::string::npos)
        << s.name << " has no row in docs/datasets.md";
  }
}

TEST(Generator, GeneratedProblemsAreValidInTheirPrimaryMap) {
  const fs::path out = tempDir("valid");
  auto index = generateDataset(smallParams(), out);
  ASSERT_TRUE(index.ok()) << index.error().message;
  ASSERT_EQ(index->problems.size(), 4u);
  for (const auto& file : index->problems) {
    auto p = readProblem(file);
    ASSERT_TRUE(p.ok()) << p.error().message;
    ASSERT_EQ(p->world.size(), 3u);
    auto space = SearchSpace::build(*p);
    ASSERT_TRUE(space.ok()) << space.error().message;
    EXPECT_TRUE(space->stateValidityMask(space->startState()) & 1u) << file;
    EXPECT_TRUE(space->goalReachableInPrimary()) << file;
    // The goal lies 30..35 m ahead along the route: at most that far in a straight line.
    const double d = std::hypot(p->goal.x - p->start.x, p->goal.y - p->start.y);
    EXPECT_LE(d, 35.0 + 1.0) << file;
    EXPECT_GT(d, 10.0) << file;
  }
  fs::remove_all(out);
}

TEST(Generator, FootprintClearingAndSensorMask) {
  GeneratorParams params = smallParams();
  params.perception.footprintClear = 2.0;
  params.perception.rockDetection = 1.0;
  Field field = generateField(params.field, 5);
  // A rock right under the robot.
  const Pose2 robot{30.0, 24.0, 0.0};
  field.objects.push_back({ObjectKind::Rock, robot.x + 0.5, robot.y, 1.0, kLethalCost});
  const CostMap m = perceive(field, params.perception, robot, {}, 5, 0);
  for (int cy = 0; cy < m.height(); ++cy) {
    for (int cx = 0; cx < m.width(); ++cx) {
      const auto c = m.cellCenter(cx, cy);
      const double d = std::hypot(c[0] - robot.x, c[1] - robot.y);
      const std::uint8_t cost = m.cellCostUnchecked(cx, cy);
      if (d <= 1.9) {
        EXPECT_NE(cost, kLethalCost) << "footprint cell " << cx << "," << cy;
      }
      if (d > params.perception.sensorRange + 0.5) {
        EXPECT_EQ(cost, kUnknownCost) << cx << "," << cy;
      }
      // Behind the robot, beyond the 210 degree field of view and outside the 2 m near zone.
      if (d > 3.0 && d < 30.0 && c[0] < robot.x - 0.5 &&
          std::abs(c[1] - robot.y) < 0.2 * (robot.x - c[0])) {
        EXPECT_EQ(cost, kUnknownCost) << cx << "," << cy;
      }
    }
  }
  params.perception.footprintClear = 0.0;
  const CostMap raw = perceive(field, params.perception, robot, {}, 5, 0);
  EXPECT_EQ(raw.costAt(robot.x + 0.5, robot.y), kLethalCost)
      << "without clearing, the rock is there";
}

TEST(Generator, CropKeepsEveryCellInPlace) {
  const GeneratorParams params = smallParams();
  const Field field = generateField(params.field, 3);
  const Pose2 robot{20.0, 20.0, 0.4};
  const Pose2 drift{0.3, -0.2, 0.05};
  const CostMap full = perceive(field, params.perception, robot, drift, 3, 1);
  const CostMap crop = gen::cropToKnown(full);
  EXPECT_LT(crop.cellCount(), full.cellCount());
  std::size_t known = 0;
  for (int cy = 0; cy < full.height(); ++cy) {
    for (int cx = 0; cx < full.width(); ++cx) {
      const std::uint8_t cost = full.cellCostUnchecked(cx, cy);
      if (cost == kUnknownCost) continue;
      ++known;
      const auto c = full.cellCenter(cx, cy);
      ASSERT_EQ(crop.costAt(c[0], c[1]), cost) << "cell " << cx << "," << cy;
    }
  }
  std::size_t knownCropped = 0;
  for (std::uint8_t c : crop.data()) knownCropped += c != kUnknownCost;
  EXPECT_EQ(known, knownCropped);
}

// datasets/field221 is what `hyposcope gen field221` writes. Regenerating all of it takes about
// 15 s, so this regenerates problems from the first, a middle and the last (truncated) drive and
// compares their problem files and every map they use, byte for byte.
TEST(Generator, ShippedField221ProblemsAreWhatTheGeneratorWrites) {
  const fs::path shipped = fs::path(HYPOSCOPE_SOURCE_DIR) / "datasets" / "field221";
  ASSERT_TRUE(fs::exists(shipped / "index.json"));
  const fs::path out = tempDir("field221");
  GenerateOptions options;
  options.only = {"d00_c02", "d04_c17", "d07_c05"};
  auto index = generateDataset(field221Params(), out, options);
  ASSERT_TRUE(index.ok()) << index.error().message;
  ASSERT_EQ(index->problems.size(), 3u);
  const auto files = filesUnder(out);
  EXPECT_EQ(files.size(), 3u + 2u * 9u)
      << "3 problems on 9 maps (d00: c00-c02, d04: c15-c17, d07: c03-c05)";
  for (const auto& f : files) {
    ASSERT_TRUE(fs::exists(shipped / f)) << f << " is generated but not shipped";
    EXPECT_EQ(slurp(out / f), slurp(shipped / f)) << f << " differs from the generator's output";
  }
  fs::remove_all(out);

  // The record and the index agree with the preset.
  const auto record = nlohmann::json::parse(slurp(shipped / "generator.json"));
  EXPECT_EQ(record["params"], gen::paramsToJson(field221Params()));
  EXPECT_EQ(record["seed"].get<std::uint64_t>(), field221Params().seed);
  EXPECT_EQ(record["problems"].get<int>(), 221);
  auto shippedIndex = readDatasetIndex(shipped);
  ASSERT_TRUE(shippedIndex.ok()) << shippedIndex.error().message;
  EXPECT_EQ(shippedIndex->problems.size(), 221u);
  // Cycles the generator skipped are not shipped, and regenerating one writes nothing.
  ASSERT_FALSE(record["skipped"].empty());
  for (const auto& why : record["skipped"]) {
    const std::string id = why.get<std::string>().substr(0, 7);
    EXPECT_FALSE(fs::exists(shipped / ("field221-" + id + ".json"))) << id;
  }
  GenerateOptions one;
  one.only = {record["skipped"][0].get<std::string>().substr(0, 7)};
  const fs::path skippedOut = tempDir("field221_skipped");
  auto none = generateDataset(field221Params(), skippedOut, one);
  ASSERT_TRUE(none.ok());
  EXPECT_TRUE(none->problems.empty());
  fs::remove_all(skippedOut);
  // Every problem's maps are shipped, and the whole folder stays under 10 MB.
  std::uintmax_t bytes = 0;
  for (const auto& f : filesUnder(shipped)) bytes += fs::file_size(shipped / f);
  EXPECT_LT(bytes, 10u * 1000u * 1000u);
  for (const auto& p : shippedIndex->problems) {
    const auto j = nlohmann::json::parse(slurp(p));
    ASSERT_EQ(j["maps"].size(), 3u) << p;
    for (const auto& m : j["maps"])
      EXPECT_TRUE(fs::exists(shipped / m.get<std::string>())) << p << ": " << m;
  }
}

}  // namespace
}  // namespace hyposcope
