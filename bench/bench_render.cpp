// Off-screen rendering benchmark (EGL + Mesa llvmpipe when there is no GPU). Measures, side by
// side in one run and as medians of N runs, at 1024x1024:
//   - a typical synthetic scene (480x480 cost map, 20k expansion segments, a solution, markers,
//     legend) with the map texture already cached;
//   - a real trace: the demo problem planned in GEGRH, its final state through buildScene;
//   - one million line segments;
//   - PNG encoding of the typical snapshot, and writing the scene as SVG.
// Each scene is timed twice: "new scene" builds the Scene again before every render (outside the
// timing), so the renderer meets new polyline layers and must build and upload their segments:
// the case of a snapshot of another trace step. "same scene" draws one Scene again and again: the
// viewer's case, where the segment buffers cached per layer are reused. It also prints where the
// time of the median run went: CPU geometry (segment records, markers); GL submission (on
// llvmpipe: vertex shading and binning, which rasteriser threads overlap, plus any wait for them
// when its bins are full); the wait for the rest of the rasterisation; MSAA resolve; readback.
// Usage: bench_render [--repeat N] [--samples S] [--lines auto|quads] [--out DIR]
//   S: MSAA samples wanted (default: OffscreenOptions' default; 0 = none); DIR gets the PNGs
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "hyposcope/base/build_info.hpp"
#include "hyposcope/search/planner.hpp"
#include "hyposcope/trace/replay.hpp"
#include "hyposcope/trace/trace_metadata.hpp"
#include "hyposcope/scene/trace_scene.hpp"
#include "hyposcope/world/png_codec.hpp"
#include "hyposcope/render/offscreen.hpp"
#include "hyposcope/scene/scene.hpp"
#include "hyposcope/scene/svg_writer.hpp"

using namespace hyposcope;

