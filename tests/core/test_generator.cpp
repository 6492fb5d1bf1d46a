// The dataset generator: determinism, and the shipped demo dataset equals what it generates.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

#include "hyposcope/generator.hpp"
#include "hyposcope/map_io.hpp"
#include "hyposcope/rng.hpp"

namespace hyposcope {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("hyposcope_gen_" + name + "_" + std::to_string(::getpid()));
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
    EXPECT_EQ(slurp(e.path()), slurp(shipped / rel)) << rel << " differs from the generator's output";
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
  EXPECT_GT(disagree, lethalA / 20) << "flicker, phantoms and outline noise must make the maps differ";
  // Same cycle, same seed: the same map.
  EXPECT_EQ(perceive(field, params.perception, robot, {}, 7, 0), a);
  // Beyond the sensor range everything is unknown.
  const auto far = a.costAt(63.0, 47.0);
  ASSERT_TRUE(far.has_value());
  EXPECT_EQ(*far, kUnknownCost);
}

}  // namespace
}  // namespace hyposcope
