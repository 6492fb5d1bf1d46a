// Off-screen rendering benchmark (EGL + Mesa llvmpipe when there is no GPU). Measures, side by
// side in one run and as medians of N runs:
//   - a 1024x1024 snapshot of a typical scene (480x480 cost map, ~20k expansion segments,
//     a solution, markers, legend), with the map texture already cached (the viewer/server case)
//     and the first render that colourises and uploads the map;
//   - a 1024x1024 render of one million line segments;
//   - PNG encoding of the 1024x1024 snapshot, and writing the scene as SVG.
// Usage: bench_render [--repeat N] [--samples S] [--out DIR]
//   S: MSAA samples wanted (default 4; 0 = none); DIR gets the PNGs (default /tmp)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "hyposcope/build_info.hpp"
#include "hyposcope/planner.hpp"
#include "hyposcope/replay.hpp"
#include "hyposcope/trace_metadata.hpp"
#include "hyposcope/trace_scene.hpp"
#include "hyposcope/png_codec.hpp"
#include "hyposcope/render/offscreen.hpp"
#include "hyposcope/scene.hpp"
#include "hyposcope/svg_writer.hpp"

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

double medianMs(int n, const std::function<void()>& f) {
  std::vector<double> t;
  for (int i = 0; i < n; ++i) {
    const auto a = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 9;
  int samples = 0;  // the renderer's default: lines antialias in the shader
  std::filesystem::path out = "/tmp";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeat" && i + 1 < argc) repeat = std::max(1, std::stoi(argv[++i]));
    else if (a == "--samples" && i + 1 < argc) samples = std::stoi(argv[++i]);
    else if (a == "--out" && i + 1 < argc) out = argv[++i];
    else {
      std::printf("Usage: bench_render [--repeat N] [--samples S] [--out DIR]\n");
      return a == "--help" ? 0 : 2;
    }
  }
  std::printf("%s\n", buildInfoString().c_str());
  auto r = render::OffscreenRenderer::create({samples});
  if (!r) {
    std::printf("bench_render: %s\n", r.error().describe().c_str());
    return 1;
  }
  std::printf("%s | GL %s | %s | MSAA %d samples\n", r->context().description().c_str(), r->glInfo().version.c_str(),
              r->glInfo().renderer.c_str(), r->samples());
  constexpr int kSize = 1024;
  const auto map = typicalMap();
  const Scene typical = typicalScene(map, 20000);
  const Scene million = typicalScene(map, 1000000);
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
  const double firstMs = medianMs(std::max(3, repeat / 3), [&] {
    const Scene fresh = typicalScene(std::make_shared<const CostMap>(*map), 20000);  // a new map object: upload
    renderInto(fresh);
  });
  renderInto(typical);  // warm the texture cache
  const double typicalMs = medianMs(repeat, [&] { renderInto(typical); });
  const RgbaImage typicalImg = img;
  std::vector<std::uint8_t> png;
  const double encodeMs = medianMs(repeat, [&] { png = encodePng(typicalImg).value(); });
  std::string svg;
  const double svgMs = medianMs(std::max(3, repeat / 3), [&] { svg = writeSvg(typical, {kSize, kSize, true}).value(); });
  renderInto(million);
  const double millionMs = medianMs(std::max(3, repeat / 3), [&] { renderInto(million); });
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
  const double buildMs = medianMs(repeat, [&] { demo = buildScene(state, source, view).value(); });
  const std::size_t demoSegs = std::get<PolylineLayer>(demo.panels[0].findLayer("expansions")->content).segmentCount();
  renderInto(demo);
  const double demoMs = medianMs(repeat, [&] { renderInto(demo); });
  const RgbaImage demoImg = img;

  std::printf("\nmedians of %d runs (%dx%d)\n", repeat, kSize, kSize);
  std::printf("  render typical (480x480 map, %zu segments), map cached : %8.2f ms\n", typicalSegs, typicalMs);
  std::printf("  render typical, first time (colourise + upload map)     : %8.2f ms\n", firstMs);
  std::printf("  render 1,000,000 segments                                : %8.2f ms\n", millionMs);
  std::printf("  demo GEGRH trace, last step: buildScene (%zu events)     : %8.2f ms\n", trace.size(), buildMs);
  std::printf("  demo GEGRH trace, last step: render (%zu segments)      : %8.2f ms\n", demoSegs, demoMs);
  std::printf("  PNG encode of the typical snapshot (%zu bytes)          : %8.2f ms\n", png.size(), encodeMs);
  std::printf("  SVG of the typical scene (%zu bytes)                    : %8.2f ms\n", svg.size(), svgMs);
  std::printf("ratios\n");
  std::printf("  PNG encode / render typical      : %6.2f\n", encodeMs / typicalMs);
  std::printf("  render 1M segments / typical     : %6.2f\n", millionMs / typicalMs);
  std::printf("  first render / cached render     : %6.2f\n", firstMs / typicalMs);
  std::printf("  snapshot (render + encode) rate  : %6.1f per second\n", 1000.0 / (typicalMs + encodeMs));

  std::filesystem::create_directories(out);
  const std::string tag = "_msaa" + std::to_string(r->samples());
  (void)writePngFile(typicalImg, out / ("hyposcope_bench_typical_1024" + tag + ".png"));
  (void)writePngFile(millionImg, out / ("hyposcope_bench_1m_1024" + tag + ".png"));
  (void)writePngFile(demoImg, out / ("hyposcope_bench_demo_1024" + tag + ".png"));
  std::printf("renders written to %s/hyposcope_bench_{typical,1m,demo}_1024%s.png\n", out.c_str(), tag.c_str());
  return 0;
}
