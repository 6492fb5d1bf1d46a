// Viewer frame time: the real hyposcope-viewer windows (the same ViewerApp, backend and renderer)
// on a trace of at least a million events (field221 planned in GEGRH with an expansion budget, so
// the trace is the same in every run), at 1600x900, while idle, playing and scrubbing; each phase
// twice in one run, with the map's level of detail while moving (as the viewer runs) and without
// it (the full scene at full size every frame, as scripts draw). A frame
// is timed from before the document's tick to after glFinish of the swapped frame, so it holds
// the replay, the scene update, the ImGui windows (event list clipped), the renderer and the
// rasteriser (llvmpipe under Xvfb). Prints p50 and p99 per phase; the target is p99 under 33 ms
// while scrubbing (docs/viewer.md). Without a display it runs itself under xvfb-run.
// Usage: bench_viewer [--problem FILE] [--expansions N] [--frames N] [--trace FILE] [--size WxH]
#include <unistd.h>

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "backend.hpp"
#include "hyposcope/base/build_info.hpp"
#include "hyposcope/problem/problem.hpp"
#include "hyposcope/search/planner.hpp"
#include "hyposcope/trace/trace_file.hpp"
#include "hyposcope/trace/trace_metadata.hpp"
#include "viewer_app.hpp"

using namespace hyposcope;
using namespace hyposcope::viewer;
using Clock = std::chrono::steady_clock;

