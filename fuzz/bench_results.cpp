// The benchmark results reader (results.json, format "hyposcope-bench"); results it accepts are
// written again in every output form, which walks every field it let through.
#include "fuzz_support.hpp"
#include "hyposcope/bench/benchmark.hpp"

using namespace hyposcope;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto results = parseBenchJson(std::string(fuzz::asText(data, size)), "results.json");
  if (!results) return 0;
  (void)benchJson(*results);
  (void)benchCsv(*results);
  (void)benchMarkdown(*results);
  (void)benchBoxPlotSvg(*results, BoxPlotMetric::PathDuration);
  (void)benchBoxPlotSvg(*results, BoxPlotMetric::PlanningTime);
  return 0;
}
