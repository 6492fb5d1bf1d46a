// What a picture of a step shows, read from the query (the same text forms as the CLI's
// --panels and --layers, view_spec.hpp): panels, layers, hidden kinds, region, palette, size and fit.
// The canonical key of a view names everything that changes its pixels, for caches and ETags.
#pragma once

#include <optional>
#include <string>

#include "hyposcope/scene/trace_scene.hpp"
#include "http_reply.hpp"
#include "query.hpp"

namespace hyposcope::server {

// The parameter names a view reads (for QueryReader's allowed list).
#define HYPOSCOPE_VIEW_PARAMS "panels", "layers", "hidden", "region", "palette", "size", "width", "fit"

struct ViewRequest {
  std::string panels;            // as given; "" = the mode's default
  std::string palette = "paper";
  TraceViewOptions options;      // layers, hidden, region, palette (panels once resolved)
  std::optional<int> width;      // size=WxH, or width=W with the height following the panels
  std::optional<int> height;
  bool fill = false;             // fit=fill: the maps fill their panels (needs size=WxH)
  [[nodiscard]] std::string sceneKey() const;  // everything but the size
  [[nodiscard]] std::string sizeKey() const;
};

// Reads the view parameters; errors name the parameter. maxSide caps both sides.
[[nodiscard]] ViewRequest readView(QueryReader& q, int maxSide);
// Resolves the panel text against the trace's hypothesis count (400 naming "panels").
[[nodiscard]] Checked<TraceViewOptions> resolveView(const ViewRequest& view, std::uint32_t hypotheses);
// The image size: the one asked for, else width (default 1024) with the height that fits the
// panels (suggestedImageSize), capped at maxSide.
[[nodiscard]] std::pair<int, int> imageSize(const ViewRequest& view, const Scene& scene, int maxSide);

}  // namespace hyposcope::server
