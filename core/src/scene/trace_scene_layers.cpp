// The trace scene's layers, in drawing order, put together from the builder's caches: a layer
// whose content did not change is moved over from the previous scene, so it keeps its content id.
#include <algorithm>
#include <set>
#include <unordered_map>

#include "scene/trace_scene_impl.hpp"

namespace hyposcope {

using namespace scene_detail;  // NOLINT(google-build-using-namespace): Block, Geometry, the kinds

namespace {

// The previous scene's layers of one panel, found by path.
class OldLayers {
 public:
  explicit OldLayers(std::vector<Layer>& layers) : layers_(layers) {
    for (std::size_t i = 0; i < layers.size(); ++i) index_.emplace(layers[i].path, i);
  }
  // The old layer at `path`, moved out; nullptr when there was none.
  Layer* take(const std::string& path) {
    auto it = index_.find(path);
    return it == index_.end() ? nullptr : &layers_[it->second];
  }

 private:
  std::vector<Layer>& layers_;
  std::unordered_map<std::string, std::size_t> index_;
};

bool sameLine(const PolylineLayer& a, const PolylineLayer& b) {
  if (a.polylineCount() != b.polylineCount() || a.points() != b.points()) return false;
  for (std::size_t i = 0; i < a.polylineCount(); ++i) {
    if (a.polyline(i).size() != b.polyline(i).size()) return false;
  }
  return true;
}

// The solution drawn by direction: forward runs solid, reverse runs dashed, a cross at each cusp.
// Without reverse runs, the one solid line of the whole solution, as before reverse driving.
struct SolutionLayers {
  PolylineLayer line, reverse;
  PointLayer cusps;
};

SolutionLayers solutionLayers(const std::vector<Point2>& solution, const DirectedPieces& pieces, const Palette& pal) {
  SolutionLayers out;
  out.line.style = {pal.solution, 3.0f, std::nullopt};
  if (pieces.reverse.empty()) {
    if (solution.size() >= 2) out.line.addPolyline(solution);
    return out;
  }
  for (const auto& run : pieces.forward) out.line.addPolyline(run);
  out.reverse.style = {pal.solution, 3.0f, kReverseDash};
  for (const auto& run : pieces.reverse) out.reverse.addPolyline(run);
  for (const Point2& c : pieces.cusps) out.cusps.markers.push_back(cuspMarker(c, pal));
  return out;
}

}  // namespace

void TraceSceneBuilder::Impl::assemble(const TraceState& s) {
  const Palette& pal = view->palette;
  auto hidden = [&](std::size_t kind) {
    return std::find(view->hidden.begin(), view->hidden.end(), kTraceLayerKinds[kind].name) != view->hidden.end();
  };
  const DirectedPath directed =
      want("solution") ? solutionDirectedPath(s, *source, view->curveSampleSpacing) : DirectedPath{};
  const std::vector<Point2>& solution = directed.points;
  const DirectedPieces pieces = splitByDirection(directed);
  const std::optional<Bounds2> region = view->region ? view->region : searchRegion(s);
  bool anyEvaluated = false;
  for (const HypothesisState& h : s.hypotheses()) anyEvaluated = anyEvaluated || h.evaluated;

  std::vector<Panel> panelsOut(panels.size());
  for (std::size_t pi = 0; pi < panels.size(); ++pi) {
    std::vector<Layer> oldLayers;
    if (pi < scene.panels.size()) oldLayers = std::move(scene.panels[pi].layers);
    OldLayers old(oldLayers);
    Panel& panel = panelsOut[pi];
    const ScenePanelSpec& spec = panels[pi];
    panel.title = !spec.title.empty() ? spec.title : spec.hypotheses.size() == 1 ? hypothesisTitle(spec.hypotheses[0]) : "hypotheses";
    if (spec.title.empty() && spec.hypotheses.size() > 1) {
      for (std::uint32_t h : spec.hypotheses) panel.title += " " + std::to_string(h);
    }
    panel.region = region;
    panel.scaleBar = want("scale_bar");
    auto& out = panel.layers;
    auto push = [&](std::size_t kind, std::string path, LayerContent content) {
      ++stats.layersBuilt;
      out.push_back({std::move(path), !hidden(kind), std::move(content), kTraceLayerKinds[kind].role});
    };
    // A block's layer: the previous scene's when the block was not rebuilt.
    auto pushBlock = [&](std::size_t kind, std::string path, const Block& b, const auto& content) {
      if (b.generation != generation) {
        if (Layer* l = old.take(path)) {
          l->visible = !hidden(kind);
          out.push_back(std::move(*l));
          return;
        }
      }
      push(kind, std::move(path), content);
    };
    // A per-step line: the previous scene's when its points are the same.
    auto pushLine = [&](std::size_t kind, std::string path, PolylineLayer line) {
      if (Layer* l = old.take(path)) {
        const auto* prev = std::get_if<PolylineLayer>(&l->content);
        if (prev && sameLine(*prev, line)) {
          l->visible = !hidden(kind);
          out.push_back(std::move(*l));
          return;
        }
      }
      push(kind, std::move(path), std::move(line));
    };

    for (const Layer& l : statics[pi]) {
      if (traceLayerKindOf(l) == kMaps) out.push_back(l), out.back().visible = !hidden(kMaps);
    }
    const std::string sub = rerouteContext ? "/c" + std::to_string(*rerouteContext) : std::string();
    for (std::size_t b = 0; b < main.size() && want("expansions"); ++b) {
      if (main[b].tree.polylineCount() > 0) {
        pushBlock(kExpansions, traceLayerPrefix(pi, kExpansions) + "/b" + std::to_string(b), main[b], main[b].tree);
      }
    }
    for (std::size_t b = 0; b < reroute.size() && want("reroute_search"); ++b) {
      if (reroute[b].tree.polylineCount() > 0) {
        pushBlock(kRerouteSearch, traceLayerPrefix(pi, kRerouteSearch) + sub + "/b" + std::to_string(b), reroute[b],
                  reroute[b].tree);
      }
    }
    for (std::size_t kind : {kOpen, kRevised, kInvalid}) {
      if (!want(kTraceLayerKinds[kind].name)) continue;
      for (std::size_t b = 0; b < main.size(); ++b) {
        const PointLayer& pts = kind == kOpen ? main[b].open : kind == kRevised ? main[b].revised : main[b].invalid;
        if (!pts.markers.empty()) pushBlock(kind, traceLayerPrefix(pi, kind) + "/b" + std::to_string(b), main[b], pts);
      }
    }

    PointLayer divergence;
    PolylineLayer hypPaths;
    hypPaths.style = {pal.primarySolution, 2.0f, std::nullopt};
    PolylineLayer reroutes;
    reroutes.style = {pal.secondaryReroute, 2.0f, std::nullopt};
    std::set<NodeId> pathsDrawn;
    const std::size_t count = s.nodeCount(0);
    for (std::uint32_t h : spec.hypotheses) {
      if (h >= s.hypotheses().size()) continue;
      const HypothesisState& hs = s.hypotheses()[h];
      if (!hs.evaluated) continue;
      if (want("hypothesis_paths") && hs.goalNode != kNoNode && hs.goalNode < count && pathsDrawn.insert(hs.goalNode).second) {
        const auto pts = nodePathPolyline(s, *geo, s.pathTo(hs.goalNode));
        if (pts.size() >= 2) hypPaths.addPolyline(pts);
      }
      if (want("divergence") && hs.divergenceNode != kNoNode && hs.divergenceNode < count) {
        Marker m{geo->position(s.node(hs.divergenceNode).state), 5.0f, pal.divergence, MarkerShape::Diamond};
        m.outline = {0, 0, 0, 255};
        m.outlineWidthPx = 1.0f;
        divergence.markers.push_back(m);
      }
      if (want("reroutes")) {
        if (const auto path = s.hypothesisPath(hs); path && path->reroute.size() >= 2) {
          reroutes.addPolyline(trajectoryPoints(path->reroute));
        }
      }
    }
    if (want("hypothesis_paths")) pushLine(kHypothesisPaths, traceLayerPrefix(pi, kHypothesisPaths), std::move(hypPaths));
    if (want("reroutes")) pushLine(kReroutes, traceLayerPrefix(pi, kReroutes), std::move(reroutes));
    if (want("solution")) {
      SolutionLayers sol = solutionLayers(solution, pieces, pal);
      pushLine(kSolution, traceLayerPrefix(pi, kSolution), std::move(sol.line));
      if (!pieces.reverse.empty()) {
        pushLine(kSolution, traceLayerPrefix(pi, kSolution) + "/reverse", std::move(sol.reverse));
        push(kSolution, traceLayerPrefix(pi, kSolution) + "/cusps", std::move(sol.cusps));
      }
    }
    if (want("divergence")) push(kDivergence, traceLayerPrefix(pi, kDivergence), std::move(divergence));
    for (const Layer& l : statics[pi]) {
      if (traceLayerKindOf(l) == kStartGoal) out.push_back(l), out.back().visible = !hidden(kStartGoal);
    }
  }
  scene.panels = std::move(panelsOut);
  scene.background = pal.background;
  scene.layout = LayoutOptions{};
  if (scene.panels.size() > 2) scene.layout.columns = static_cast<int>(scene.panels.size());
  std::size_t layers = 0;
  for (const Panel& p : scene.panels) layers += p.layers.size();
  stats.layers = layers;
  legend(s, solution.size() >= 2, anyEvaluated);
  if (!pieces.reverse.empty() && scene.legend.visible &&
      std::find(view->hidden.begin(), view->hidden.end(), kTraceLayerKinds[kSolution].name) == view->hidden.end()) {
    scene.legend.entries.push_back({pal.solution, "solution, reversing (dashed)", LegendKind::Line});
    if (!pieces.cusps.empty()) scene.legend.entries.push_back({kCuspColor, "cusp (change of direction)", LegendKind::Marker});
  }
}

void TraceSceneBuilder::Impl::legend(const TraceState& s, bool anySolution, bool anyEvaluated) {
  (void)s;
  scene.legend = Legend{};
  if (!want("legend")) {
    scene.legend.visible = false;
    return;
  }
  const Palette& pal = view->palette;
  auto shown = [&](std::size_t kind) {
    const auto name = kTraceLayerKinds[kind].name;
    return want(name) && std::find(view->hidden.begin(), view->hidden.end(), name) == view->hidden.end();
  };
  auto any = [&](auto member) {
    return std::any_of(main.begin(), main.end(), [&](const Block& b) { return !(b.*member).markers.empty(); });
  };
  const bool rerouteTree = std::any_of(reroute.begin(), reroute.end(), [](const Block& b) { return b.tree.polylineCount() > 0; });
  auto add = [&](bool on, Rgba c, std::string label, LegendKind k) {
    if (on) scene.legend.entries.push_back({c, std::move(label), k});
  };
  add(shown(kExpansions), pal.expansions, "expansions", LegendKind::Line);
  add(shown(kOpen) && any(&Block::open), pal.open, "open", LegendKind::Marker);
  add(shown(kRevised) && any(&Block::revised), pal.revised, "removed by revision", LegendKind::Marker);
  add(shown(kInvalid) && any(&Block::invalid), pal.invalid, "invalid", LegendKind::Marker);
  add(shown(kRerouteSearch) && rerouteTree, pal.secondaryReroute, "reroute search", LegendKind::Line);
  add(shown(kHypothesisPaths) && anyEvaluated, pal.primarySolution, "path to evaluated goal", LegendKind::Line);
  add(shown(kReroutes) && anyEvaluated, pal.secondaryReroute, "reroute", LegendKind::Line);
  add(shown(kDivergence) && anyEvaluated, pal.divergence, "divergence point", LegendKind::Marker);
  add(shown(kSolution) && anySolution, pal.solution, "solution", LegendKind::Line);
  add(shown(kStartGoal), pal.start, "start", LegendKind::Patch);
  add(shown(kStartGoal), pal.goal, "goal", LegendKind::Patch);
  scene.legend.corner = LegendCorner::Auto;  // off the goal and the solution's end
}

}  // namespace hyposcope
