// hyposcope render: one trace step as a PNG (OpenGL through EGL, off screen) or an SVG.
// hyposcope figure: plans a problem in several modes and draws the paper's comparison figures.
#include <algorithm>
#include <iostream>
#include <sstream>
#include <string>

#include "args.hpp"
#include "commands.hpp"
#include "hyposcope/search/planner.hpp"
#include "hyposcope/world/png_codec.hpp"
#include "hyposcope/render/offscreen.hpp"
#include "hyposcope/trace/replay.hpp"
#include "hyposcope/scene/svg_writer.hpp"
#include "hyposcope/trace/trace.hpp"
#include "hyposcope/trace/trace_metadata.hpp"
#include "hyposcope/scene/trace_scene.hpp"

namespace hyposcope::cli {
namespace {

constexpr const char* kRenderHelp = R"(Usage: hyposcope render TRACE (--step K | --last) -o OUT.png|OUT.svg [options]

Draws the search state after event K of a trace: the cost maps, the search tree (edges as the
swept primitive curves), OPEN, nodes removed or invalidated by graph revision, divergence points,
reroutes, each hypothesis's path and the best solution so far. PNG output is drawn with OpenGL
off screen (EGL; Mesa llvmpipe works without a GPU or display); SVG output needs no GL at all.

Options:
  --step K           event index (0-based); --last for the final event
  -o, --out FILE     output; .png or .svg
  --layers a,b,...   layers to draw (default all): maps, expansions, reroute_search, open, revised,
                     invalid, divergence, hypothesis_paths, reroutes, solution, start_goal,
                     scale_bar, legend
  --panels SPEC      which hypotheses' maps go in which panel: primary,secondary (side by side),
                     0,1,2, overlay (all in one), or 0+1 (one panel with two maps).
                     Default: one panel per hypothesis for PEH/GEH/GEGRH, primary only for SH/VEH
  --size WxH         image size in pixels, 1..16384 per side (default: 1024 wide per single
                     panel, 800 per panel side by side, the height following the maps)
  --problem FILE     the problem file the trace was planned on (default: the one its metadata
                     names); every map is checked against the content hash in the trace
  --palette NAME     paper (default) or colorblind (Okabe-Ito)
  --region x0,y0,x1,y1  world rectangle to show (metres)
Exit codes: 0 ok, 1 unreadable input or rendering failed, 2 bad arguments.
)";

constexpr const char* kFigureHelp = R"(Usage: hyposcope figure PROBLEM --modes sh,gegrh -o OUT.svg|OUT.png [options]

Plans PROBLEM in each mode and draws a comparison figure like the paper's:
  --kind paths    (default) one panel per map (the successive, disagreeing hypotheses), each with
                  every mode's primary trajectory: SH magenta, multi-hypothesis modes blue, VEH
                  orange, as in the paper's SH-vs-multi-hypothesis and GEGRH-vs-VEH figures
  --kind search   the search-space figure of the last mode given: its final search tree over the
                  primary | secondary hypothesis panels

Options:
  --modes a,b       modes to plan (default sh,gegrh)
  --hypotheses N    maps used (default: all of the problem's)
  --time-limit S    per mode (default: the problem's)
  -o, --out FILE    .svg or .png
  --size WxH        image size (default: 700 px per panel, the height following the maps)
  --palette NAME    paper or colorblind
)";

Result<std::pair<int, int>> parseSize(const std::string& s) {
  const auto x = s.find('x');
  if (x == std::string::npos) return makeError(ErrorKind::Invalid, "--size must be WxH, e.g. 1024x1024, got '" + s + "'");
  try {
    std::size_t a = 0, b = 0;
    const long w = std::stol(s.substr(0, x), &a);
    const long h = std::stol(s.substr(x + 1), &b);
    if (a != x || b != s.size() - x - 1) throw std::invalid_argument("trailing");
    if (w < 1 || h < 1 || w > kMaxImageSide || h > kMaxImageSide) {
      return makeError(ErrorKind::Invalid, "--size " + s + " is outside 1.." + std::to_string(kMaxImageSide) + " pixels per side");
    }
    return std::pair<int, int>{static_cast<int>(w), static_cast<int>(h)};
  } catch (const std::exception&) {
    return makeError(ErrorKind::Invalid, "--size must be WxH, e.g. 1024x1024, got '" + s + "'");
  }
}

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Writes a scene as SVG or (through EGL) PNG, by the output's extension.
int writeScene(const char* cmd, const Scene& scene, int width, int height, const std::string& out) {
  if (endsWith(out, ".svg")) {
    SvgOptions so;
    so.width = width;
    so.height = height;
    if (auto r = writeSvgFile(scene, so, out); !r) {
      std::cerr << "hyposcope " << cmd << ": " << r.error().message << "\n";
      return 1;
    }
    return 0;
  }
  auto renderer = render::OffscreenRenderer::create();
  if (!renderer) {
    std::cerr << "hyposcope " << cmd << ": cannot draw PNG: " << renderer.error().message
              << "\n(SVG output needs no GL: use -o FILE.svg)\n";
    return 1;
  }
  auto image = renderer->render(scene, width, height);
  if (!image) {
    std::cerr << "hyposcope " << cmd << ": " << image.error().message << "\n";
    return 1;
  }
  if (auto w = writePngFile(*image, out); !w) {
    std::cerr << "hyposcope " << cmd << ": " << w.error().message << "\n";
    return 1;
  }
  return 0;
}

Argv withShortOut(const Argv& argv) {
  Argv a = argv;
  for (auto& s : a) {
    if (s == "-o") s = "--out";
  }
  return a;
}

Result<Palette> paletteNamed(const std::optional<std::string>& name) {
  if (!name || *name == "paper") return Palette::paper();
  if (*name == "colorblind") return Palette::colorBlindSafe();
  return makeError(ErrorKind::Invalid, "--palette must be paper or colorblind, got '" + *name + "'");
}

}  // namespace

int runRender(const Argv& argv) {
  Args a(withShortOut(argv), {"step", "out", "layers", "panels", "size", "problem", "palette", "region"}, {"last"});
  if (a.help()) {
    std::cout << kRenderHelp;
    return 0;
  }
  if (!a.ok()) return usageError("render", a.error());
  if (a.positional().size() != 1) return usageError("render", "expected one TRACE file");
  if (a.has("step") == a.has("last")) return usageError("render", "give exactly one of --step K or --last");
  const auto out = a.get("out");
  if (!out) return usageError("render", "give the output with -o FILE.png or -o FILE.svg");
  if (!endsWith(*out, ".png") && !endsWith(*out, ".svg")) return usageError("render", "the output must end in .png or .svg");
  const auto step = a.integer("step");
  if (!a.ok()) return usageError("render", a.error());
  if (step && *step < 0) return usageError("render", "--step must be >= 0");
  std::optional<std::pair<int, int>> size;
  if (auto s = a.get("size")) {
    auto parsed = parseSize(*s);
    if (!parsed) return usageError("render", parsed.error().message);
    size = *parsed;
  }
  TraceViewOptions view;
  if (auto l = a.get("layers")) {
    view.layers = splitList(*l);
    if (auto v = validateLayerNames(view.layers); !v) return usageError("render", "--layers: " + v.error().message);
  }
  auto palette = paletteNamed(a.get("palette"));
  if (!palette) return usageError("render", palette.error().message);
  view.palette = *palette;
  if (auto r = a.get("region")) {
    const auto parts = splitList(*r);
    try {
      if (parts.size() != 4) throw std::invalid_argument("count");
      view.region = Bounds2{std::stod(parts[0]), std::stod(parts[1]), std::stod(parts[2]), std::stod(parts[3])};
    } catch (const std::exception&) {
      return usageError("render", "--region must be x0,y0,x1,y1 in metres");
    }
    if (!(view.region->maxX > view.region->minX && view.region->maxY > view.region->minY)) {
      return usageError("render", "--region must have x1 > x0 and y1 > y0");
    }
  }

  auto trace = Trace::load(a.positional()[0]);
  if (!trace) {
    std::cerr << "hyposcope render: " << trace.error().describe() << "\n";
    return 1;
  }
  if (trace->size() == 0) {
    std::cerr << "hyposcope render: " << a.positional()[0] << " holds no events\n";
    return 1;
  }
  const std::uint64_t k = step ? static_cast<std::uint64_t>(*step) : trace->size() - 1;
  std::optional<std::filesystem::path> problemFile;
  if (auto p = a.get("problem")) problemFile = *p;
  auto problem = problemForTrace(*trace, problemFile);
  if (!problem) {
    std::cerr << "hyposcope render: " << problem.error().message << "\n";
    return 1;
  }
  Replay replay(*trace);
  auto state = replay.stateAt(k);
  if (!state) {
    std::cerr << "hyposcope render: " << state.error().message << "\n";
    return 1;
  }
  if (auto p = a.get("panels")) {
    auto panels = parsePanels(*p, state->hypothesisCount());
    if (!panels) return usageError("render", "--panels: " + panels.error().message);
    view.panels = *panels;
  }
  auto source = SceneSource::fromProblem(*problem);
  if (!source) {
    std::cerr << "hyposcope render: " << source.error().message << "\n";
    return 1;
  }
  auto scene = buildScene(*state, *source, view);
  if (!scene) {
    std::cerr << "hyposcope render: " << scene.error().message << "\n";
    return 1;
  }
  const auto wh = size ? *size : suggestedImageSize(*scene, scene->panels.size() == 1 ? 1024 : 800);
  return writeScene("render", *scene, wh.first, wh.second, *out);
}

int runFigure(const Argv& argv) {
  Args a(withShortOut(argv), {"modes", "out", "kind", "size", "palette", "hypotheses", "time-limit"}, {});
  if (a.help()) {
    std::cout << kFigureHelp;
    return 0;
  }
  if (!a.ok()) return usageError("figure", a.error());
  if (a.positional().size() != 1) return usageError("figure", "expected one PROBLEM file");
  const auto out = a.get("out");
  if (!out) return usageError("figure", "give the output with -o FILE.svg or -o FILE.png");
  if (!endsWith(*out, ".png") && !endsWith(*out, ".svg")) return usageError("figure", "the output must end in .png or .svg");
  const std::string kind = a.get("kind").value_or("paths");
  if (kind != "paths" && kind != "search") return usageError("figure", "--kind must be paths or search");
  std::vector<Mode> modes;
  for (const auto& name : splitList(a.get("modes").value_or("sh,gegrh"))) {
    auto m = parseMode(name);
    if (!m) return usageError("figure", "--modes: " + m.error().message);
    modes.push_back(*m);
  }
  if (modes.empty()) return usageError("figure", "--modes needs at least one mode");
  std::optional<std::pair<int, int>> size;
  if (auto s = a.get("size")) {
    auto parsed = parseSize(*s);
    if (!parsed) return usageError("figure", parsed.error().message);
    size = *parsed;
  }
  auto palette = paletteNamed(a.get("palette"));
  if (!palette) return usageError("figure", palette.error().message);
  const auto hyps = a.integer("hypotheses");
  const auto limit = a.number("time-limit");
  if (!a.ok()) return usageError("figure", a.error());

  auto problem = readProblem(a.positional()[0]);
  if (!problem) {
    std::cerr << "hyposcope figure: " << problem.error().message << "\n";
    return 1;
  }
  if (hyps) {
    if (*hyps < 1 || static_cast<std::size_t>(*hyps) > problem->world.size()) {
      return usageError("figure", "--hypotheses must be between 1 and " + std::to_string(problem->world.size()));
    }
    problem->world = problem->world.newest(static_cast<std::size_t>(*hyps));
    problem->mapPaths.resize(static_cast<std::size_t>(*hyps));
  }
  if (limit) {
    if (!(*limit > 0)) return usageError("figure", "--time-limit must be > 0");
    problem->planner.timeLimit = *limit;
  }
  auto source = SceneSource::fromProblem(*problem);
  if (!source) {
    std::cerr << "hyposcope figure: " << source.error().message << "\n";
    return 1;
  }

  struct Planned {
    Mode mode;
    SolveResult result;
    std::vector<Event> events;
  };
  std::vector<Planned> planned;
  for (Mode m : modes) {
    RecordingSink sink;
    Problem p = *problem;
    p.planner.mode = m;
    std::cerr << "planning " << modeName(m) << "...\n";
    const bool keep = kind == "search" && m == modes.back();
    SolveResult r = makePlanner(m)->solve(p, StopCondition::after(p.planner.timeLimit), keep ? &sink : nullptr);
    std::cerr << "  " << solveStatusName(r.status) << ", path " << r.pathDuration << " s, planning "
              << r.stats.planningTime << " s, " << r.stats.expansions << " expansions\n";
    planned.push_back({m, std::move(r), keep ? sink.take() : std::vector<Event>{}});
  }

  Scene scene;
  if (kind == "search") {
    Problem p = *problem;
    p.planner.mode = modes.back();
    Trace trace = Trace::fromEvents(traceMetadata(p), std::move(planned.back().events));
    Replay replay(trace);
    auto state = replay.stateAt(trace.size() - 1);
    if (!state) {
      std::cerr << "hyposcope figure: " << state.error().message << "\n";
      return 1;
    }
    TraceViewOptions view;
    view.palette = *palette;
    if (problem->world.size() >= 2) view.panels = {{{0}, "primary hypothesis"}, {{1}, "secondary hypothesis"}};
    auto built = buildScene(*state, *source, view);
    if (!built) {
      std::cerr << "hyposcope figure: " << built.error().message << "\n";
      return 1;
    }
    scene = std::move(*built);
  } else {
    const Palette& pal = *palette;
    auto colorOf = [&](Mode m) {
      if (m == Mode::SH) return pal.singleHypothesis;
      if (m == Mode::VEH) return Rgba{230, 159, 0, 255};
      return pal.multiHypothesis;
    };
    // The region: every mode's trajectory, start and goal, with a margin (the maps reach far beyond).
    Bounds2 region{problem->start.x, problem->start.y, problem->start.x, problem->start.y};
    auto grow = [&](double x, double y) {
      region = {std::min(region.minX, x), std::min(region.minY, y), std::max(region.maxX, x), std::max(region.maxY, y)};
    };
    grow(problem->goal.x, problem->goal.y);
    for (const auto& pl : planned) {
      for (const auto& q : pl.result.trajectory) grow(q.x, q.y);
    }
    const double pad = std::max(6.0, 0.15 * std::max(region.maxX - region.minX, region.maxY - region.minY));
    region = {region.minX - pad, region.minY - pad, region.maxX + pad, region.maxY + pad};
    for (std::size_t h = 0; h < problem->world.size() && h < 3; ++h) {
      Panel panel;
      panel.region = region;
      panel.title = std::string(h == 0 ? "newest map (primary)" : h == 1 ? "previous map" : "map before that") +
                    " - hypothesis " + std::to_string(h);
      panel.layers.push_back({"maps", true, ImageLayer{source->map(h), ColorMap::grey(), 1.0f}});
      for (std::size_t i = 0; i < planned.size(); ++i) {
        const auto& pl = planned[i];
        PolylineLayer line;
        // Each later mode a little thinner, so paths that coincide stay visible side by side.
        line.style = {colorOf(pl.mode), std::max(1.5f, 5.0f - 1.5f * static_cast<float>(i)), std::nullopt};
        std::vector<Point2> pts;
        for (const auto& q : pl.result.trajectory) pts.push_back({q.x, q.y});
        if (pts.size() >= 2) line.addPolyline(pts);
        panel.layers.push_back({std::string("path_") + std::string(modeName(pl.mode)), true, std::move(line)});
      }
      PolygonLayer sg;
      const auto& pr = *problem;
      Polygon goal;
      for (int i = 0; i < 48; ++i) {
        const double ang = 2 * M_PI * i / 48;
        goal.points.push_back({pr.goal.x + pr.goal.positionTolerance * std::cos(ang),
                               pr.goal.y + pr.goal.positionTolerance * std::sin(ang)});
      }
      goal.fill = pal.goal.withAlpha(60);
      goal.stroke = pal.goal;
      sg.polygons.push_back(goal);
      panel.layers.push_back({"start_goal", true, sg});
      PointLayer pts;
      pts.markers.push_back({{pr.start.x, pr.start.y}, 4.0f, pal.start, MarkerShape::Circle});
      panel.layers.push_back({"start_goal", true, pts});
      scene.panels.push_back(std::move(panel));
    }
    for (const auto& pl : planned) {
      std::ostringstream label;
      label.precision(3);
      label << modeName(pl.mode) << " (" << pl.result.pathDuration << " s)";
      scene.legend.entries.push_back({colorOf(pl.mode), label.str(), LegendKind::Line});
    }
    scene.legend.entries.push_back({pal.start, "start", LegendKind::Marker});
    scene.legend.entries.push_back({pal.goal, "goal", LegendKind::Patch});
    scene.legend.corner = LegendCorner::Auto;  // the goal often sits where TopRight would be
  }
  const auto wh = size ? *size : suggestedImageSize(scene, 700);
  return writeScene("figure", scene, wh.first, wh.second, *out);
}

}  // namespace hyposcope::cli
