// The inputs the fuzz targets found (tests/data/fuzz/<target>/, docs/fuzzing.md), each fed again to
// the reader that crashed on it: each must now be a clear error.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/temp_dir_test.hpp"
#include "hyposcope/bench/benchmark.hpp"
#include "hyposcope/problem/problem.hpp"

namespace hyposcope {
namespace {

using testing::slurp;

std::string fuzzInput(const std::string& target, const std::string& name) {
  const auto file = std::filesystem::path(HYPOSCOPE_SOURCE_DIR) / "tests/data/fuzz" / target / name;
  const std::string bytes = slurp(file);
  EXPECT_FALSE(bytes.empty()) << file;
  return bytes;
}

// "1E10019" overflows a double: nlohmann::json throws out_of_range, which no JSON reader caught.
TEST(FuzzInputs, JsonNumberOverflowIsAParseError) {
  const std::string text = fuzzInput("bench_results", "number_overflow");
  const auto results = parseBenchJson(text, "results.json");
  ASSERT_FALSE(results);
  EXPECT_EQ(results.error().kind, ErrorKind::Parse);
  EXPECT_NE(results.error().message.find("results.json: invalid JSON"), std::string::npos) << results.error().message;
  EXPECT_NE(results.error().message.find("number overflow"), std::string::npos) << results.error().message;
  // The problem reader shares the parser.
  const auto problem = parseProblem("{\"start\": " + text + "}", ".", "p.json");
  ASSERT_FALSE(problem);
  EXPECT_EQ(problem.error().kind, ErrorKind::Parse);
}

}  // namespace
}  // namespace hyposcope
