// The debugging session's picture of a step: scene update plus off-screen render, on a trace of
// at least a million events (a field221 problem planned in GEGRH with an expansion budget, so the
// trace is the same in every run). Three ways of moving, measured side by side in one run:
//   next    k -> k + 1 (stepping)          tenth   k -> k + size/10 (a jump along the timeline)
//   random  k -> any step                  full    a step built from nothing (a fresh builder,
//                                                  so every layer is new to the renderer)
// For each: p50 and p99 of scene update, of render (GL draw and raster, without readback), of
// their sum, the share of the renderer's line buffers reused from the frame before, the share of
// scene blocks rebuilt, and the CPU time and primitives of the coverage masks rasterised.
// Usage: bench_session [--problem FILE] [--expansions N] [--steps N] [--size WxH]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "hyposcope/base/build_info.hpp"
#include "hyposcope/base/rng.hpp"
#include "hyposcope/render/offscreen.hpp"
#include "hyposcope/session/debug_session.hpp"
#include "hyposcope/trace/trace_metadata.hpp"

using namespace hyposcope;

namespace {

double pct(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5));
  return v[i];
}

struct Series {
  std::vector<double> scene, render, total, maskMs;
  std::size_t reused = 0, built = 0, blocksBuilt = 0, blocks = 0, maskSegments = 0, maskMarkers = 0;
};

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  std::string problemFile = std::string(HYPOSCOPE_SOURCE_DIR) + "/datasets/field221/field221-d06_c09.json";
  std::uint64_t expansions = 90000;
  int steps = 150;
  int width = 1024, height = 768;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--problem") problemFile = next();
    else if (a == "--expansions") expansions = std::stoull(next());
    else if (a == "--steps") steps = std::stoi(next());
    else if (a == "--size") std::sscanf(next().c_str(), "%dx%d", &width, &height);
    else if (a == "--help") {
      std::printf("Usage: bench_session [--problem FILE] [--expansions N] [--steps N] [--size WxH]\n");
      return 0;
    } else {
      std::fprintf(stderr, "bench_session: unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  std::printf("bench_session: %s\n", buildInfoString().c_str());
  auto problem = readProblem(problemFile);
  if (!problem) {
    std::fprintf(stderr, "bench_session: %s\n", problem.error().message.c_str());
    return 1;
  }
  problem->planner.mode = Mode::GEGRH;
  std::fprintf(stderr, "planning %s in GEGRH for %llu expansions...\n", problem->name.c_str(),
               static_cast<unsigned long long>(expansions));
  RecordingSink sink;
  StopCondition stop;
  stop.maxExpansions = expansions;
  (void)makePlanner(Mode::GEGRH)->solve(*problem, stop, &sink);
  DebugSession session = DebugSession::fromTrace(Trace::fromEvents(traceMetadata(*problem), sink.take()), *problem);
  const std::uint64_t n = session.size();
  std::printf("trace: %s, %llu events, %zu main-search nodes\n", problem->name.c_str(),
              static_cast<unsigned long long>(n), session.replay().createdNodes());
  if (n < 1'000'000) std::printf("note: fewer than a million events; raise --expansions\n");
  auto renderer = render::OffscreenRenderer::create();
  if (!renderer) {
    std::fprintf(stderr, "bench_session: %s\n", renderer.error().message.c_str());
    return 1;
  }
  std::printf("GL: %s\n", renderer->glInfo().renderer.c_str());
  TraceViewOptions view;
  view.region = problem->world.at(0).worldBounds();  // a fixed view, as a front end's camera holds

  auto measure = [&](const char* name, auto nextStep, bool fresh) {
    Series s;
    Rng rng(1);
    std::uint64_t k = n / 2;
    TraceSceneBuilder scratch(session.sceneSource());
    for (int i = -3; i < steps; ++i) {  // three warm-up frames
      k = nextStep(k, rng);
      auto t0 = std::chrono::steady_clock::now();
      const Scene* scene = nullptr;
      if (fresh) {
        scratch.reset();
        scene = scratch.update(session.stateAt(k).value(), view).value();
      } else {
        scene = session.scene(k, view).value();
      }
      const double sceneMs = msSince(t0);
      auto image = renderer->render(*scene, width, height);
      if (!image) {
        std::fprintf(stderr, "bench_session: %s\n", image.error().message.c_str());
        std::exit(1);
      }
      const auto& t = renderer->lastTimings();
      if (i < 0) continue;
      const double renderMs = t.drawMs + t.rasterMs;
      s.scene.push_back(sceneMs);
      s.render.push_back(renderMs);
      s.total.push_back(sceneMs + renderMs);
      s.reused += renderer->lastStats().lineBuffersReused;
      s.built += renderer->lastStats().lineBuffersBuilt;
      s.maskMs.push_back(renderer->lastStats().treeMaskMs);
      s.maskSegments += renderer->lastStats().treeSegments;
      s.maskMarkers += renderer->lastStats().treeMarkers;
      const SceneUpdateStats& st = fresh ? scratch.stats() : session.sceneStats();
      s.blocksBuilt += st.blocksBuilt;
      s.blocks += st.blocks;
    }
    const double share = s.reused + s.built ? 100.0 * static_cast<double>(s.reused) / static_cast<double>(s.reused + s.built) : 0.0;
    std::printf("%-7s %8.2f %8.2f %8.2f %8.2f %8.2f %8.2f %9.1f%% %9.1f%% %8.2f %9zu %8zu\n", name, pct(s.scene, 0.5),
                pct(s.scene, 0.99), pct(s.render, 0.5), pct(s.render, 0.99), pct(s.total, 0.5), pct(s.total, 0.99), share,
                s.blocks ? 100.0 * static_cast<double>(s.blocksBuilt) / static_cast<double>(s.blocks) : 0.0,
                pct(s.maskMs, 0.5), s.maskSegments / s.scene.size(), s.maskMarkers / s.scene.size());
    return s;
  };
  std::printf("\n%d steps each at %dx%d, ms:\n", steps, width, height);
  std::printf("move    scene50  scene99 render50 render99  total50  total99  buffers   blocks   mask50  segments  markers\n");
  std::printf("                                                             reused    rebuilt   (CPU)   masked a frame\n");
  const Series next = measure("next", [&](std::uint64_t k, Rng&) { return k + 1 < n ? k + 1 : 0; }, false);
  const Series tenth = measure("tenth", [&](std::uint64_t k, Rng&) { return (k + n / 10) % n; }, false);
  const Series random = measure("random", [&](std::uint64_t, Rng& r) { return r.below(n); }, false);
  const Series full = measure("full", [&](std::uint64_t, Rng& r) { return r.below(n); }, true);
  std::printf("\nratios of medians to a full rebuild (scene + render): next %.3f, tenth %.3f, random %.3f\n",
              pct(next.total, 0.5) / pct(full.total, 0.5), pct(tenth.total, 0.5) / pct(full.total, 0.5),
              pct(random.total, 0.5) / pct(full.total, 0.5));
  std::printf("scene update alone: next %.3f, tenth %.3f, random %.3f of a full build\n",
              pct(next.scene, 0.5) / pct(full.scene, 0.5), pct(tenth.scene, 0.5) / pct(full.scene, 0.5),
              pct(random.scene, 0.5) / pct(full.scene, 0.5));
  return 0;
}
