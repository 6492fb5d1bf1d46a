// From a replayed search state to a Scene (scene.hpp): the one road from a trace step to a
// picture, used by the CLI, the viewer and the server through the DebugSession. GL-free: tests
// count and bound the primitives of every layer.
//
// TraceSceneBuilder keeps the scene of the step it built last and changes only what differs at
// the step asked for: the maps and the start and goal are built once for a set of options; the
// main search's nodes are drawn in blocks of kSceneBlockNodes consecutive nodes, and a block is
// rebuilt only when one of its nodes changed between the two steps; paths are rebuilt each step
// and keep their content id when their points did not change. A layer that was not rebuilt keeps
// its content id, so the renderer keeps its GPU buffers.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hyposcope/base/result.hpp"
#include "hyposcope/lattice/search_space.hpp"
#include "hyposcope/problem/problem.hpp"
#include "hyposcope/scene/scene.hpp"
#include "hyposcope/scene/view_spec.hpp"
#include "hyposcope/trace/replay.hpp"
#include "hyposcope/trace/trace.hpp"

namespace hyposcope {

// What a picture of a trace needs besides the events: the maps and the lattice geometry.
class SceneSource {
 public:
  [[nodiscard]] static Result<SceneSource> fromProblem(const Problem& problem);
  [[nodiscard]] const Problem& problem() const { return *problem_; }
  [[nodiscard]] const SearchSpace& space() const { return *space_; }
  [[nodiscard]] std::size_t mapCount() const { return maps_.size(); }
  [[nodiscard]] std::shared_ptr<const CostMap> map(std::size_t h) const { return maps_.at(h); }
  // World position of a lattice state's (x, y), and back (continuous lattice coordinates).
  [[nodiscard]] Point2 position(const LatticeState& s) const;
  [[nodiscard]] Point2 toLattice(Point2 world) const;

 private:
  std::shared_ptr<const Problem> problem_;
  std::shared_ptr<const SearchSpace> space_;
  std::vector<std::shared_ptr<const CostMap>> maps_;
};

struct TraceViewOptions {
  std::vector<std::string> layers;         // kinds and extras drawn; empty: every one
  // Kinds drawn but hidden (Layer::visible false, left out of the legend): a front end toggles a
  // kind here without the scene being rebuilt.
  std::vector<std::string> hidden;
  std::vector<ScenePanelSpec> panels;      // empty: one panel per hypothesis (at most 3), SH/VEH: primary only
  Palette palette = Palette::paper();
  float mapOpacity = 1.0f;
  std::optional<Bounds2> region;           // world rectangle; nullopt = where the search went, with a margin
  double curveSampleSpacing = 0.4;         // m between the points drawn along a primitive
  float expansionWidthPx = 0.75f;
};

// Nodes per block of the incremental scene (a power of two).
inline constexpr std::uint32_t kSceneBlockNodes = 2048;

// What the last update() did.
struct SceneUpdateStats {
  bool full = false;             // everything built anew (first call, other options, other panels)
  std::size_t blocks = 0;        // node blocks in the scene (main search and active reroute)
  std::size_t blocksBuilt = 0;   // of those, built by this update
  std::size_t layers = 0;        // layers in the scene
  std::size_t layersBuilt = 0;   // layers whose content this update built (the rest were kept)
  double milliseconds = 0.0;
};

class TraceSceneBuilder {
 public:
  explicit TraceSceneBuilder(std::shared_ptr<const SceneSource> source);
  TraceSceneBuilder(TraceSceneBuilder&&) noexcept;
  TraceSceneBuilder& operator=(TraceSceneBuilder&&) noexcept;
  ~TraceSceneBuilder();

  // The scene of `state`'s step. The reference stays valid until the next update() or reset().
  // Every state passed must come from the same Replay (the builder compares its steps).
  [[nodiscard]] Result<const Scene*> update(const TraceState& state, const TraceViewOptions& options = {});
  [[nodiscard]] const SceneUpdateStats& stats() const;
  // Forgets the last scene: the next update builds everything.
  void reset();

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

// One scene built from nothing (a fresh builder).
[[nodiscard]] Result<Scene> buildScene(const TraceState& state, const SceneSource& source,
                                       const TraceViewOptions& options = {});

// An image size that fits the scene's panels without empty bands: each panel panelWidthPx wide
// (the whole image at most maxSide per side), the height following the panels' regions.
[[nodiscard]] std::pair<int, int> suggestedImageSize(const Scene& scene, int panelWidthPx = 800, int maxSide = 4096);

// The primary trajectory of the best solution at this step, as world points (empty: none yet).
// SH/VEH: the lattice path; multi-hypothesis modes: the evaluated candidate's primary history
// (the path to where the primary was rerouted, then the reroute).
[[nodiscard]] std::vector<Point2> solutionPolyline(const TraceState& state, const SceneSource& source,
                                                   double sampleSpacing = 0.4);

}  // namespace hyposcope
