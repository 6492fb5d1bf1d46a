// Writes the seeds no shipped file provides, from a real run on the demo dataset: a benchmark's
// results.json and its journal (runs.partial.jsonl, stopped after two runs), and a short trace.
// Usage: fuzz_write_seeds OUTPUT_DIR (tools/fuzz.sh runs it once per build folder).
#include <iostream>

#include "hyposcope/bench/benchmark.hpp"
#include "hyposcope/problem/problem.hpp"
#include "hyposcope/search/planner.hpp"
#include "hyposcope/trace/trace_file.hpp"
#include "hyposcope/trace/trace_metadata.hpp"

using namespace hyposcope;

namespace {

int fail(const Error& e) {
  std::cerr << "fuzz_write_seeds: " << e.message << "\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_write_seeds OUTPUT_DIR\n";
    return 2;
  }
  const std::filesystem::path out = argv[1];
  const std::filesystem::path demo = std::filesystem::path(HYPOSCOPE_SOURCE_DIR) / "datasets/demo";
  std::filesystem::create_directories(out / "bench");
  std::filesystem::create_directories(out / "journal");
  std::filesystem::create_directories(out / "trace");

  BenchOptions options;
  options.settings.modes = {Mode::SH, Mode::GEGRH};
  options.settings.hypotheses = {2};
  options.settings.timeLimit = 0.2;
  options.shard = Shard{0, 4};  // one problem of the four
  auto results = runBenchmark(demo, options);
  if (!results) return fail(results.error());
  if (auto w = writeBenchOutputs(*results, out / "bench"); !w) return fail(w.error());

  options.journal = out / "journal" / kBenchJournalFile;
  options.maxRuns = 2;
  std::filesystem::remove(options.journal);
  if (auto partial = runBenchmark(demo, options); !partial) return fail(partial.error());

  auto problem = readProblem(demo / "demo-d00_c02.json");
  if (!problem) return fail(problem.error());
  auto sink = TraceFileSink::create(out / "trace" / "short.hpstrace", traceMetadata(*problem));
  if (!sink) return fail(sink.error());
  StopCondition stop;
  stop.maxExpansions = 20;
  (void)makePlanner(Mode::GEGRH)->solve(*problem, stop, sink->get());
  if (auto c = (*sink)->close(); !c) return fail(c.error());
  return 0;
}