namespace {

// A small deterministic generator (no global state): the same scene in every run.
struct Lcg {
  std::uint64_t s;
  double next() {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(s >> 11) / static_cast<double>(1ULL << 53);
  }
};

std::shared_ptr<const CostMap> typicalMap() {
  auto m = CostMap::create(480, 480, 0.1, {0, 0, 0}).value();
  Lcg rng{42};
  for (int k = 0; k < 60; ++k) {  // rectangular and round obstacles with an inflation ramp
    const double cx = rng.next() * 480, cy = rng.next() * 480, r = 6 + rng.next() * 20;
    const bool round = rng.next() < 0.5;
    for (int y = std::max(0, int(cy - r - 8)); y < std::min(480, int(cy + r + 8)); ++y)
      for (int x = std::max(0, int(cx - r - 8)); x < std::min(480, int(cx + r + 8)); ++x) {
        const double d = round ? std::hypot(x - cx, y - cy) - r : std::max(std::abs(x - cx), std::abs(y - cy)) - r;
        std::uint8_t c = 0;
        if (d <= 0) c = kLethalCost;
        else if (d < 8) c = static_cast<std::uint8_t>(253 - d * 30);
        m.setCellCost(x, y, std::max(m.cellCostUnchecked(x, y), c));
      }
  }
  for (int y = 400; y < 480; ++y)
    for (int x = 0; x < 60; ++x) m.setCellCost(x, y, kUnknownCost);
  return std::make_shared<const CostMap>(std::move(m));
}

// n short edges scattered around the solution corridor, denser near it, like the expansions of
// a lattice search that hugs its heuristic.
PolylineLayer expansions(std::size_t n, double extent, std::uint64_t seed) {
  PolylineLayer l;
  l.style = {{0, 0, 0, 255}, 1.0f, std::nullopt};
  l.reserve(n, 2 * n);
  Lcg rng{seed};
  for (std::size_t i = 0; i < n; ++i) {
    const double t = rng.next();
    const double spread = 2.0 + 10.0 * rng.next() * rng.next();
    const double off = (rng.next() + rng.next() + rng.next() - 1.5) * spread;
    const Point2 c{2 + 43 * t - off * 0.7, 2 + 43 * t + 6 * std::sin(t * 9) + off * 0.7};
    const double a = rng.next() * 2 * 3.14159265, len = 0.3 + 0.4 * rng.next();
    const Point2 from{std::clamp(c.x, 0.0, extent), std::clamp(c.y, 0.0, extent)};
    const Point2 to{std::clamp(c.x + len * std::cos(a), 0.0, extent), std::clamp(c.y + len * std::sin(a), 0.0, extent)};
    l.addSegment(from, to);
  }
  return l;
}

Scene typicalScene(std::shared_ptr<const CostMap> map, std::size_t segments) {
  const Palette pal = Palette::paper();
  Panel p;
  p.title = "GEGRH, step 20000";
  p.region = map->worldBounds();
  p.layers.push_back({"maps", true, ImageLayer{map, ColorMap::grey(), 1.0f}});
  PolylineLayer exp = expansions(segments, 48.0, 7);
  exp.style.color = pal.expansions.withAlpha(segments > 100000 ? 60 : 140);
  p.layers.push_back({"expansions", true, std::move(exp)});
  PolylineLayer sol;
  sol.style = {pal.solution, 3.0f, std::nullopt};
  std::vector<Point2> path;
  for (int i = 0; i <= 200; ++i) {
    const double t = i / 200.0;
    path.push_back({2 + 43 * t, 2 + 43 * t + 6 * std::sin(t * 9)});
  }
  sol.addPolyline(path);
  p.layers.push_back({"solution", true, std::move(sol)});
  PointLayer sg;
  sg.markers.push_back({{2, 2}, 7, pal.start, MarkerShape::Circle, {0, 0, 0, 255}, 1.5f});
  sg.markers.push_back({path.back(), 8, pal.goal, MarkerShape::Diamond, {0, 0, 0, 255}, 1.5f});
  p.layers.push_back({"start_goal", true, std::move(sg)});
  Scene s;
  s.panels.push_back(std::move(p));
  s.legend.entries = {{pal.solution, "solution", LegendKind::Line}, {pal.expansions, "expansions", LegendKind::Line},
                      {pal.start, "start", LegendKind::Marker}, {pal.goal, "goal", LegendKind::Marker}};
  s.layout.textPx = 16;
  s.legend.corner = LegendCorner::BottomRight;
  return s;
}

struct Timed {
  double ms = 0.0;  // median wall time of f
  render::RenderTimings split;  // of the median run
  render::DrawStats stats;        // of the median run
};

// Median of n runs of f, each after an untimed setup().
Timed medianMs(int n, const std::function<void()>& setup, const std::function<void()>& f,
               const render::OffscreenRenderer* r = nullptr) {
  std::vector<Timed> t;
  for (int i = 0; i < n; ++i) {
    if (setup) setup();
    const auto a = std::chrono::steady_clock::now();
    f();
    Timed x;
    x.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count();
    if (r) {
      x.split = r->lastTimings();
      x.stats = r->lastStats();
    }
    t.push_back(x);
  }
  std::sort(t.begin(), t.end(), [](const Timed& p, const Timed& q) { return p.ms < q.ms; });
  return t[t.size() / 2];
}

void printSplit(const char* what, const Timed& t) {
  std::printf("  %-24s: geometry %6.1f | submit %6.1f | raster %7.1f | resolve %5.1f | readback %5.1f ms"
              " | line buffers built %zu (recycled %zu), reused %zu\n",
              what, t.stats.buildMs, t.split.drawMs - t.stats.buildMs, t.split.rasterMs, t.split.resolveMs,
              t.split.readbackMs, t.stats.lineBuffersBuilt, t.stats.lineBuffersRecycled, t.stats.lineBuffersReused);
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 9;
  render::OffscreenOptions options;
  std::filesystem::path out = "/tmp";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeat" && i + 1 < argc) repeat = std::max(1, std::stoi(argv[++i]));
    else if (a == "--samples" && i + 1 < argc) options.samples = std::stoi(argv[++i]);
    else if (a == "--lines" && i + 1 < argc) {
      const std::string v = argv[++i];
      options.renderer.lines = v == "quads" ? render::LineTechnique::Quads : render::LineTechnique::Auto;
    } else if (a == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else {
      std::printf("Usage: bench_render [--repeat N] [--samples S] [--lines auto|quads] [--out DIR]\n");
      return a == "--help" ? 0 : 2;
    }
  }
  std::printf("%s\n", buildInfoString().c_str());
  auto r = render::OffscreenRenderer::create(options);
  if (!r) {
    std::printf("bench_render: %s\n", r.error().describe().c_str());
    return 1;
  }
  const bool quads = options.renderer.lines == render::LineTechnique::Quads || r->glInfo().maxLineWidth < 3.0f;
  std::printf("%s | GL %s | %s | MSAA %d samples | lines as %s\n", r->context().description().c_str(),
              r->glInfo().version.c_str(), r->glInfo().renderer.c_str(), r->samples(), quads ? "quads" : "wide GL lines");
  constexpr int kSize = 1024;
  const auto map = typicalMap();
  Scene typical = typicalScene(map, 20000);
  Scene million;
  const std::size_t typicalSegs = std::get<PolylineLayer>(typical.panels[0].layers[1].content).segmentCount();

  RgbaImage img;
  auto renderInto = [&](const Scene& s) {
    auto res = r->render(s, kSize, kSize);
    if (!res) {
      std::printf("render failed: %s\n", res.error().describe().c_str());
      std::exit(1);
    }
    img = std::move(res).value();
  };
  const int fewer = std::max(3, repeat / 3);
  Scene fresh;
  const Timed first = medianMs(
      fewer, [&] { fresh = typicalScene(std::make_shared<const CostMap>(*map), 20000); },  // a new map object: upload
      [&] { renderInto(fresh); }, &*r);
  renderInto(typical);  // warm the texture cache
  const Timed typicalNew = medianMs(repeat, [&] { typical = typicalScene(map, 20000); }, [&] { renderInto(typical); }, &*r);
  const Timed typicalSame = medianMs(repeat, nullptr, [&] { renderInto(typical); }, &*r);
  const RgbaImage typicalImg = img;
  std::vector<std::uint8_t> png;
  const Timed encode = medianMs(repeat, nullptr, [&] { png = encodePng(typicalImg).value(); });
  std::string svg;
  const Timed svgT = medianMs(fewer, nullptr, [&] { svg = writeSvg(typical, {kSize, kSize, true}).value(); });
  const Timed millionNew = medianMs(fewer, [&] { million = typicalScene(map, 1000000); }, [&] { renderInto(million); }, &*r);
  const Timed millionSame = medianMs(fewer, nullptr, [&] { renderInto(million); }, &*r);
  const RgbaImage millionImg = img;

  // A real trace: the demo problem planned in GEGRH, its final state drawn by buildScene over the
  // primary map (the snapshot `hyposcope render --last --panels primary` makes).
  const std::string problemFile = std::string(HYPOSCOPE_SOURCE_DIR) + "/datasets/demo/demo-d00_c03.json";
  auto problem = readProblem(problemFile);
  if (!problem) {
    std::printf("bench_render: %s\n", problem.error().message.c_str());
    return 1;
  }
  problem->planner.mode = Mode::GEGRH;
  RecordingSink sink;
  (void)makePlanner(Mode::GEGRH)->solve(*problem, StopCondition::after(5.0), &sink);
  const Trace trace = Trace::fromEvents(traceMetadata(*problem), sink.take());
  const Replay replay(trace);
  const TraceState state = replay.stateAt(trace.size() - 1).value();
  const SceneSource source = SceneSource::fromProblem(*problem).value();
  TraceViewOptions view;
  view.panels = {{{0}, ""}};
  Scene demo;
  const Timed build = medianMs(repeat, nullptr, [&] { demo = buildScene(state, source, view).value(); });
  std::size_t demoSegs = 0;
  for (const Layer* l : traceLayersOfKind(demo.panels[0], "expansions")) demoSegs += std::get<PolylineLayer>(l->content).segmentCount();
  std::size_t demoMarkers = 0;
  for (const Layer& l : demo.panels[0].layers)
    if (const auto* p = std::get_if<PointLayer>(&l.content)) demoMarkers += p->markers.size();
  renderInto(demo);  // the map texture
  const Timed demoNew = medianMs(repeat, [&] { demo = buildScene(state, source, view).value(); }, [&] { renderInto(demo); }, &*r);
  const Timed demoSame = medianMs(repeat, nullptr, [&] { renderInto(demo); }, &*r);
  const RgbaImage demoImg = img;

  std::printf("\nmedians of %d runs (%dx%d; 1M segments and first render: %d runs)\n", repeat, kSize, kSize, fewer);
  auto line = [](const std::string& what, double ms) { std::printf("  %-70s: %8.2f ms\n", what.c_str(), ms); };
  line("typical (480x480 map, " + std::to_string(typicalSegs) + " segments), map cached, new scene", typicalNew.ms);
  line("typical, same scene redrawn", typicalSame.ms);
  line("typical, first time (colourise + upload map)", first.ms);
  line("1,000,000 segments, new scene", millionNew.ms);
  line("1,000,000 segments, same scene redrawn", millionSame.ms);
  line("demo GEGRH trace, last step: buildScene (" + std::to_string(trace.size()) + " events)", build.ms);
  line("demo GEGRH trace, last step (" + std::to_string(demoSegs) + " segments, " + std::to_string(demoMarkers) +
           " markers), new scene",
       demoNew.ms);
  line("demo GEGRH trace, last step, same scene redrawn", demoSame.ms);
  line("PNG encode of the typical snapshot (" + std::to_string(png.size()) + " bytes)", encode.ms);
  line("SVG of the typical scene (" + std::to_string(svg.size()) + " bytes)", svgT.ms);
  std::printf("where the time goes (the median run)\n");
  printSplit("typical, new scene", typicalNew);
  printSplit("demo, new scene", demoNew);
  printSplit("demo, same scene", demoSame);
  printSplit("1M segments, new scene", millionNew);
  printSplit("1M segments, same scene", millionSame);
  std::printf("ratios\n");
  std::printf("  PNG encode / render typical      : %6.2f\n", encode.ms / typicalNew.ms);
  std::printf("  render 1M segments / typical     : %6.2f\n", millionNew.ms / typicalNew.ms);
  std::printf("  first render / new-scene render  : %6.2f\n", first.ms / typicalNew.ms);
  std::printf("  demo snapshot (render + encode)  : %6.1f per second\n", 1000.0 / (demoNew.ms + encode.ms));

  std::filesystem::create_directories(out);
  const std::string tag = "_msaa" + std::to_string(r->samples());
  (void)writePngFile(typicalImg, out / ("hyposcope_bench_typical_1024" + tag + ".png"));
  (void)writePngFile(millionImg, out / ("hyposcope_bench_1m_1024" + tag + ".png"));
  (void)writePngFile(demoImg, out / ("hyposcope_bench_demo_1024" + tag + ".png"));
  std::printf("renders written to %s/hyposcope_bench_{typical,1m,demo}_1024%s.png\n", out.c_str(), tag.c_str());
  return 0;
}
