// Planning benchmark on a dataset (default datasets/demo): every mode, with 2 and 3 hypotheses,
// tracing off (no sink), with the in-memory recorder, and with the trace file writer.
//
// Method (the machine is shared, so the load drifts while this runs): the variants of one problem
// run back to back, in an order that rotates from repeat to repeat, so each variant goes first
// equally often and drift hits them alike. Each traced run is paired with the untraced run of the
// same problem and repeat; the ratio printed is the MEDIAN of those paired ratios, with the
// interquartile range beside it, and (as a second, independent estimate) the ratio of the sums of
// each problem's fastest run. Times are wall clock around the whole traced run: creating the sink,
// solve(), and the sink's finish() (for the file writer: the last chunk, the footer and closing
// the file). "cpu" is the process CPU time over the same span, which shows what recording costs
// the machine; "thread" the planning thread's alone (the two are equal unless the planner or a sink
// runs threads). Expansions must match across variants (the planner is deterministic); a run cut by the
// time limit is reported.
//
// Memory starts cold for every run (malloc_trim), as in a process that plans once: on this
// project's VMs a first touch of a 4 KiB page costs ~12 us, so a heap warmed by earlier runs hides
// most of what keeping events in memory costs (--warm-heap measures that easier case).
//
// Usage: bench_planner [DATASET] [--time-limit S] [--repeat N] [--modes sh,veh,...] [--hyps 2,3]
//                      [--sinks off,rec,file,count] [--compress] [--zstd-level L] [--chunk-events N]
//                      [--chunk-bytes N] [--warm-heap]
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <unistd.h>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "hyposcope/base/build_info.hpp"
#include "hyposcope/base/text.hpp"
#include "hyposcope/search/planner.hpp"
#include "hyposcope/problem/problem.hpp"
#include "hyposcope/trace/trace_file.hpp"
#include "hyposcope/trace/trace_metadata.hpp"

using namespace hyposcope;

namespace {

enum Variant : int { kOff = 0, kRec = 1, kFile = 2, kCount = 3 };
constexpr std::array<const char*, 4> kVariantNames{"off", "rec", "file", "count"};

// A sink that only counts: what building and emitting the events costs, without keeping them.
class CountingSink final : public TraceSink {
 public:
  void record(const Event&) override { ++count_; }
  [[nodiscard]] std::uint64_t count() const { return count_; }

 private:
  std::uint64_t count_ = 0;
};

struct Run {
  double wall = 0.0;      // s: sink creation + solve + finish
  double planning = 0.0;  // s: the planner's own stats.planningTime (ends before the sink's finish)
  double cpu = 0.0;       // s: process CPU time over the same span as wall
  double threadCpu = 0.0; // s: CPU time of the planning thread alone over that span
  std::uint64_t expansions = 0;
  std::uint64_t events = 0;
  bool solved = false;
  double duration = 0.0;
  bool timeLimited = false;
};

// runs[problem][repeat][variant]
using Runs = std::vector<std::vector<std::array<Run, 4>>>;

struct FileBytes {
  std::uint64_t events = 0, raw = 0, stored = 0, file = 0;
};

double cpuNow(clockid_t clock = CLOCK_PROCESS_CPUTIME_ID) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(pos);
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (pos - static_cast<double>(lo));
}


// Paired ratios variant/off of one measure, over every problem and repeat.
template <class F>
std::vector<double> pairedRatios(const Runs& runs, int variant, F measure) {
  std::vector<double> out;
  for (const auto& byRepeat : runs) {
    for (const auto& v : byRepeat) {
      const double off = measure(v[kOff]);
      if (off > 0) out.push_back(measure(v[variant]) / off);
    }
  }
  return out;
}

