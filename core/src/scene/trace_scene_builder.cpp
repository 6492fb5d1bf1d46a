// TraceSceneBuilder: the scene of a trace step, rebuilt only where the state changed since the
// step built before (trace_scene.hpp explains the scheme).
#include <algorithm>
#include <chrono>
#include <unordered_map>

#include "hyposcope/scene/trace_scene.hpp"
#include "scene/trace_scene_impl.hpp"

namespace hyposcope {

using namespace scene_detail;  // NOLINT(google-build-using-namespace): Block, Geometry, the kinds

namespace {

bool sameView(const TraceViewOptions& a, const TraceViewOptions& b) {
  return a.layers == b.layers && a.panels == b.panels && a.palette.expansions == b.palette.expansions &&
         a.palette.open == b.palette.open && a.palette.revised == b.palette.revised &&
         a.palette.invalid == b.palette.invalid && a.palette.divergence == b.palette.divergence &&
         a.palette.solution == b.palette.solution && a.palette.primarySolution == b.palette.primarySolution &&
         a.palette.secondaryReroute == b.palette.secondaryReroute && a.palette.start == b.palette.start &&
         a.palette.goal == b.palette.goal && a.palette.background == b.palette.background &&
         a.palette.hypothesisTints == b.palette.hypothesisTints && a.mapOpacity == b.mapOpacity &&
         a.curveSampleSpacing == b.curveSampleSpacing && a.expansionWidthPx == b.expansionWidthPx;
}

}  // namespace

namespace scene_detail {

void grow(std::optional<Bounds2>& b, Point2 p) {
  if (!b) {
    b = Bounds2{p.x, p.y, p.x, p.y};
    return;
  }
  b->minX = std::min(b->minX, p.x);
  b->minY = std::min(b->minY, p.y);
  b->maxX = std::max(b->maxX, p.x);
  b->maxY = std::max(b->maxY, p.y);
}

}  // namespace scene_detail

Result<void> TraceSceneBuilder::Impl::start(const TraceState& s, const TraceViewOptions& o) {
  if (auto v = validateLayerNames(o.layers); !v) return v.error();
  const std::uint32_t hyps = std::max<std::uint32_t>(1, s.hypothesisCount());
  if (source->mapCount() < hyps) {
    return makeError(ErrorKind::Invalid, "the problem has " + std::to_string(source->mapCount()) +
                                             " maps but the trace has " + std::to_string(hyps) + " hypotheses");
  }
  std::vector<ScenePanelSpec> resolved = o.panels;
  if (resolved.empty()) {
    const std::uint32_t n = isMultiHypothesis(s.mode()) ? std::min<std::uint32_t>(hyps, 3) : 1;
    for (std::uint32_t h = 0; h < n; ++h) resolved.push_back({{h}, ""});
  }
  for (const auto& p : resolved) {
    if (p.hypotheses.empty()) return makeError(ErrorKind::Invalid, "a panel must show at least one hypothesis");
    for (std::uint32_t h : p.hypotheses) {
      if (h >= source->mapCount()) {
        return makeError(ErrorKind::Invalid, "panel names hypothesis " + std::to_string(h) + " but there are " +
                                                 std::to_string(source->mapCount()) + " maps");
      }
    }
  }
  const bool same = view && sameView(*view, o) && resolved == panels;
  view = o;
  if (same) return {};
  // Another view: forget every cached layer.
  stats.full = true;
  panels = std::move(resolved);
  geo.emplace(*source, o.curveSampleSpacing);
  main.clear();
  reroute.clear();
  rerouteContext.reset();
  step.reset();
  buildStatics();
  return {};
}

void TraceSceneBuilder::Impl::buildStatics() {
  const Palette& pal = view->palette;
  const Problem& p = source->problem();
  statics.assign(panels.size(), {});
  for (std::size_t pi = 0; pi < panels.size(); ++pi) {
    auto& out = statics[pi];
    if (want("maps")) {
      for (std::size_t i = 0; i < panels[pi].hypotheses.size(); ++i) {
        const std::uint32_t h = panels[pi].hypotheses[i];
        ImageLayer img{source->map(h), i == 0 ? ColorMap::grey() : ColorMap::tinted(pal.hypothesisTint(h)),
                       i == 0 ? view->mapOpacity : view->mapOpacity * 0.6f};
        out.push_back({traceLayerPrefix(pi, kMaps) + "/h" + std::to_string(h), true, img, LayerRole::Map});
      }
    }
    if (want("start_goal")) {
      PolygonLayer shapes;
      shapes.polygons.push_back(scene_detail::disc(p.goal.x, p.goal.y, p.goal.positionTolerance,
                                                   pal.goal.withAlpha(60), pal.goal));
      shapes.polygons.push_back(scene_detail::footprint(p.vehicle, p.start.x, p.start.y, p.start.heading,
                                                        pal.start.withAlpha(90), pal.start));
      out.push_back({traceLayerPrefix(pi, kStartGoal) + "/shapes", true, shapes});
      PointLayer pts;
      pts.markers.push_back({{p.start.x, p.start.y}, 3.5f, pal.start, MarkerShape::Circle});
      pts.markers.push_back({{p.goal.x, p.goal.y}, 3.5f, pal.goal, MarkerShape::Circle});
      out.push_back({traceLayerPrefix(pi, kStartGoal) + "/poses", true, pts});
    }
  }
}

void TraceSceneBuilder::Impl::buildBlock(const TraceState& s, ContextId c, std::size_t b, Block& out) const {
  const Palette& pal = view->palette;
  out = Block{};
  out.built = true;
  out.generation = generation;
  out.tree.style = c == 0 ? LineStyle{pal.expansions.withAlpha(150), view->expansionWidthPx, std::nullopt}
                          : LineStyle{pal.secondaryReroute.withAlpha(170), view->expansionWidthPx, std::nullopt};
  const bool tree = want(c == 0 ? "expansions" : "reroute_search");
  out.open.contentId = newContentId();
  out.revised.contentId = newContentId();
  out.invalid.contentId = newContentId();
  const bool marks = c == 0 && (want("open") || want("revised") || want("invalid"));
  const std::size_t count = s.nodeCount(c);
  const std::size_t end = std::min<std::size_t>(count, (b + 1) * kSceneBlockNodes);
  std::vector<Point2> curve;
  for (NodeId id = static_cast<NodeId>(b * kSceneBlockNodes); id < end; ++id) {
    const ReplayNode n = s.node(id, c);
    if (!n.stateKnown) continue;
    const Point2 at = geo->position(n.state);
    if (n.expanded || n.status != ReplayStatus::New) grow(out.reached, at);
    if (marks) {
      switch (n.status) {
        case ReplayStatus::Open: out.open.markers.push_back({at, 1.2f, pal.open.withAlpha(170), MarkerShape::Square}); break;
        case ReplayStatus::Removed: out.revised.markers.push_back({at, 2.2f, pal.revised, MarkerShape::Circle}); break;
        case ReplayStatus::Invalid: out.invalid.markers.push_back({at, 4.0f, pal.invalid, MarkerShape::Cross}); break;
        default: break;
      }
    }
    // The tree: every node reached by an edge (candidates' composite edges are the solution's).
    const bool drawn = c == 0 ? n.status != ReplayStatus::Removed && n.status != ReplayStatus::Invalid && !n.candidate
                              : true;
    if (tree && drawn && n.parent != kNoNode && n.parent < count) {
      curve.clear();
      geo->appendCurve(curve, s.node(n.parent, c).state, n.primitive, false);
      if (curve.size() >= 2) out.tree.addPolyline(curve);
    }
  }
}

// Rebuilds the blocks of context c that changed since the last step (all of them with `all`);
// returns how many were built.
std::size_t TraceSceneBuilder::Impl::refreshBlocks(const TraceState& s, ContextId c, std::vector<Block>& blocks,
                                                    bool all) {
  const std::size_t count = s.nodeCount(c);
  const std::size_t n = (count + kSceneBlockNodes - 1) / kSceneBlockNodes;
  std::vector<char> dirty(n, all ? 1 : 0);
  if (!all) {
    std::vector<NodeId> changed;
    s.nodesChangedBetween(*step, c, changed);
    for (NodeId id : changed) {
      if (id < count) {
        dirty[id / kSceneBlockNodes] = 1;
      } else if (n > 0) {
        dirty[n - 1] = 1;  // stepping back past a node's creation: the last block loses it
      }
    }
  }
  blocks.resize(n);
  std::size_t built = 0;
  for (std::size_t b = 0; b < n; ++b) {
    if (!dirty[b] && blocks[b].built) continue;
    buildBlock(s, c, b, blocks[b]);
    ++built;
  }
  return built;
}

// Without a region: where the search went (every node it reached, start and goal) with a margin,
// not the whole map: field maps are mostly unknown space beyond the sensor.
std::optional<Bounds2> TraceSceneBuilder::Impl::searchRegion(const TraceState& s) const {
  (void)s;
  const Problem& p = source->problem();
  std::optional<Bounds2> b;
  grow(b, {p.start.x, p.start.y});
  grow(b, {p.goal.x - p.goal.positionTolerance, p.goal.y - p.goal.positionTolerance});
  grow(b, {p.goal.x + p.goal.positionTolerance, p.goal.y + p.goal.positionTolerance});
  for (const auto* blocks : {&main, &reroute}) {
    for (const Block& k : *blocks) {
      if (!k.reached) continue;
      grow(b, {k.reached->minX, k.reached->minY});
      grow(b, {k.reached->maxX, k.reached->maxY});
    }
  }
  const double pad = std::max(5.0, 0.12 * std::max(b->maxX - b->minX, b->maxY - b->minY));
  return Bounds2{b->minX - pad, b->minY - pad, b->maxX + pad, b->maxY + pad};
}

TraceSceneBuilder::TraceSceneBuilder(std::shared_ptr<const SceneSource> source) : impl_(std::make_unique<Impl>()) {
  impl_->source = std::move(source);
}
TraceSceneBuilder::TraceSceneBuilder(TraceSceneBuilder&&) noexcept = default;
TraceSceneBuilder& TraceSceneBuilder::operator=(TraceSceneBuilder&&) noexcept = default;
TraceSceneBuilder::~TraceSceneBuilder() = default;

const SceneUpdateStats& TraceSceneBuilder::stats() const { return impl_->stats; }

void TraceSceneBuilder::reset() { impl_->view.reset(); }

Result<const Scene*> TraceSceneBuilder::update(const TraceState& s, const TraceViewOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  Impl& m = *impl_;
  m.stats = SceneUpdateStats{};
  ++m.generation;
  if (auto r = m.start(s, o); !r) return r.error();
  // Derived statuses follow the ARA* iteration: another iteration redraws every node.
  const bool all = !m.step || m.iteration != s.iteration();
  m.stats.full = m.stats.full || all;
  m.stats.blocksBuilt = m.refreshBlocks(s, 0, m.main, all);
  const std::optional<ContextId> active =
      s.contextStack().size() > 1 ? std::optional<ContextId>(s.activeContext()) : std::nullopt;
  if (active != m.rerouteContext) {
    m.reroute.clear();
    m.rerouteContext = active;
  }
  if (active) {
    m.stats.blocksBuilt += m.refreshBlocks(s, *active, m.reroute, all || m.reroute.empty());
  }
  m.stats.blocks = m.main.size() + m.reroute.size();
  m.step = s.step();
  m.iteration = s.iteration();
  m.assemble(s);
  m.stats.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return &m.scene;
}

}  // namespace hyposcope
