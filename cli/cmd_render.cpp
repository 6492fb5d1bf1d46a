// hyposcope render: one trace step as a PNG (OpenGL through EGL, off screen) or an SVG.
// hyposcope figure: plans a problem in several modes and draws the paper's comparison figures.
#include <algorithm>
#include <iostream>
#include <sstream>
#include <string>

#include "args.hpp"
#include "commands.hpp"
#include "hyposcope/render/offscreen.hpp"
#include "hyposcope/scene/figure.hpp"
#include "hyposcope/scene/svg_writer.hpp"
#include "hyposcope/scene/trace_scene.hpp"
#include "hyposcope/session/debug_session.hpp"
#include "hyposcope/world/png_codec.hpp"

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

void printRun(Mode, const SolveResult& r) {
  std::cerr << "  " << solveStatusName(r.status) << ", path " << r.pathDuration << " s, planning "
            << r.stats.planningTime << " s, " << r.stats.expansions << " expansions\n";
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

  SessionFileOptions open;
  if (auto p = a.get("problem")) open.problem = *p;
  auto session = DebugSession::openFile(a.positional()[0], open);
  if (!session) {
    std::cerr << "hyposcope render: " << session.error().describe() << "\n";
    return 1;
  }
  if (session->size() == 0) {
    std::cerr << "hyposcope render: " << a.positional()[0] << " holds no events\n";
    return 1;
  }
  if (const Error* e = session->problemError()) {
    std::cerr << "hyposcope render: " << e->message << "\n";
    return 1;
  }
  if (auto p = a.get("panels")) {
    auto panels = parsePanels(*p, session->hypothesisCount());
    if (!panels) return usageError("render", "--panels: " + panels.error().message);
    view.panels = *panels;
  }
  const std::uint64_t k = step ? static_cast<std::uint64_t>(*step) : session->size() - 1;
  auto scene = session->scene(k, view);
  if (!scene) {
    std::cerr << "hyposcope render: " << scene.error().message << "\n";
    return 1;
  }
  const auto wh = size ? *size : suggestedImageSize(**scene, (*scene)->panels.size() == 1 ? 1024 : 800);
  return writeScene("render", **scene, wh.first, wh.second, *out);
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
  Scene scene;
  if (kind == "search") {
    // The search-space figure: the last mode's final search tree over primary | secondary.
    Problem p = *problem;
    p.planner.mode = modes.back();
    std::cerr << "planning " << modeName(p.planner.mode) << "...\n";
    auto session = DebugSession::plan(p);
    if (!session) {
      std::cerr << "hyposcope figure: " << session.error().message << "\n";
      return 1;
    }
    session->wait();
    if (const auto& r = session->status().result) printRun(p.planner.mode, *r);
    TraceViewOptions view;
    view.palette = *palette;
    if (problem->world.size() >= 2) view.panels = {{{0}, "primary hypothesis"}, {{1}, "secondary hypothesis"}};
    auto built = session->size() > 0 ? session->scene(session->size() - 1, view)
                                     : Result<const Scene*>(makeError(ErrorKind::Invalid, "the plan made no events"));
    if (!built) {
      std::cerr << "hyposcope figure: " << built.error().message << "\n";
      return 1;
    }
    scene = **built;
  } else {
    const auto runs = planModes(*problem, modes, [](Mode m, const SolveResult* r) {
      if (r) {
        printRun(m, *r);
      } else {
        std::cerr << "planning " << modeName(m) << "...\n";
      }
    });
    scene = comparisonFigure(*problem, runs, *palette);
  }
  const auto wh = size ? *size : suggestedImageSize(scene, 700);
  return writeScene("figure", scene, wh.first, wh.second, *out);
}

}  // namespace hyposcope::cli
