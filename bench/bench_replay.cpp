// Replay benchmark: records a real planning run of about 10 million events into a trace file,
// then measures the file (bytes per event, raw and compressed), the reader's event throughput,
// the Replay build, and Replay::stateAt latency at random steps for several keyframe intervals
// (the default interval in replay.hpp was chosen from this table).
// Usage: bench_replay [--events N] [--samples N] [--keep FILE]
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "hyposcope/base/build_info.hpp"
#include "hyposcope/gen/generator.hpp"
#include "hyposcope/search/planner.hpp"
#include "hyposcope/trace/replay.hpp"
#include "hyposcope/base/rng.hpp"
#include "hyposcope/trace/trace.hpp"
#include "hyposcope/trace/trace_file.hpp"
#include "hyposcope/trace/trace_metadata.hpp"

using namespace hyposcope;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// Forwards to the file writer and raises the planner's cancel flag once `limit` events are in.
class CappedSink final : public TraceSink {
 public:
  CappedSink(TraceSink& inner, std::uint64_t limit, std::atomic<bool>& cancel)
      : inner_(inner), limit_(limit), cancel_(cancel) {}
  void record(const Event& e) override {
    inner_.record(e);
    if (++count_ >= limit_) cancel_.store(true, std::memory_order_relaxed);
    if (count_ % 1000000 == 0) std::fprintf(stderr, "  recorded %llu M events\r", static_cast<unsigned long long>(count_ / 1000000));
  }
  void finish() override { inner_.finish(); }
  [[nodiscard]] std::uint64_t count() const { return count_; }

 private:
  TraceSink& inner_;
  std::uint64_t limit_;
  std::atomic<bool>& cancel_;
  std::uint64_t count_ = 0;
};

struct Latency {
  double median = 0, p95 = 0, max = 0;
};

