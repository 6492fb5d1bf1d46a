// Scene -> standalone SVG. One <g class="panel"> per panel and one <g class="layer"> per visible
// layer inside it (data-layer="<layer name>"), real vector elements in PIXEL coordinates of a
// width x height image (viewBox 0 0 width height), placed with the same layoutPanels() transform
// as the GL renderer. Cost maps are embedded as PNG data URIs.
//
// Element counts per layer (tests rely on them): a polyline layer writes one <path> per polyline,
// a point layer one <path> per marker, a polygon layer one <path> per polygon, an image layer one
// <image>, a text layer one <text> per label. Titles, scale bars and the legend live outside the
// layer groups.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "hyposcope/base/result.hpp"
#include "hyposcope/scene/scene.hpp"

namespace hyposcope {

struct SvgOptions {
  int width = 1024;
  int height = 1024;
  bool embedMaps = true;  // false: image layers are written as an outlined <rect> (small files)
};

// Fails for a size outside 1..kMaxImageSide or when a map cannot be encoded as PNG.
[[nodiscard]] Result<std::string> writeSvg(const Scene& scene, const SvgOptions& options);
[[nodiscard]] Result<void> writeSvgFile(const Scene& scene, const SvgOptions& options,
                                        const std::filesystem::path& file);

// &, <, >, " and ' as entities; control characters other than tab/newline are dropped.
[[nodiscard]] std::string escapeXml(std::string_view text);
[[nodiscard]] std::string base64Encode(std::span<const std::uint8_t> bytes);

}  // namespace hyposcope
