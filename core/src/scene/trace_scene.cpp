// buildScene: a replayed search state drawn as Scene layers in world coordinates.
#include "hyposcope/scene/trace_scene.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "hyposcope/lattice/control_set.hpp"
#include "hyposcope/trace/trace_metadata.hpp"

namespace hyposcope {

namespace {

constexpr std::string_view kExtraLayers[] = {"scale_bar", "legend"};

const char* ordinalName(std::uint32_t h) {
  switch (h) {
    case 0: return "primary";
    case 1: return "secondary";
    case 2: return "tertiary";
    default: return nullptr;
  }
}

std::string hypothesisTitle(std::uint32_t h) {
  const char* o = ordinalName(h);
  return o ? std::string(o) + " hypothesis (map " + std::to_string(h) + ")" : "hypothesis " + std::to_string(h);
}

// Geometry helpers over the lattice.
class Geometry {
 public:
  Geometry(const SceneSource& src, double spacing) : src_(src), spacing_(std::max(0.05, spacing)) {
    const ControlSet& cs = src.space().controlSet();
    reduced_.resize(cs.size());
    for (std::size_t id = 0; id < cs.size(); ++id) {
      const auto& samples = cs.at(static_cast<std::uint16_t>(id)).samples;
      auto& out = reduced_[id];
      double last = -1e9;
      for (std::size_t i = 0; i < samples.size(); ++i) {
        if (i == 0 || i + 1 == samples.size() || samples[i].s - last >= spacing_) {
          out.push_back({samples[i].x, samples[i].y});
          last = samples[i].s;
        }
      }
    }
  }

  [[nodiscard]] Point2 position(const LatticeState& s) const {
    const Pose2 p = src_.space().pose(s);
    return {p.x, p.y};
  }

  // The primitive from a to b, if one joins them.
  [[nodiscard]] std::optional<std::uint16_t> primitiveBetween(const LatticeState& a, const LatticeState& b) const {
    const ControlSet& cs = src_.space().controlSet();
    for (std::uint16_t id : cs.idsFrom(a.heading)) {
      const Primitive& p = cs.at(id);
      if (p.dx == b.x - a.x && p.dy == b.y - a.y && p.endHeading == b.heading) return id;
    }
    return std::nullopt;
  }

  // Appends the curve of primitive `id` from state a (skipping its first point when `skipFirst`).
  void appendCurve(std::vector<Point2>& out, const LatticeState& a, std::uint16_t id, bool skipFirst) const {
    if (id >= reduced_.size()) return;
    const Point2 o = position(a);
    const auto& pts = reduced_[id];
    for (std::size_t i = skipFirst ? 1 : 0; i < pts.size(); ++i) out.push_back({o.x + pts[i].x, o.y + pts[i].y});
  }

  // The curve from a to b: the joining primitive, or a straight segment when none does.
  void appendEdge(std::vector<Point2>& out, const LatticeState& a, const LatticeState& b, bool skipFirst) const {
    if (auto id = primitiveBetween(a, b)) {
      appendCurve(out, a, *id, skipFirst);
    } else {
      if (!skipFirst) out.push_back(position(a));
      out.push_back(position(b));
    }
  }

