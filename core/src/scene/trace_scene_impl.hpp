// The incremental trace scene builder's state, shared by its two source files
// (trace_scene_builder.cpp: caches and blocks; trace_scene_layers.cpp: the scene's layers).
#pragma once

#include <optional>
#include <vector>

#include "hyposcope/scene/trace_scene.hpp"
#include "scene/trace_geometry.hpp"

namespace hyposcope {
namespace scene_detail {

enum Kind : std::size_t {
  kMaps, kExpansions, kRerouteSearch, kOpen, kRevised, kInvalid, kHypothesisPaths, kReroutes, kSolution,
  kDivergence, kStartGoal,
};
static_assert(kTraceLayerKinds[kStartGoal].name == "start_goal" && kTraceLayerKinds[kOpen].name == "open");

// The drawn content of kSceneBlockNodes consecutive nodes of one context.
struct Block {
  PolylineLayer tree;
  PointLayer open, revised, invalid;
  std::optional<Bounds2> reached;  // nodes the search reached (expanded or on a list)
  bool built = false;
  std::uint64_t generation = 0;    // the update that built it
};

// Extends b to hold p.
void grow(std::optional<Bounds2>& b, Point2 p);

}  // namespace scene_detail

struct TraceSceneBuilder::Impl {
  std::shared_ptr<const SceneSource> source;
  std::optional<scene_detail::Geometry> geo;
  std::optional<TraceViewOptions> view;  // what the cache below was built for
  std::vector<ScenePanelSpec> panels;    // resolved
  std::optional<std::uint64_t> step;
  std::uint32_t iteration = 0;
  std::vector<scene_detail::Block> main;
  std::optional<ContextId> rerouteContext;
  std::vector<scene_detail::Block> reroute;
  std::vector<std::vector<Layer>> statics;  // per panel: maps and start/goal
  Scene scene;
  SceneUpdateStats stats;
  std::uint64_t generation = 0;  // update() calls so far

  [[nodiscard]] bool want(std::string_view name) const {
    return view->layers.empty() || std::find(view->layers.begin(), view->layers.end(), name) != view->layers.end();
  }
  Result<void> start(const TraceState& s, const TraceViewOptions& o);
  void buildStatics();
  void buildBlock(const TraceState& s, ContextId c, std::size_t b, scene_detail::Block& out) const;
  std::size_t refreshBlocks(const TraceState& s, ContextId c, std::vector<scene_detail::Block>& blocks, bool all);
  std::optional<Bounds2> searchRegion(const TraceState& s) const;
  void assemble(const TraceState& s);
  void legend(const TraceState& s, bool anySolution, bool anyReroute);
};


}  // namespace hyposcope
