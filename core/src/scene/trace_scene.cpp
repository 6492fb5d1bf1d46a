// SceneSource, the one-shot buildScene, image sizes and the solution's polyline.
#include "hyposcope/scene/trace_scene.hpp"

#include <algorithm>
#include <cmath>

#include "scene/trace_geometry.hpp"

namespace hyposcope {

Result<SceneSource> SceneSource::fromProblem(const Problem& problem) {
  auto space = SearchSpace::build(problem);
  if (!space) return space.error();
  SceneSource s;
  s.problem_ = std::make_shared<const Problem>(problem);
  s.space_ = std::make_shared<const SearchSpace>(std::move(*space));
  for (std::size_t h = 0; h < problem.world.size(); ++h) s.maps_.push_back(std::make_shared<const CostMap>(problem.world.at(h)));
  return s;
}

Point2 SceneSource::position(const LatticeState& s) const {
  const Pose2 p = space_->pose(s);
  return {p.x, p.y};
}

Point2 SceneSource::toLattice(Point2 world) const {
  const double spacing = space_->lattice().spacing;
  return {(world.x - problem_->start.x) / spacing, (world.y - problem_->start.y) / spacing};
}

Result<Scene> buildScene(const TraceState& state, const SceneSource& source, const TraceViewOptions& options) {
  // A builder over a borrowed source: the shared_ptr owns nothing.
  TraceSceneBuilder builder(std::shared_ptr<const SceneSource>(&source, [](const SceneSource*) {}));
  auto scene = builder.update(state, options);
  if (!scene) return scene.error();
  return **scene;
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

namespace scene_detail {

DirectedPath solutionDirectedPath(const TraceState& s, const SceneSource& source, double sampleSpacing) {
  const Geometry geo(source, sampleSpacing);
  const SolutionImproved* sol = s.bestSolution();
  if (!sol || sol->path.empty()) return {};
  const ReplayNode last = s.node(sol->path.back());
  if (!last.candidate) return nodeDirectedPath(s, geo, sol->path);  // SH, VEH: the lattice path
  // A candidate: the primary hypothesis's history from the evaluation that created it.
  const auto path = s.hypothesisPath(s.hypothesisAt(0, last.createdAt));
  if (path && path->rerouted) return hypothesisDirectedPath(s, geo, *path);
  if (path && !path->prefix.empty()) return nodeDirectedPath(s, geo, path->prefix);
  return nodeDirectedPath(s, geo, s.pathTo(sol->path.back()));
}

}  // namespace scene_detail

std::vector<Point2> solutionPolyline(const TraceState& s, const SceneSource& source, double sampleSpacing) {
  return scene_detail::solutionDirectedPath(s, source, sampleSpacing).points;
}
}  // namespace hyposcope