 private:
  const SceneSource& src_;
  double spacing_;
  std::vector<std::vector<Point2>> reduced_;
};

// The lattice path start .. n as a polyline.
std::vector<Point2> pathPolyline(const TraceState& s, const Geometry& geo, NodeId n, ContextId c = 0) {
  std::vector<Point2> out;
  const auto path = s.pathTo(n, c);
  for (std::size_t i = 0; i < path.size(); ++i) {
    const ReplayNode node = s.node(path[i], c);
    if (i == 0) {
      out.push_back(geo.position(node.state));
      continue;
    }
    geo.appendEdge(out, s.node(path[i - 1], c).state, node.state, true);
  }
  return out;
}

std::vector<Point2> trajectoryPoints(const std::vector<TrajectoryPose>& t) {
  std::vector<Point2> out;
  out.reserve(t.size());
  for (const auto& p : t) out.push_back({p.x, p.y});
  return out;
}

const RerouteFinished* rerouteOf(const TraceState& s, const HypothesisState& h) {
  if (!h.rerouteFinished) return nullptr;
  const Event* e = s.eventAt(*h.rerouteFinished);
  return e ? std::get_if<RerouteFinished>(&e->payload) : nullptr;
}

Polygon footprint(const VehicleParams& v, double x, double y, double heading, Rgba fill, Rgba stroke) {
  const double c = std::cos(heading), sn = std::sin(heading);
  const double hl = v.length / 2, hw = v.width / 2;
  Polygon p;
  for (auto [dx, dy] : {std::pair{hl, hw}, std::pair{-hl, hw}, std::pair{-hl, -hw}, std::pair{hl, -hw}}) {
    p.points.push_back({x + dx * c - dy * sn, y + dx * sn + dy * c});
  }
  p.fill = fill;
  p.stroke = stroke;
  p.strokeWidthPx = 1.5f;
  return p;
}

Polygon disc(double x, double y, double r, std::optional<Rgba> fill, Rgba stroke) {
  Polygon p;
  for (int i = 0; i < 48; ++i) {
    const double a = 2 * M_PI * i / 48;
    p.points.push_back({x + r * std::cos(a), y + r * std::sin(a)});
  }
  p.fill = fill;
  p.stroke = stroke;
  p.strokeWidthPx = 1.5f;
  return p;
}

}  // namespace

Result<SceneSource> SceneSource::fromProblem(const Problem& problem) {
  auto space = SearchSpace::build(problem);
  if (!space) return space.error();
  SceneSource s;
  s.problem_ = std::make_shared<const Problem>(problem);
  s.space_ = std::make_shared<const SearchSpace>(std::move(*space));
  for (std::size_t h = 0; h < problem.world.size(); ++h) s.maps_.push_back(std::make_shared<const CostMap>(problem.world.at(h)));
  return s;
}

Result<Problem> problemForTrace(const Trace& trace, const std::optional<std::filesystem::path>& override) {
  const auto& m = trace.metadata();
  std::filesystem::path file;
  if (override) {
    file = *override;
  } else if (m.contains("problem") && m["problem"].is_object() && m["problem"].contains("file") &&
             m["problem"]["file"].is_string()) {
    file = m["problem"]["file"].get<std::string>();
  } else {
    return makeError(ErrorKind::Invalid, trace.origin().source +
                                             ": the trace does not say which problem file it was planned on; "
                                             "give it with --problem FILE");
  }
  auto problem = readProblem(file);
  if (!problem) return problem.error();
  if (!m.contains("maps") || !m["maps"].is_array()) return *problem;  // nothing recorded to check against
  const auto& maps = m["maps"];
  if (maps.size() > problem->world.size()) {
    return makeError(ErrorKind::Invalid, file.string() + " has " + std::to_string(problem->world.size()) +
                                             " maps but the trace was planned on " + std::to_string(maps.size()));
  }
  for (std::size_t i = 0; i < maps.size(); ++i) {
    const std::string want = maps[i].value("hash", std::string());
    const std::string have = costMapContentHashString(problem->world.at(i));
    if (!want.empty() && want != have) {
      const std::string name = i < problem->mapPaths.size() ? problem->mapPaths[i] : "map " + std::to_string(i);
      return makeError(ErrorKind::Invalid, file.string() + ": " + name + " has content " + have +
                                               " but the trace was planned on " + want +
                                               " (the map changed since; give the original with --problem)");
    }
  }
  if (maps.size() < problem->world.size() && !maps.empty()) {
    problem->world = problem->world.newest(maps.size());
    problem->mapPaths.resize(maps.size());
  }
  return *problem;
}

Result<void> validateLayerNames(const std::vector<std::string>& layers) {
  for (const auto& l : layers) {
    const bool known = std::find(kTraceLayerNames.begin(), kTraceLayerNames.end(), l) != kTraceLayerNames.end() ||
                       std::find(std::begin(kExtraLayers), std::end(kExtraLayers), l) != std::end(kExtraLayers);
    if (!known) {
      std::string list;
      for (auto n : kTraceLayerNames) list += (list.empty() ? "" : ", ") + std::string(n);
      for (auto n : kExtraLayers) list += ", " + std::string(n);
      return makeError(ErrorKind::Invalid, "unknown layer '" + l + "'; the layers are: " + list);
    }
  }
  return {};
}

Result<std::vector<ScenePanelSpec>> parsePanels(std::string_view text, std::uint32_t hypotheses) {
  auto parseOne = [&](std::string_view tok) -> Result<std::uint32_t> {
    std::uint32_t h = 0;
    if (tok == "primary") {
      h = 0;
    } else if (tok == "secondary") {
      h = 1;
    } else if (tok == "tertiary") {
      h = 2;
    } else if (!tok.empty() && std::all_of(tok.begin(), tok.end(), [](char c) { return c >= '0' && c <= '9'; }) &&
               tok.size() < 4) {
      h = static_cast<std::uint32_t>(std::stoul(std::string(tok)));
    } else {
      return makeError(ErrorKind::Invalid, "unknown panel '" + std::string(tok) +
                                               "': use primary, secondary, tertiary, a hypothesis number, "
                                               "overlay, or numbers joined by + for one panel");
    }
    if (h >= hypotheses) {
      return makeError(ErrorKind::Invalid, "panel '" + std::string(tok) + "' names hypothesis " + std::to_string(h) +
                                               " but the trace has " + std::to_string(hypotheses));
    }
    return h;
  };
  std::vector<ScenePanelSpec> out;
  if (text == "overlay") {
    ScenePanelSpec p;
    for (std::uint32_t h = 0; h < hypotheses; ++h) p.hypotheses.push_back(h);
    p.title = "all hypotheses overlaid";
    out.push_back(p);
    return out;
  }
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string_view panel = text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    ScenePanelSpec spec;
    std::size_t s2 = 0;
    while (s2 <= panel.size()) {
      const std::size_t plus = panel.find('+', s2);
      auto h = parseOne(panel.substr(s2, plus == std::string_view::npos ? std::string_view::npos : plus - s2));
      if (!h) return h.error();
      spec.hypotheses.push_back(*h);
      if (plus == std::string_view::npos) break;
      s2 = plus + 1;
    }
    out.push_back(spec);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

std::pair<int, int> suggestedImageSize(const Scene& scene, int panelWidthPx, int maxSide) {
  const int n = std::max<int>(1, static_cast<int>(scene.panels.size()));
  const int columns = scene.layout.columns > 0 ? std::min(scene.layout.columns, n) : n;
  const int rows = (n + columns - 1) / columns;
  double aspect = 0.0;  // the tallest panel's height / width
  for (const Panel& p : scene.panels) {
    const auto b = p.region ? p.region : worldBounds(p);
    if (b && b->maxX > b->minX) aspect = std::max(aspect, (b->maxY - b->minY) / (b->maxX - b->minX));
  }
  if (aspect <= 0.0) aspect = 1.0;
  const bool titled = std::any_of(scene.panels.begin(), scene.panels.end(), [](const Panel& p) { return !p.title.empty(); });
  const int margin = scene.layout.marginPx;
  int panelW = panelWidthPx;
  if (panelW * columns > maxSide) panelW = maxSide / columns;
  int panelH = static_cast<int>(std::lround((panelW - 2 * margin) * aspect)) + 2 * margin + (titled ? scene.layout.titlePx : 0);
  if (panelH * rows > maxSide) {
    const double shrink = static_cast<double>(maxSide) / (panelH * rows);
    panelW = static_cast<int>(panelW * shrink);
    panelH = static_cast<int>(panelH * shrink);
  }
  return {std::max(1, panelW * columns), std::max(1, panelH * rows)};
}

std::vector<Point2> solutionPolyline(const TraceState& s, const SceneSource& source, double sampleSpacing) {
  const Geometry geo(source, sampleSpacing);
  const SolutionImproved* sol = s.bestSolution();
  if (!sol || sol->path.empty()) return {};
  const ReplayNode last = s.node(sol->path.back());
  if (!last.candidate) {  // SH, VEH: the lattice path is the primary trajectory
    std::vector<Point2> out;
    for (std::size_t i = 0; i < sol->path.size(); ++i) {
      const LatticeState st = s.node(sol->path[i]).state;
      if (i == 0) {
        out.push_back(geo.position(st));
      } else {
        geo.appendEdge(out, s.node(sol->path[i - 1]).state, st, true);
      }
    }
    return out;
  }
  // A candidate: the primary hypothesis's history from the evaluation that created it.
  const HypothesisState h0 = s.hypothesisAt(0, last.createdAt);
  if (const RerouteFinished* rf = rerouteOf(s, h0); rf && h0.rerouteSucceeded && h0.rerouteFrom != kNoNode) {
    std::vector<Point2> out = pathPolyline(s, geo, h0.rerouteFrom);
    const auto t = trajectoryPoints(rf->trajectory);
    out.insert(out.end(), t.begin(), t.end());
    return out;
  }
  const NodeId goal = h0.goalNode != kNoNode ? h0.goalNode : sol->path.back();
  return pathPolyline(s, geo, goal);
}

Result<Scene> buildScene(const TraceState& s, const SceneSource& source, const TraceViewOptions& o) {
  if (auto v = validateLayerNames(o.layers); !v) return v.error();
  const std::uint32_t hyps = std::max<std::uint32_t>(1, s.hypothesisCount());
  if (source.mapCount() < hyps) {
    return makeError(ErrorKind::Invalid, "the problem has " + std::to_string(source.mapCount()) +
                                             " maps but the trace has " + std::to_string(hyps) + " hypotheses");
  }
  auto want = [&](std::string_view name) {
    return o.layers.empty() || std::find(o.layers.begin(), o.layers.end(), name) != o.layers.end();
  };
  const Palette& pal = o.palette;
  const Geometry geo(source, o.curveSampleSpacing);
  const VehicleParams& vehicle = source.problem().vehicle;

  std::vector<ScenePanelSpec> panels = o.panels;
  if (panels.empty()) {
    const bool multi = isMultiHypothesis(s.mode());
    const std::uint32_t n = multi ? std::min<std::uint32_t>(hyps, 3) : 1;
    for (std::uint32_t h = 0; h < n; ++h) panels.push_back({{h}, ""});
  }
  for (const auto& p : panels) {
    for (std::uint32_t h : p.hypotheses) {
      if (h >= source.mapCount()) return makeError(ErrorKind::Invalid, "panel names hypothesis " + std::to_string(h) + " but there are " + std::to_string(source.mapCount()) + " maps");
    }
    if (p.hypotheses.empty()) return makeError(ErrorKind::Invalid, "a panel must show at least one hypothesis");
  }

  // Layers shared by every panel, built once.
  PolylineLayer expansions;
  expansions.style = {pal.expansions.withAlpha(150), o.expansionWidthPx, std::nullopt};
  PointLayer open, revised, invalid;
  const std::size_t count = s.nodeCount(0);
  if (want("expansions") || want("open") || want("revised") || want("invalid")) {
    std::vector<Point2> curve;
    for (NodeId id = 0; id < count; ++id) {
      const ReplayNode n = s.node(id);
      if (!n.stateKnown) continue;
      switch (n.status) {
        case ReplayStatus::Open:
          open.markers.push_back({geo.position(n.state), 1.2f, pal.open.withAlpha(170), MarkerShape::Square});
          break;
        case ReplayStatus::Removed:
          revised.markers.push_back({geo.position(n.state), 2.2f, pal.revised, MarkerShape::Circle});
          break;
        case ReplayStatus::Invalid:
          invalid.markers.push_back({geo.position(n.state), 4.0f, pal.invalid, MarkerShape::Cross});
          break;
        default: break;
      }
      // The tree: every node reached by an edge (candidates' composite edges are the solution's).
      if (want("expansions") && n.parent != kNoNode && n.parent < count && !n.candidate &&
          n.status != ReplayStatus::Removed && n.status != ReplayStatus::Invalid) {
        curve.clear();
        geo.appendCurve(curve, s.node(n.parent).state, n.primitive, false);
        if (curve.size() >= 2) expansions.addPolyline(curve);
      }
    }
  }
  // The active reroute's own tree.
  PolylineLayer rerouteTree;
  rerouteTree.style = {pal.secondaryReroute.withAlpha(170), o.expansionWidthPx, std::nullopt};
  std::optional<std::uint32_t> rerouteHypothesis;
  if (want("reroute_search") && s.contextStack().size() > 1) {
    const ContextId c = s.activeContext();
    std::vector<Point2> curve;
    for (NodeId id = 0; id < s.nodeCount(c); ++id) {
      const ReplayNode n = s.node(id, c);
      if (n.parent == kNoNode || !n.stateKnown) continue;
      curve.clear();
      geo.appendCurve(curve, s.node(n.parent, c).state, n.primitive, false);
      if (curve.size() >= 2) rerouteTree.addPolyline(curve);
    }
  }
  const std::vector<Point2> solution = want("solution") ? solutionPolyline(s, source, o.curveSampleSpacing) : std::vector<Point2>{};

  // Without a region, show where the search was (every node it reached, start and goal) with a
  // margin, not the whole map: field maps are mostly unknown space beyond the sensor.
  std::optional<Bounds2> searchRegion;
  {
    const Problem& p = source.problem();
    Bounds2 b{p.start.x, p.start.y, p.start.x, p.start.y};
    auto grow = [&](double x, double y) {
      b.minX = std::min(b.minX, x);
      b.minY = std::min(b.minY, y);
      b.maxX = std::max(b.maxX, x);
      b.maxY = std::max(b.maxY, y);
    };
    grow(p.goal.x - p.goal.positionTolerance, p.goal.y - p.goal.positionTolerance);
    grow(p.goal.x + p.goal.positionTolerance, p.goal.y + p.goal.positionTolerance);
    for (ContextId c : s.contextStack()) {
      for (NodeId id = 0; id < s.nodeCount(c); ++id) {
        const ReplayNode n = s.node(id, c);
        if (!n.stateKnown || n.status == ReplayStatus::New) continue;
        const Point2 q = geo.position(n.state);
        grow(q.x, q.y);
      }
    }
    const double pad = std::max(5.0, 0.12 * std::max(b.maxX - b.minX, b.maxY - b.minY));
    searchRegion = Bounds2{b.minX - pad, b.minY - pad, b.maxX + pad, b.maxY + pad};
  }

  Scene scene;
  scene.background = pal.background;
  for (const auto& spec : panels) {
    Panel panel;
    if (!spec.title.empty()) {
      panel.title = spec.title;
    } else if (spec.hypotheses.size() == 1) {
      panel.title = hypothesisTitle(spec.hypotheses[0]);
    } else {
      panel.title = "hypotheses";
      for (std::uint32_t h : spec.hypotheses) panel.title += " " + std::to_string(h);
    }
    panel.region = o.region ? o.region : searchRegion;
    panel.scaleBar = want("scale_bar");
    if (!panel.region) {
      std::optional<Bounds2> b;
      for (std::uint32_t h : spec.hypotheses) {
        const Bounds2 mb = source.map(h)->worldBounds();
        if (!b) {
          b = mb;
        } else {
          b = Bounds2{std::min(b->minX, mb.minX), std::min(b->minY, mb.minY), std::max(b->maxX, mb.maxX),
                      std::max(b->maxY, mb.maxY)};
        }
      }
      panel.region = b;
    }
    if (want("maps")) {
      for (std::size_t i = 0; i < spec.hypotheses.size(); ++i) {
        const std::uint32_t h = spec.hypotheses[i];
        ImageLayer img{source.map(h), i == 0 ? ColorMap::grey() : ColorMap::tinted(pal.hypothesisTint(h)),
                       i == 0 ? o.mapOpacity : o.mapOpacity * 0.6f};
        panel.layers.push_back({"maps", true, img});
      }
    }
    if (want("expansions")) panel.layers.push_back({"expansions", true, expansions});
    if (want("reroute_search") && rerouteTree.polylineCount() > 0) {
      panel.layers.push_back({"reroute_search", true, rerouteTree});
    }
    if (want("open")) panel.layers.push_back({"open", true, open});
    if (want("revised")) panel.layers.push_back({"revised", true, revised});
    if (want("invalid")) panel.layers.push_back({"invalid", true, invalid});

    PointLayer divergence;
    PolylineLayer hypPaths;
    hypPaths.style = {pal.primarySolution, 2.0f, std::nullopt};
    PolylineLayer reroutes;
    reroutes.style = {pal.secondaryReroute, 2.0f, std::nullopt};
    std::set<NodeId> pathsDrawn;
    for (std::uint32_t h : spec.hypotheses) {
      if (h >= s.hypotheses().size()) continue;
      const HypothesisState& hs = s.hypotheses()[h];
      if (!hs.evaluated) continue;
      if (want("hypothesis_paths") && hs.goalNode != kNoNode && hs.goalNode < count && pathsDrawn.insert(hs.goalNode).second) {
        const auto pts = pathPolyline(s, geo, hs.goalNode);
        if (pts.size() >= 2) hypPaths.addPolyline(pts);
      }
      if (want("divergence") && hs.divergenceNode != kNoNode && hs.divergenceNode < count) {
        Marker m{geo.position(s.node(hs.divergenceNode).state), 5.0f, pal.divergence, MarkerShape::Diamond};
        m.outline = {0, 0, 0, 255};
        m.outlineWidthPx = 1.0f;
        divergence.markers.push_back(m);
      }
      if (want("reroutes")) {
        if (const RerouteFinished* rf = rerouteOf(s, hs); rf && rf->trajectory.size() >= 2) {
          reroutes.addPolyline(trajectoryPoints(rf->trajectory));
        }
      }
    }
    if (want("hypothesis_paths")) panel.layers.push_back({"hypothesis_paths", true, hypPaths});
    if (want("reroutes")) panel.layers.push_back({"reroutes", true, reroutes});
    if (want("solution")) {
      PolylineLayer sol;
      sol.style = {pal.solution, 3.0f, std::nullopt};
      if (solution.size() >= 2) sol.addPolyline(solution);
      panel.layers.push_back({"solution", true, std::move(sol)});
    }
    if (want("divergence")) panel.layers.push_back({"divergence", true, divergence});
    if (want("start_goal")) {
      const Problem& p = source.problem();
      PolygonLayer shapes;
      shapes.polygons.push_back(disc(p.goal.x, p.goal.y, p.goal.positionTolerance, pal.goal.withAlpha(60), pal.goal));
      shapes.polygons.push_back(footprint(vehicle, p.start.x, p.start.y, p.start.heading, pal.start.withAlpha(90), pal.start));
      panel.layers.push_back({"start_goal", true, shapes});
      PointLayer pts;
      pts.markers.push_back({{p.start.x, p.start.y}, 3.5f, pal.start, MarkerShape::Circle});
      pts.markers.push_back({{p.goal.x, p.goal.y}, 3.5f, pal.goal, MarkerShape::Circle});
      panel.layers.push_back({"start_goal", true, pts});
    }
    scene.panels.push_back(std::move(panel));
  }

  if (want("legend")) {
    auto add = [&](bool on, Rgba c, std::string label, LegendKind k) {
      if (on) scene.legend.entries.push_back({c, std::move(label), k});
    };
    add(want("expansions"), pal.expansions, "expansions", LegendKind::Line);
    add(want("open") && !open.markers.empty(), pal.open, "open", LegendKind::Marker);
    add(want("revised") && !revised.markers.empty(), pal.revised, "removed by revision", LegendKind::Marker);
    add(want("invalid") && !invalid.markers.empty(), pal.invalid, "invalid", LegendKind::Marker);
    add(want("reroute_search") && rerouteTree.polylineCount() > 0, pal.secondaryReroute, "reroute search", LegendKind::Line);
    const bool anyEval = std::any_of(s.hypotheses().begin(), s.hypotheses().end(), [](const auto& h) { return h.evaluated; });
    add(want("hypothesis_paths") && anyEval, pal.primarySolution, "path to evaluated goal", LegendKind::Line);
    add(want("reroutes") && anyEval, pal.secondaryReroute, "reroute", LegendKind::Line);
    add(want("divergence") && anyEval, pal.divergence, "divergence point", LegendKind::Marker);
    add(want("solution") && solution.size() >= 2, pal.solution, "solution", LegendKind::Line);
    add(want("start_goal"), pal.start, "start", LegendKind::Patch);
    add(want("start_goal"), pal.goal, "goal", LegendKind::Patch);
    scene.legend.corner = LegendCorner::Auto;  // off the goal and the solution's end
  } else {
    scene.legend.visible = false;
  }
  if (scene.panels.size() > 2) scene.layout.columns = static_cast<int>(scene.panels.size());
  return scene;
}

}  // namespace hyposcope
