// GL-free geometry the renderer needs on the CPU, exposed so tests can check it without a context.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace hyposcope::render {

using Vec2f = std::array<float, 2>;

// Ear-clipping triangulation of a simple polygon (either winding, not closed explicitly).
// Returns index triples into points; a polygon with fewer than 3 points, or collinear points
// only, gives no triangles. O(n^2), which is fine for footprints and obstacle outlines.
[[nodiscard]] std::vector<std::uint32_t> triangulatePolygon(std::span<const Vec2f> points);

// Twice the signed area (positive for counter-clockwise in a y-up frame).
[[nodiscard]] double signedArea2(std::span<const Vec2f> points);

}  // namespace hyposcope::render
