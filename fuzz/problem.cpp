// The problem reader: JSON text with the maps it names resolved against the demo dataset's folder
// (datasets/demo/maps holds real ones), then the checks the reader cannot make field by field.
#include "fuzz_support.hpp"
#include "hyposcope/problem/problem.hpp"

using namespace hyposcope;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path demo = fuzz::sourceDir() / "datasets/demo";
  auto problem = parseProblem(std::string(fuzz::asText(data, size)), demo, "input.json");
  if (problem) (void)validateProblem(*problem, "input.json");
  return 0;
}
