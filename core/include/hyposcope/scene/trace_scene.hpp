// From a replayed search state to a Scene (scene.hpp): the one road from a trace step to a
// picture, used by `hyposcope render`, the viewer and the server. GL-free: tests count and bound
// the primitives of every layer.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hyposcope/problem/problem.hpp"
#include "hyposcope/trace/replay.hpp"
#include "hyposcope/base/result.hpp"
#include "hyposcope/scene/scene.hpp"
#include "hyposcope/lattice/search_space.hpp"
#include "hyposcope/trace/trace.hpp"

namespace hyposcope {

// Layer names, in drawing order. `--layers` takes any subset.
inline constexpr std::array<std::string_view, 11> kTraceLayerNames{
    "maps",             // each panel's cost maps (the first grey, any further ones tinted)
    "expansions",       // the main search's tree: every reached node's edge from its parent, as the swept primitive curve
    "reroute_search",   // the tree of the reroute sub-search active at this step
    "open",             // nodes on OPEN
    "revised",          // nodes removed by graph revision
    "invalid",          // nodes marked invalid by graph revision
    "divergence",       // each hypothesis's divergence point
    "hypothesis_paths", // the evaluated goal's path (valid in the primary) in each panel's hypotheses
    "reroutes",         // reroute trajectories from the divergence points
    "solution",         // the best solution so far (its primary trajectory)
    "start_goal",       // start pose with the vehicle footprint, goal region
};
// Also accepted by `--layers`: "scale_bar" and "legend".

// What a picture of a trace needs besides the events: the maps and the lattice geometry.
class SceneSource {
 public:
  [[nodiscard]] static Result<SceneSource> fromProblem(const Problem& problem);
  [[nodiscard]] const Problem& problem() const { return *problem_; }
  [[nodiscard]] const SearchSpace& space() const { return *space_; }
  [[nodiscard]] std::size_t mapCount() const { return maps_.size(); }
  [[nodiscard]] std::shared_ptr<const CostMap> map(std::size_t h) const { return maps_.at(h); }

 private:
  std::shared_ptr<const Problem> problem_;
  std::shared_ptr<const SearchSpace> space_;
  std::vector<std::shared_ptr<const CostMap>> maps_;
};

// The problem a trace was planned on. With `override`, that problem file; otherwise the file the
// trace's metadata names (`plan --trace` records it). Either way every map's content hash must
// equal the one recorded in the trace (the error names the map and both hashes), and the map
// count must cover the trace's hypotheses.
[[nodiscard]] Result<Problem> problemForTrace(const Trace& trace,
                                              const std::optional<std::filesystem::path>& override = std::nullopt);

struct ScenePanelSpec {
  std::vector<std::uint32_t> hypotheses;  // maps shown: the first grey, any further ones tinted over it
  std::string title;                       // empty: "primary hypothesis", "secondary hypothesis", ...
};

struct TraceViewOptions {
  std::vector<std::string> layers;         // empty: every layer, scale bar and legend
  std::vector<ScenePanelSpec> panels;      // empty: one panel per hypothesis (at most 3), SH/VEH: primary only
  Palette palette = Palette::paper();
  float mapOpacity = 1.0f;
  std::optional<Bounds2> region;           // world rectangle; nullopt = where the search went, with a margin
  double curveSampleSpacing = 0.4;         // m between the points drawn along a primitive
  float expansionWidthPx = 0.75f;
};

// Checks layer names (the error lists the known ones).
[[nodiscard]] Result<void> validateLayerNames(const std::vector<std::string>& layers);
// Parses `--panels`: "primary,secondary" (one panel each), "0,1,2", or "overlay" / "0+1+2"
// (one panel with several maps). Errors name the bad token and the hypothesis count.
[[nodiscard]] Result<std::vector<ScenePanelSpec>> parsePanels(std::string_view text, std::uint32_t hypotheses);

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
