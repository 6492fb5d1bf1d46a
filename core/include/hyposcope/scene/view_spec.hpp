// What a picture of a trace shows: its panels (which hypotheses' maps, side by side or overlaid)
// and its layers, as data and in the one text form that the CLI flags (`--panels`, `--layers`),
// the server's query parameters and the web page's URL share.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hyposcope/base/result.hpp"
#include "hyposcope/scene/scene.hpp"

namespace hyposcope {

// A kind of layer of a trace scene, in drawing order. Its layers' paths are
// "panel<i>/<group>/<name>[/<part>]", the group left out when it is the name itself:
// "panel0/maps/h1", "panel0/search/expansions/b3", "panel1/hypotheses/reroutes".
struct TraceLayerKind {
  std::string_view name;   // the `--layers` word
  std::string_view group;  // the path segment above it
  LayerRole role;
  std::string_view description;
};
inline constexpr std::array<TraceLayerKind, 11> kTraceLayerKinds{{
    {"maps", "maps", LayerRole::Map, "each panel's cost maps (the first grey, any further ones tinted)"},
    {"expansions", "search", LayerRole::Tree, "the main search's tree: every reached node's edge from its parent"},
    {"reroute_search", "search", LayerRole::Tree, "the tree of the reroute sub-search active at this step"},
    {"open", "search", LayerRole::Nodes, "nodes on OPEN"},
    {"revised", "search", LayerRole::Nodes, "nodes removed by graph revision"},
    {"invalid", "search", LayerRole::Nodes, "nodes marked invalid by graph revision"},
    {"hypothesis_paths", "hypotheses", LayerRole::Content, "the evaluated goal's path in each panel's hypotheses"},
    {"reroutes", "hypotheses", LayerRole::Content, "reroute trajectories from the divergence points"},
    {"solution", "result", LayerRole::Content, "the best solution so far (its primary trajectory)"},
    {"divergence", "hypotheses", LayerRole::Content, "each hypothesis's divergence point"},
    {"start_goal", "task", LayerRole::Content, "start pose with the vehicle footprint, goal region"},
}};
// Scene parts that `--layers` also names.
inline constexpr std::array<std::string_view, 2> kSceneExtras{"scale_bar", "legend"};

// Index of the kind named `name` in kTraceLayerKinds.
[[nodiscard]] std::optional<std::size_t> traceLayerKindIndex(std::string_view name);
// "panel<p>/<group>/<kind>" (the prefix every layer of that kind in that panel has).
[[nodiscard]] std::string traceLayerPrefix(std::size_t panel, std::size_t kind);
// The kind of a trace scene layer, read from its path; nullopt for a layer of another scene.
[[nodiscard]] std::optional<std::size_t> traceLayerKindOf(const Layer& layer);
// The layers of one kind in a panel (a kind may be split into parts: blocks of nodes, maps).
[[nodiscard]] std::vector<const Layer*> traceLayersOfKind(const Panel& panel, std::string_view kind);

struct ScenePanelSpec {
  std::vector<std::uint32_t> hypotheses;  // maps shown: the first grey, any further ones tinted over it
  std::string title;                       // empty: "primary hypothesis", "secondary hypothesis", ...
  bool operator==(const ScenePanelSpec&) const = default;
};

// Checks layer names (the error lists the known ones).
[[nodiscard]] Result<void> validateLayerNames(const std::vector<std::string>& layers);
// Parses a panel spec: "primary,secondary" (one panel each), "0,1,2", or "overlay" / "0+1+2"
// (one panel with several maps). Errors name the bad token and the hypothesis count.
[[nodiscard]] Result<std::vector<ScenePanelSpec>> parsePanels(std::string_view text, std::uint32_t hypotheses);
// The text form parsePanels reads back ("0,1" or "0+1+2").
[[nodiscard]] std::string formatPanels(const std::vector<ScenePanelSpec>& panels);

}  // namespace hyposcope