Latency summarize(std::vector<double> ms) {
  std::sort(ms.begin(), ms.end());
  Latency l;
  if (ms.empty()) return l;
  l.median = ms[ms.size() / 2];
  l.p95 = ms[std::min(ms.size() - 1, ms.size() * 95 / 100)];
  l.max = ms.back();
  return l;
}

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t target = 10'000'000;
  int samples = 200;
  std::string keep;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help") {
      std::cout << "Usage: bench_replay [--events N] [--samples N] [--keep FILE]\n"
                   "Records a real planning run of about N events (default 10 million) into a trace file,\n"
                   "then prints bytes per event, reader throughput and Replay::stateAt latency.\n";
      return 0;
    } else if (a == "--events" && i + 1 < argc) {
      target = std::stoull(argv[++i]);
    } else if (a == "--samples" && i + 1 < argc) {
      samples = std::stoi(argv[++i]);
    } else if (a == "--keep" && i + 1 < argc) {
      keep = argv[++i];
    } else {
      std::cerr << "bench_replay: unknown argument '" << a << "' (see --help)\n";
      return 2;
    }
  }
  std::cout << "bench_replay  " << buildInfoString() << "\n";

  // A long main search: SH at epsilon 1 across a generated 120 m x 120 m field, corner to corner,
  // so the main context (not only reroutes) holds millions of events.
  // The goal sits inside a lethal ring with a slit too narrow to drive through, so the search sweeps the whole field before it
  // would exhaust; the run is cut at the event target.
  Field field = generateField(FieldParams{}, 7);
  CostMap map = field.truth;
  for (int cy = 0; cy < map.height(); ++cy) {
    for (int cx = 0; cx < map.width(); ++cx) {
      const auto c = map.cellCenter(cx, cy);
      const double d = std::hypot(c[0] - 116.0, c[1] - 116.0);
      if (d < 3.0) map.setCellCost(cx, cy, 0);
      // A 0.5 m slit lets the 2D heuristic through but not the 1.4 m wide vehicle.
      if (d >= 3.0 && d < 4.0 && std::abs(c[1] - 116.0) > 0.25) map.setCellCost(cx, cy, kLethalCost);
    }
  }
  Problem p;
  p.name = "bench-replay";
  p.world = WorldStack::create({map}).value();
  p.start = {4.0, 4.0, 0.785398, 0.0};
  p.goal.x = 116.0;
  p.goal.y = 116.0;
  p.goal.positionTolerance = 1.5;
  p.planner.mode = Mode::SH;
  p.planner.initialEpsilon = 1.0;
  p.planner.timeLimit = 0.0;

  const std::filesystem::path path =
      keep.empty() ? std::filesystem::temp_directory_path() / "hyposcope_bench_replay.hpstrace" : std::filesystem::path(keep);
  std::atomic<bool> cancel{false};
  auto writer = TraceFileSink::create(path, traceMetadata(p));
  if (!writer) {
    std::cerr << "bench_replay: " << writer.error().message << "\n";
    return 1;
  }
  CappedSink sink(**writer, target, cancel);
  StopCondition stop;
  stop.cancel = &cancel;
  auto t0 = Clock::now();
  const SolveResult r = makePlanner(Mode::SH)->solve(p, stop, &sink);
  if (auto c = (*writer)->close(); !c) {
    std::cerr << "bench_replay: " << c.error().message << "\n";
    return 1;
  }
  auto t1 = Clock::now();
  std::fprintf(stderr, "%40s\r", "");
  std::printf("recorded          %llu events in %.2f s (%s, %llu expansions)\n",
              static_cast<unsigned long long>(sink.count()), seconds(t0, t1), std::string(solveStatusName(r.status)).c_str(),
              static_cast<unsigned long long>(r.stats.expansions));

  // The file: bytes per event, raw (encoded) and as stored (zstd where it pays).
  auto file = TraceFile::open(path);
  if (!file) {
    std::cerr << "bench_replay: " << file.error().message << "\n";
    return 1;
  }
  std::uint64_t raw = 0, stored = 0;
  for (const auto& c : file->chunks()) {
    raw += c.rawSize;
    stored += c.storedSize;
  }
  const double n = static_cast<double>(file->eventCount());
  std::printf("file              %.1f MB: %.2f B/event encoded, %.2f B/event stored (%.2fx compression)\n",
              static_cast<double>(file->fileSize()) / 1e6, raw / n, stored / n, static_cast<double>(raw) / stored);

  // Reader throughput: open + decode every event into a Trace.
  t0 = Clock::now();
  auto trace = Trace::load(path);
  t1 = Clock::now();
  if (!trace) {
    std::cerr << "bench_replay: " << trace.error().message << "\n";
    return 1;
  }
  std::printf("reader            %.2f s to load, %.1f M events/s, %.0f MB/s of file\n", seconds(t0, t1),
              n / seconds(t0, t1) / 1e6, static_cast<double>(file->fileSize()) / seconds(t0, t1) / 1e6);

  // stateAt latency per keyframe interval; the same random steps for every interval.
  Rng rng(42);
  std::vector<std::uint64_t> steps;
  for (int i = 0; i < samples; ++i) steps.push_back(rng.below(trace->size()));
  steps.push_back(trace->size() - 1);
  std::printf("\n%-10s %10s %8s %10s %12s %10s %10s %14s\n", "interval", "build s", "frames", "memory MB", "stateAt med",
              "p95 ms", "max ms", "openList(50) ms");
  for (std::uint64_t interval : {std::uint64_t{1} << 15, std::uint64_t{1} << 17, std::uint64_t{1} << 19,
                                 std::uint64_t{1} << 21}) {
    ReplayOptions o;
    o.keyframeInterval = interval;
    t0 = Clock::now();
    Replay replay(*trace, o);
    t1 = Clock::now();
    const double build = seconds(t0, t1);
    std::vector<double> ms, openMs;
    std::size_t checksum = 0;
    for (std::uint64_t k : steps) {
      const auto a = Clock::now();
      auto s = replay.stateAt(k);
      const auto b = Clock::now();
      ms.push_back(seconds(a, b) * 1e3);
      if (!s) return 1;
      const auto list = s->openList(0, 50);
      openMs.push_back(seconds(b, Clock::now()) * 1e3);
      checksum += list.size() + s->nodeCount(0);
    }
    const Latency l = summarize(ms);
    const Latency ol = summarize(openMs);
    std::printf("%-10llu %10.2f %8zu %10.0f %12.2f %10.2f %10.2f %14.2f%s\n", static_cast<unsigned long long>(interval),
                build, replay.keyframeCount(), static_cast<double>(replay.memoryBytes()) / 1e6, l.median, l.p95, l.max,
                ol.median, interval == ReplayOptions{}.keyframeInterval ? "  <- default" : "");
    if (checksum == 0) std::printf("(empty states?)\n");
  }
  std::printf("\nnodes in the main search at the last step: %zu\n", Replay(*trace).stateAt(trace->size() - 1)->nodeCount(0));
  std::printf("target: stateAt median under 20 ms on a 10-million-event trace\n");
  if (keep.empty()) std::filesystem::remove(path);
  return 0;
}
