// Planning benchmark on a dataset (default datasets/demo): every mode, with 2 and 3 hypotheses,
// tracing off (no sink), with the in-memory recorder, and with the trace file writer. Prints means and the ratios measured in
// this one run. Usage: bench_planner [DATASET] [--time-limit S] [--repeat N] [--modes sh,veh,...]
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "hyposcope/build_info.hpp"
#include "hyposcope/planner.hpp"
#include "hyposcope/problem.hpp"
#include "hyposcope/trace_file.hpp"
#include "hyposcope/trace_metadata.hpp"

using namespace hyposcope;

namespace {

struct Sample {
  double planning = 0.0;
  double duration = 0.0;
  double expansions = 0.0;
  int solved = 0;
  int runs = 0;
};

}  // namespace

int main(int argc, char** argv) {
  std::string dataset = std::string(HYPOSCOPE_SOURCE_DIR) + "/datasets/demo";
  double timeLimit = 1.0;
  int repeat = 3;
  std::vector<Mode> modes(std::begin(kAllModes), std::end(kAllModes));
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help") {
      std::cout << "Usage: bench_planner [DATASET] [--time-limit S] [--repeat N] [--modes sh,veh,peh,geh,gegrh]\n";
      return 0;
    } else if (a == "--time-limit" && i + 1 < argc) {
      timeLimit = std::stod(argv[++i]);
    } else if (a == "--repeat" && i + 1 < argc) {
      repeat = std::stoi(argv[++i]);
    } else if (a == "--modes" && i + 1 < argc) {
      modes.clear();
      std::string list = argv[++i];
      std::size_t start = 0;
      while (start <= list.size()) {
        const std::size_t comma = list.find(',', start);
        const std::string name = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        auto m = parseMode(name);
        if (!m.ok()) {
          std::cerr << m.error().message << "\n";
          return 2;
        }
        modes.push_back(m.value());
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
    } else if (a.rfind("--", 0) != 0) {
      dataset = a;
    } else {
      std::cerr << "unknown option " << a << "\n";
      return 2;
    }
  }
  auto index = readDatasetIndex(dataset);
  if (!index.ok()) {
    std::cerr << index.error().message << "\n";
    return 1;
  }
  std::vector<Problem> problems;
  for (const auto& f : index->problems) {
    auto p = readProblem(f);
    if (!p.ok()) {
      std::cerr << "skipping " << f << ": " << p.error().message << "\n";
      continue;
    }
    problems.push_back(std::move(p.value()));
  }
  std::printf("%s\ndataset %s: %zu problems, time limit %.2f s, %d repeats\n", buildInfoString().c_str(),
              dataset.c_str(), problems.size(), timeLimit, repeat);

  // [hyps][mode][0 = no sink, 1 = in-memory recorder, 2 = trace file writer]
  std::map<std::size_t, std::map<Mode, std::array<Sample, 3>>> table;
  const std::string traceFile = "/tmp/hyposcope_bench_planner.hpstrace";
  // Tracing off and on alternate run by run on the same problem, so drift in the machine's load
  // affects both sides alike; one untimed warm-up run per problem comes first.
  for (std::size_t hyps : {std::size_t{2}, std::size_t{3}}) {
    for (Mode mode : modes) {
      for (int r = -1; r < repeat; ++r) {
        for (const Problem& base : problems) {
          Problem p = base;
          p.world = base.world.newest(hyps);
          p.planner.timeLimit = timeLimit;
          for (int traced = 0; traced < 3; ++traced) {
            RecordingSink recorder;
            std::unique_ptr<TraceFileSink> file;
            if (traced == 2) {
              auto f = TraceFileSink::create(traceFile, traceMetadata(p));
              if (!f.ok()) {
                std::cerr << f.error().message << "\n";
                return 1;
              }
              file = std::move(f.value());
            }
            TraceSink* sink = traced == 0 ? nullptr : traced == 1 ? static_cast<TraceSink*>(&recorder) : file.get();
            auto planner = makePlanner(mode);
            const SolveResult res = planner->solve(p, StopCondition::after(timeLimit), sink);
            if (r < 0) continue;  // warm-up
            Sample& s = table[hyps][mode][traced];
            s.planning += res.stats.planningTime;
            s.expansions += static_cast<double>(res.stats.expansions + res.stats.rerouteExpansions);
            if (hasSolution(res.status)) {
              s.duration += res.pathDuration;
              ++s.solved;
            }
            ++s.runs;
          }
        }
      }
      std::fprintf(stderr, ".");
    }
  }
  std::fprintf(stderr, "\n");

  for (auto& [hyps, byMode] : table) {
    std::printf("\n%zu hypotheses\n%-6s %10s %10s %8s %12s %12s %10s %10s\n", hyps, "mode", "plan (s)", "path (s)",
                "solved", "exp/s", "rec plan(s)", "rec/off", "file/off");
    for (auto& [mode, pair] : byMode) {
      const Sample& off = pair[0];
      const Sample& rec = pair[1];
      const Sample& file = pair[2];
      std::printf("%-6s %10.4f %10.2f %5d/%-3d %12.0f %12.4f %10.3f %10.3f\n", std::string(modeName(mode)).c_str(),
                  off.planning / off.runs, off.solved ? off.duration / off.solved : 0.0, off.solved, off.runs,
                  off.planning > 0 ? off.expansions / off.planning : 0.0, rec.planning / rec.runs,
                  off.planning > 0 ? rec.planning / off.planning : 0.0,
                  off.planning > 0 ? file.planning / off.planning : 0.0);
    }
    auto mean = [&](Mode m, bool plan) {
      const Sample& s = byMode[m][0];
      return plan ? s.planning / s.runs : (s.solved ? s.duration / s.solved : 0.0);
    };
    if (byMode.count(Mode::GEGRH) && byMode.count(Mode::VEH) && byMode.count(Mode::SH)) {
      std::printf("ratios: GEGRH/VEH planning %.3f, path %.3f; GEGRH/SH planning %.3f, path %.3f\n",
                  mean(Mode::GEGRH, true) / mean(Mode::VEH, true), mean(Mode::GEGRH, false) / mean(Mode::VEH, false),
                  mean(Mode::GEGRH, true) / mean(Mode::SH, true), mean(Mode::GEGRH, false) / mean(Mode::SH, false));
    }
  }
  std::remove(traceFile.c_str());
  return 0;
}
