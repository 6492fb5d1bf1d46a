// The misregistration option of the generator (perception.bias_shift, bias_rotation): older maps
// displaced by a systematic drift that grows with their age, off by default, recorded only when
// on, and the shipped drift221 dataset is what the generator writes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "gen/drive.hpp"
#include "hyposcope/gen/generator.hpp"
#include "temp_dir_test.hpp"

namespace hyposcope {
namespace {

namespace fs = std::filesystem;
using hyposcope::testing::slurp;

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("hyposcope_drift_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

// A straight route along x, long enough for many cycles.
gen::Route straightRoute() {
  gen::Route r;
  for (int i = 0; i <= 200; ++i) r.push_back({static_cast<double>(i), 10.0});
  return r;
}

TEST(GeneratorDrift, BiasAloneGrowsLinearlyWithAgeAlongTheHeading) {
  GeneratorParams g = field221Params();
  g.perception.shiftSigma = 0.0;
  g.perception.rotationSigma = 0.0;
  g.perception.biasShift = 0.25;
  g.perception.biasRotation = 0.01;
  const auto cycles = gen::planDrive(straightRoute(), g, 1234);
  ASSERT_GE(cycles.size(), 10u);
  const gen::DriftBias bias = gen::drawDriftBias(1234);
  for (std::size_t c = 0; c < cycles.size(); ++c) {
    const double age = static_cast<double>(c);  // against the map of cycle 0
    // Heading 0 all along, so the shift is along x only; the rotation accumulates.
    EXPECT_NEAR(cycles[c].drift.x, bias.shiftSign * 0.25 * age, 1e-9) << c;
    EXPECT_NEAR(cycles[c].drift.y, 0.0, 1e-9) << c;
    EXPECT_NEAR(cycles[c].drift.yaw, bias.rotationSign * 0.01 * age, 1e-9) << c;
  }
  // Between any two maps the displacement depends on their age difference only.
  for (std::size_t k = 2; k < cycles.size(); ++k) {
    EXPECT_NEAR(std::abs(cycles[k].drift.x - cycles[k - 2].drift.x), 0.5, 1e-9);
  }
}

TEST(GeneratorDrift, BiasIsAddedOnTopOfTheSameRandomWalk) {
  // (With the bias off the generator writes field221 byte for byte: test_generator.cpp.)
  GeneratorParams g = field221Params();
  const auto plain = gen::planDrive(straightRoute(), g, 77);
  // With the bias the random walk stays the same draw for draw: the bias is added on top.
  g.perception.biasShift = 0.25;
  g.perception.biasRotation = 0.01;
  const auto biased = gen::planDrive(straightRoute(), g, 77);
  const gen::DriftBias bias = gen::drawDriftBias(77);
  for (std::size_t c = 0; c < plain.size(); ++c) {
    const double age = static_cast<double>(c);
    EXPECT_NEAR(biased[c].drift.x - plain[c].drift.x, bias.shiftSign * 0.25 * age, 1e-9);
    EXPECT_NEAR(biased[c].drift.yaw - plain[c].drift.yaw, bias.rotationSign * 0.01 * age, 1e-9);
  }
  // The signs are drawn per drive: over many seeds both occur.
  std::set<double> signs;
  for (std::uint64_t s = 0; s < 32; ++s) signs.insert(gen::drawDriftBias(s).shiftSign);
  EXPECT_EQ(signs.size(), 2u);
}

TEST(GeneratorDrift, RecordedOnlyWhenOnAndReadBackEitherWay) {
  const auto off = gen::paramsToJson(field221Params());
  EXPECT_FALSE(off.contains("perception.bias_shift")) << "older records stay as they were";
  const auto on = gen::paramsToJson(drift221Params());
  ASSERT_TRUE(on.contains("perception.bias_shift"));
  EXPECT_EQ(on["perception.bias_shift"].get<double>(), drift221Params().perception.biasShift);
  EXPECT_EQ(on["perception.bias_rotation"].get<double>(), drift221Params().perception.biasRotation);
  // The shipped records: field221's has no bias keys and reads as off; drift221's reads as on.
  const fs::path root = fs::path(HYPOSCOPE_SOURCE_DIR) / "datasets";
  auto f = readGeneratorRecord(root / "field221" / kGeneratorRecordFile);
  ASSERT_TRUE(f.ok()) << f.error().message;
  EXPECT_EQ(f->params.perception.biasShift, 0.0);
  auto d = readGeneratorRecord(root / "drift221" / kGeneratorRecordFile);
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_EQ(gen::paramsToJson(d->params), on);
  // Out of range is refused by name.
  GeneratorParams g;
  const auto r = setGeneratorParam(g, "perception.bias_rotation", 2.0);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("perception.bias_rotation"), std::string::npos);
}

// datasets/drift221 is what `hyposcope gen drift221` writes: three problems (first, middle, last
// drive) and their maps, byte for byte, as the field221 test does.
TEST(GeneratorDrift, ShippedDrift221ProblemsAreWhatTheGeneratorWrites) {
  const fs::path shipped = fs::path(HYPOSCOPE_SOURCE_DIR) / "datasets" / "drift221";
  ASSERT_TRUE(fs::exists(shipped / "index.json"));
  const fs::path out = tempDir("drift221");
  GenerateOptions options;
  options.only = {"d00_c02", "d04_c17", "d07_c05"};
  auto index = generateDataset(drift221Params(), out, options);
  ASSERT_TRUE(index.ok()) << index.error().message;
  ASSERT_EQ(index->problems.size(), 3u);
  int compared = 0;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    if (!e.is_regular_file()) continue;
    const auto rel = fs::relative(e.path(), out);
    ASSERT_TRUE(fs::exists(shipped / rel)) << rel << " is generated but not shipped";
    EXPECT_EQ(slurp(e.path()), slurp(shipped / rel)) << rel << " differs from the generator's output";
    ++compared;
  }
  EXPECT_EQ(compared, 3 + 2 * 9);
  fs::remove_all(out);
  const auto record = nlohmann::json::parse(slurp(shipped / kGeneratorRecordFile));
  EXPECT_EQ(record["params"], gen::paramsToJson(drift221Params()));
  EXPECT_EQ(record["problems"].get<int>(), 221);
}

}  // namespace
}  // namespace hyposcope