namespace {

// The problem planned in GEGRH for `expansions` expansions, its trace written to `dir`.
Result<std::filesystem::path> recordTrace(const std::filesystem::path& problemFile, const std::filesystem::path& dir,
                                          std::uint64_t expansions) {
  std::filesystem::create_directories(dir);
  auto problem = readProblem(problemFile);
  if (!problem) return problem.error();
  problem->planner.mode = Mode::GEGRH;
  const auto path = dir / "bench.hpstrace";
  auto writer = TraceFileSink::create(path, traceMetadata(*problem));
  if (!writer) return writer.error();
  StopCondition stop;
  stop.maxExpansions = expansions;
  (void)makePlanner(Mode::GEGRH)->solve(*problem, stop, writer->get());
  if (auto c = (*writer)->close(); !c) return c.error();
  return path;
}

struct Percentiles {
  double p50 = 0, p99 = 0, max = 0, mean = 0;
};

Percentiles percentiles(std::vector<double> ms) {
  Percentiles p;
  if (ms.empty()) return p;
  std::sort(ms.begin(), ms.end());
  p.p50 = ms[ms.size() / 2];
  p.p99 = ms[std::min(ms.size() - 1, ms.size() * 99 / 100)];
  p.max = ms.back();
  for (double v : ms) p.mean += v / static_cast<double>(ms.size());
  return p;
}

int reexecUnderXvfb(int argc, char** argv) {
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0) {
    std::cout << "bench_viewer: skipped: no DISPLAY and no xvfb-run (Debian package xvfb)\n";
    return 0;
  }
  std::error_code ec;
  const std::string self = std::filesystem::read_symlink("/proc/self/exe", ec).string();
  std::vector<std::string> args{"xvfb-run", "-a", "-s", "-screen 0 1920x1080x24", ec ? std::string(argv[0]) : self};
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
  std::vector<char*> raw;
  for (auto& a : args) raw.push_back(a.data());
  raw.push_back(nullptr);
  ::setenv("HYPOSCOPE_BENCH_UNDER_XVFB", "1", 1);
  ::execvp("xvfb-run", raw.data());
  std::perror("bench_viewer: xvfb-run");
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::filesystem::path problemFile = std::filesystem::path(HYPOSCOPE_SOURCE_DIR) / "datasets/field221/field221-d06_c09.json";
  std::uint64_t expansions = 30000;
  int frames = 300;
  int width = 1600, height = 900;
  std::string tracePath;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help") {
      std::cout << "Usage: bench_viewer [--problem FILE] [--expansions N] [--frames N] [--trace FILE] [--size WxH]\n"
                   "Frame time of the desktop viewer (p50, p99) while idle, playing and scrubbing, with and\n"
                   "without the map's level of detail while moving, on the trace of PROBLEM (default\n"
                   "field221-d06_c09) planned in GEGRH for N expansions (default 30000), unless --trace\n"
                   "names a trace (then --problem names its problem).\n"
                   "Runs under xvfb-run by itself when there is no DISPLAY.\n";
      return 0;
    } else if (a == "--problem" && i + 1 < argc) {
      problemFile = argv[++i];
    } else if (a == "--expansions" && i + 1 < argc) {
      expansions = std::stoull(argv[++i]);
    } else if (a == "--frames" && i + 1 < argc) {
      frames = std::max(10, std::stoi(argv[++i]));
    } else if (a == "--trace" && i + 1 < argc) {
      tracePath = argv[++i];
    } else if (a == "--size" && i + 1 < argc) {
      if (std::sscanf(argv[++i], "%dx%d", &width, &height) != 2) return 2;
    } else {
      std::cerr << "bench_viewer: unknown argument '" << a << "' (see --help)\n";
      return 2;
    }
  }
  const char* display = std::getenv("DISPLAY");
  if ((display == nullptr || *display == '\0') && std::getenv("HYPOSCOPE_BENCH_UNDER_XVFB") == nullptr) {
    return reexecUnderXvfb(argc, argv);
  }
  std::cout << "bench_viewer  " << buildInfoString() << "\n";
  if (tracePath.empty()) {
    const auto t0 = Clock::now();
    auto p = recordTrace(problemFile, std::filesystem::temp_directory_path() / "hyposcope_bench_viewer", expansions);
    if (!p) {
      std::cerr << "bench_viewer: " << p.error().message << "\n";
      return 1;
    }
    tracePath = p->string();
    std::printf("recorded          %s in %.1f s\n", tracePath.c_str(), std::chrono::duration<double>(Clock::now() - t0).count());
  }
  auto backend = Backend::create({width, height, "bench_viewer", false});
  if (!backend) {
    std::cerr << "bench_viewer: " << backend.error().message << "\n";
    return 1;
  }
  auto renderer = render::Renderer::create();
  if (!renderer) {
    std::cerr << "bench_viewer: " << renderer.error().message << "\n";
    return 1;
  }
  ViewerDocument doc(std::filesystem::temp_directory_path() / "hyposcope_bench_viewer" / "recent.txt");
  ViewerApp app(doc, *renderer);
  const auto t0 = Clock::now();
  if (!doc.openTrace(tracePath, problemFile)) {
    std::cerr << "bench_viewer: " << doc.messages().back().text << "\n";
    return 1;
  }
  const std::uint64_t n = doc.session()->size();
  std::printf("opened            %llu events in %.2f s (%s)\n", static_cast<unsigned long long>(n),
              std::chrono::duration<double>(Clock::now() - t0).count(), backend->glDescription().c_str());
  if (n < 1'000'000) std::printf("note              fewer than a million events: raise --expansions\n");

  auto frame = [&](double dt) {
    const auto a = Clock::now();
    doc.tick(dt);
    backend->frame(0.0, [&] {
      const ImVec2 d = ImGui::GetIO().DisplaySize;
      app.buildFrame(d.x, d.y);
    });
    glFinish();
    return std::chrono::duration<double, std::milli>(Clock::now() - a).count();
  };
  for (int i = 0; i < 20; ++i) frame(1.0 / 60);  // first scenes, textures, window sizes

  struct Phases {
    std::vector<double> idle, playing, scrubbing;
  };
  auto measure = [&](bool adaptive) {
    Phases ph;
    app.map.adaptive = adaptive;
    doc.moveTo(n / 2);
    for (int i = 0; i < 30; ++i) frame(1.0 / 60);  // settled: the full scene drawn once
    for (int i = 0; i < frames; ++i) ph.idle.push_back(frame(1.0 / 60));
    doc.moveTo(n / 3);
    doc.playback.setSpeed(20000.0);  // events per second of trace
    doc.playback.play();
    for (int i = 0; i < frames; ++i) ph.playing.push_back(frame(1.0 / 60));
    doc.playback.pause();
    // A drag along the scrubber: the current event sweeps the trace, forward then back.
    for (int i = 0; i < frames; ++i) {
      const double f = i < frames / 2 ? 2.0 * i / frames : 2.0 - 2.0 * i / frames;
      doc.moveTo(static_cast<std::uint64_t>(f * static_cast<double>(n - 1)));
      ph.scrubbing.push_back(frame(1.0 / 60));
    }
    return ph;
  };
  // The floor: an empty ImGui frame cleared, swapped and finished (llvmpipe and the machine's load).
  std::vector<double> empty;
  for (int i = 0; i < frames; ++i) {
    const auto a = Clock::now();
    backend->frame(0.0, [] {});
    glFinish();
    empty.push_back(std::chrono::duration<double, std::milli>(Clock::now() - a).count());
  }
  const Phases lod = measure(true);
  const Phases full = measure(false);
  std::printf("\n%-22s %8s %8s %8s %8s   (%d frames each, %dx%d)\n", "phase  detail", "p50 ms", "p99 ms", "max ms", "mean ms",
              frames, width, height);
  for (auto [detail, ph] : {std::pair{"adaptive", &lod}, {"full", &full}}) {
    for (auto [name, v] : {std::pair{"idle", &ph->idle}, {"playing", &ph->playing}, {"scrubbing", &ph->scrubbing}}) {
      const Percentiles p = percentiles(*v);
      std::printf("%-10s %-11s %8.2f %8.2f %8.2f %8.2f\n", name, detail, p.p50, p.p99, p.max, p.mean);
    }
  }
  const Percentiles e = percentiles(empty);
  std::printf("%-10s %-11s %8.2f %8.2f %8.2f %8.2f   (no window: the floor of a frame here)\n", "empty", "-", e.p50, e.p99,
              e.max, e.mean);
  const double a = percentiles(lod.scrubbing).p99, f = percentiles(full.scrubbing).p99;
  std::printf("scrubbing p99, adaptive / full detail: %.3f\n", f > 0 ? a / f : 0.0);
  std::printf("target: p99 under 33 ms while scrubbing (as the viewer runs: %s)\n", a < 33.0 ? "met" : "NOT met");
  return 0;
}