// Sum over problems of each problem's fastest run, variant against off.
template <class F>
double minRatio(const Runs& runs, int variant, F measure) {
  double a = 0.0, b = 0.0;
  for (const auto& byRepeat : runs) {
    double ma = 1e300, mb = 1e300;
    for (const auto& v : byRepeat) {
      ma = std::min(ma, measure(v[variant]));
      mb = std::min(mb, measure(v[kOff]));
    }
    a += ma;
    b += mb;
  }
  return b > 0 ? a / b : 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string dataset = std::string(HYPOSCOPE_SOURCE_DIR) + "/datasets/demo";
  double timeLimit = 1.0;
  int repeat = 7;
  std::vector<Mode> modes(std::begin(kAllModes), std::end(kAllModes));
  std::vector<std::size_t> hypsList{2, 3};
  std::vector<int> variants{kOff, kRec, kFile};
  TraceWriteOptions writeOptions;
  bool warmHeap = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help") {
      std::cout << "Usage: bench_planner [DATASET] [--time-limit S] [--repeat N] [--modes sh,veh,peh,geh,gegrh]\n"
                   "                     [--hyps 2,3] [--sinks off,rec,file,count] [--compress] [--zstd-level L]\n"
                   "                     [--no-compress] [--chunk-events N] [--chunk-bytes N] [--warm-heap]\n"
                   "Plans every problem of DATASET (default datasets/demo) with no sink (off), the in-memory\n"
                   "recorder (rec) and the trace file writer (file), interleaved run by run in a rotating order,\n"
                   "and prints the median of the paired ratios rec/off and file/off (wall clock, the planner's\n"
                   "own planning time, process and planning-thread CPU time), the ratio of the fastest runs,\n"
                   "and the trace's bytes per event raw and compressed. Memory is handed back to the system\n"
                   "before every run (a cold heap, as in a one-shot process); --warm-heap skips that.\n"
                   "--sinks count adds a sink that only counts events (what\n"
                   "building them costs); --sinks without 'off' just runs the others (for a profiler).\n"
                   "The file writer's options: --compress (zstd chunks, level --zstd-level), --no-compress,\n"
                   "--chunk-events, --chunk-bytes (0: chunks close by event count only); defaults are\n"
                   "TraceWriteOptions' (raw chunks aligned on 128 KiB).\n"
                   "Defaults: --sinks off,rec,file, --repeat 7, --time-limit 1.\n";
      return 0;
    } else if (a == "--time-limit" && i + 1 < argc) {
      timeLimit = std::stod(argv[++i]);
    } else if (a == "--repeat" && i + 1 < argc) {
      repeat = std::max(1, std::stoi(argv[++i]));
    } else if (a == "--zstd-level" && i + 1 < argc) {
      writeOptions.zstdLevel = std::stoi(argv[++i]);
    } else if (a == "--chunk-events" && i + 1 < argc) {
      writeOptions.chunkEvents = static_cast<std::uint32_t>(std::max(1, std::stoi(argv[++i])));
    } else if (a == "--chunk-bytes" && i + 1 < argc) {
      writeOptions.chunkBytes = static_cast<std::size_t>(std::max(0, std::stoi(argv[++i])));
    } else if (a == "--compress") {
      writeOptions.compress = true;
    } else if (a == "--warm-heap") {
      warmHeap = true;
    } else if (a == "--no-compress") {
      writeOptions.compress = false;
    } else if (a == "--hyps" && i + 1 < argc) {
      hypsList.clear();
      for (const auto& s : splitItems(argv[++i])) hypsList.push_back(static_cast<std::size_t>(std::stoul(s)));
    } else if (a == "--sinks" && i + 1 < argc) {
      variants.clear();
      for (const auto& s : splitItems(argv[++i])) {
        const auto it = std::find_if(kVariantNames.begin(), kVariantNames.end(),
                                     [&](const char* n) { return s == n; });
        if (it == kVariantNames.end()) {
          std::cerr << "unknown sink '" << s << "' (off, rec, file, count)\n";
          return 2;
        }
        variants.push_back(static_cast<int>(it - kVariantNames.begin()));
      }
    } else if (a == "--modes" && i + 1 < argc) {
      modes.clear();
      for (const auto& name : splitItems(argv[++i])) {
        auto m = parseMode(name);
        if (!m.ok()) {
          std::cerr << m.error().message << "\n";
          return 2;
        }
        modes.push_back(m.value());
      }
    } else if (a.rfind("--", 0) != 0) {
      dataset = a;
    } else {
      std::cerr << "unknown option " << a << " (see --help)\n";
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
  const bool haveOff = std::find(variants.begin(), variants.end(), kOff) != variants.end();
  std::printf("%s\ndataset %s: %zu problems, time limit %.2f s, %d repeats, zstd %s level %d, chunks of at most %u "
              "events and %zu bytes\n",
              buildInfoString().c_str(), dataset.c_str(), problems.size(), timeLimit, repeat,
              writeOptions.compress ? "on" : "off", writeOptions.zstdLevel, writeOptions.chunkEvents,
              writeOptions.chunkBytes);
  std::printf("method: variants interleaved per problem in rotating order; ratios are medians of paired runs\n");

  // One file per process: other sessions on the machine may run this benchmark at the same time.
  const std::string traceFile = "/tmp/hyposcope_bench_planner_" + std::to_string(::getpid()) + ".hpstrace";
  for (std::size_t hyps : hypsList) {
    // Untraced planning time and path duration per mode, for the mode-against-mode ratios.
    std::map<Mode, std::pair<double, double>> modeMeans;
    std::printf("\n%zu hypotheses\n", hyps);
    std::printf("%-6s %-5s %9s %7s %9s | %-21s %-7s | %-7s %-7s %-7s\n", "mode", "sink", "wall(ms)", "events",
                "exp/s", "wall/off med [q1,q3]", "min", "plan", "cpu", "thread");
    for (Mode mode : modes) {
      Runs runs(problems.size(), std::vector<std::array<Run, 4>>(static_cast<std::size_t>(repeat)));
      FileBytes bytes;
      int mismatches = 0;
      int limited = 0;
      for (int r = -1; r < repeat; ++r) {  // r = -1: one untimed warm-up round
        for (std::size_t pi = 0; pi < problems.size(); ++pi) {
          Problem p = problems[pi];
          p.world = problems[pi].world.newest(hyps);
          p.planner.timeLimit = timeLimit;
          const std::size_t nv = variants.size();
          for (std::size_t k = 0; k < nv; ++k) {
            const int variant = variants[(k + static_cast<std::size_t>(r + 1) + pi) % nv];
#if defined(__GLIBC__)
            // Cold memory, as in a process that plans once (the CLI): hand the memory that earlier
            // runs freed back to the system, so every run pays for the pages it touches. Without
            // this, the heap that earlier runs warmed hides what recording costs a fresh process.
            if (!warmHeap) malloc_trim(0);
#endif
            RecordingSink recorder;
            CountingSink counter;
            std::unique_ptr<TraceFileSink> file;
            const auto w0 = std::chrono::steady_clock::now();
            const double c0 = cpuNow();
            const double tc0 = cpuNow(CLOCK_THREAD_CPUTIME_ID);
            if (variant == kFile) {
              auto f = TraceFileSink::create(traceFile, traceMetadata(p), writeOptions);
              if (!f.ok()) {
                std::cerr << f.error().message << "\n";
                return 1;
              }
              file = std::move(f.value());
            }
            TraceSink* sink = nullptr;
            if (variant == kRec) sink = &recorder;
            if (variant == kFile) sink = file.get();
            if (variant == kCount) sink = &counter;
            auto planner = makePlanner(mode);
            const SolveResult res = planner->solve(p, StopCondition::after(timeLimit), sink);
            const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
            const double cpu = cpuNow() - c0;
            const double threadCpu = cpuNow(CLOCK_THREAD_CPUTIME_ID) - tc0;
            if (file) {
              if (auto st = file->status(); !st.ok()) {
                std::cerr << st.error().message << "\n";
                return 1;
              }
            }
            if (r < 0) continue;
            Run& run = runs[pi][static_cast<std::size_t>(r)][static_cast<std::size_t>(variant)];
            run.wall = wall;
            run.planning = res.stats.planningTime;
            run.cpu = cpu;
            run.threadCpu = threadCpu;
            run.expansions = res.stats.expansions + res.stats.rerouteExpansions;
            run.events = variant == kRec    ? recorder.events().size()
                         : variant == kFile ? file->eventsRecorded()
                         : variant == kCount ? counter.count()
                                             : 0;
            run.solved = hasSolution(res.status);
            run.duration = res.pathDuration;
            run.timeLimited = res.status == SolveStatus::TimeLimitWithSolution ||
                              res.status == SolveStatus::TimeLimitNoSolution;
            limited += run.timeLimited ? 1 : 0;
            if (variant == kFile && r == repeat - 1) {
              file.reset();
              if (auto tf = TraceFile::open(traceFile); tf.ok()) {
                bytes.events += tf->eventCount();
                bytes.file += tf->fileSize();
                for (const auto& c : tf->chunks()) {
                  bytes.raw += c.rawSize;
                  bytes.stored += c.storedSize;
                }
              } else {
                std::cerr << tf.error().message << "\n";
                return 1;
              }
            }
          }
          if (r >= 0 && nv > 1) {
            const auto& v = runs[pi][static_cast<std::size_t>(r)];
            for (std::size_t k = 1; k < nv; ++k) {
              if (v[static_cast<std::size_t>(variants[k])].expansions != v[static_cast<std::size_t>(variants[0])].expansions)
                ++mismatches;
            }
          }
        }
      }
      std::fprintf(stderr, ".");
      for (int variant : variants) {
        double wallSum = 0.0, expSum = 0.0, evSum = 0.0;
        std::vector<double> walls;
        int n = 0;
        for (const auto& byRepeat : runs) {
          for (const auto& v : byRepeat) {
            const Run& run = v[static_cast<std::size_t>(variant)];
            wallSum += run.wall;
            walls.push_back(run.wall);
            expSum += static_cast<double>(run.expansions);
            evSum += static_cast<double>(run.events);
            ++n;
          }
        }
        std::printf("%-6s %-5s %9.2f %7.0f %9.0f", std::string(modeName(mode)).c_str(), kVariantNames[variant],
                    1e3 * quantile(walls, 0.5), n ? evSum / n : 0.0, wallSum > 0 ? expSum / wallSum : 0.0);
        if (variant != kOff && haveOff) {
          const auto wr = pairedRatios(runs, variant, [](const Run& x) { return x.wall; });
          const auto pr = pairedRatios(runs, variant, [](const Run& x) { return x.planning; });
          const auto cr = pairedRatios(runs, variant, [](const Run& x) { return x.cpu; });
          const auto tr = pairedRatios(runs, variant, [](const Run& x) { return x.threadCpu; });
          std::printf(" | %5.3f [%5.3f,%5.3f] %7.3f | %7.3f %7.3f %7.3f", quantile(wr, 0.5), quantile(wr, 0.25),
                      quantile(wr, 0.75), minRatio(runs, variant, [](const Run& x) { return x.wall; }),
                      quantile(pr, 0.5), quantile(cr, 0.5), quantile(tr, 0.5));
        }
        std::printf("\n");
      }
      {
        double plan = 0.0, dur = 0.0;
        int n = 0, solved = 0;
        for (const auto& byRepeat : runs) {
          for (const auto& v : byRepeat) {
            plan += v[static_cast<std::size_t>(variants[0])].planning;
            ++n;
            if (v[static_cast<std::size_t>(variants[0])].solved) {
              dur += v[static_cast<std::size_t>(variants[0])].duration;
              ++solved;
            }
          }
        }
        modeMeans[mode] = {n ? plan / n : 0.0, solved ? dur / solved : 0.0};
        std::printf("%-6s solved %d/%d, mean path %.2f s\n", std::string(modeName(mode)).c_str(), solved, n,
                    modeMeans[mode].second);
      }
      if (bytes.events > 0) {
        const double ev = static_cast<double>(bytes.events);
        std::printf("%-6s trace: %.2f B/event raw, %.2f B/event stored (%s), %.2f B/event whole file\n",
                    std::string(modeName(mode)).c_str(), static_cast<double>(bytes.raw) / ev,
                    static_cast<double>(bytes.stored) / ev, writeOptions.compress ? "zstd" : "raw",
                    static_cast<double>(bytes.file) / ev);
      }
      if (mismatches > 0) std::printf("%-6s WARNING: %d traced runs expanded a different count than untraced\n",
                                      std::string(modeName(mode)).c_str(), mismatches);
      if (limited > 0) std::printf("%-6s note: %d runs stopped at the time limit\n", std::string(modeName(mode)).c_str(),
                                   limited);
    }
    auto ratio = [&](Mode a, Mode b, bool plan) {
      const auto& x = modeMeans[a];
      const auto& y = modeMeans[b];
      return plan ? (y.first > 0 ? x.first / y.first : 0.0) : (y.second > 0 ? x.second / y.second : 0.0);
    };
    if (modeMeans.count(Mode::GEGRH) && modeMeans.count(Mode::VEH) && modeMeans.count(Mode::SH)) {
      std::printf("ratios: GEGRH/VEH planning %.3f, path %.3f; GEGRH/SH planning %.3f, path %.3f\n",
                  ratio(Mode::GEGRH, Mode::VEH, true), ratio(Mode::GEGRH, Mode::VEH, false),
                  ratio(Mode::GEGRH, Mode::SH, true), ratio(Mode::GEGRH, Mode::SH, false));
    }
  }
  std::fprintf(stderr, "\n");
  std::printf("\ncolumns: wall(ms) median run; events per solve; exp/s over wall time; wall/off median of paired\n"
              "ratios [quartiles]; min = ratio of the sums of each problem's fastest run; plan = median paired\n"
              "ratio of the planner's planning time (excludes the sink's finish); cpu = of process CPU time\n"
              "(every thread); thread = of the planning thread's own CPU time\n");
  std::remove(traceFile.c_str());
  return 0;
}
