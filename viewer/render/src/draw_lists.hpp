// CPU side of the renderer: turns scene primitives into flat instance arrays in PIXEL
// coordinates (y down), using the panel's ViewTransform. No GL here; renderer.cpp uploads them.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hyposcope/scene.hpp"

namespace hyposcope::render {

using Rgba8 = std::array<std::uint8_t, 4>;
[[nodiscard]] inline Rgba8 rgba8(Rgba c) { return {c.r, c.g, c.b, c.a}; }

// One thick segment, expanded to a quad on the CPU by expandSegments (square caps of half the
// width, so consecutive segments of a polyline overlap at their joints instead of leaving notches).
struct SegmentInstance {
  float x0, y0, x1, y1;
  float dist0;      // pixel length of the polyline before this segment (dash phase)
  float halfWidth;  // pixels
  Rgba8 color;
};
static_assert(sizeof(SegmentInstance) == 28);

// A corner of an expanded segment quad; four per segment, drawn as two indexed triangles.
struct LineVertex {
  float x, y;
  float dist;  // pixel distance along the polyline, for dashes
  Rgba8 color;
};
static_assert(sizeof(LineVertex) == 16);

// Four vertices per segment, in the order (p0 - n, p0 + n, p1 - n, p1 + n), extended by half the
// width at both ends. The quad of segment k is triangles (4k, 4k+1, 4k+2) and (4k+2, 4k+1, 4k+3).
// Expanding here keeps the line shader trivial and identical on every driver (no geometry
// shader, no instancing). Measured on llvmpipe, instanced quads were no faster: a million
// segments cost about 4 s at 1024x1024 either way, spent in rasterisation, not in vertex work.
void expandSegments(const std::vector<SegmentInstance>& segs, std::vector<LineVertex>& out);

// A marker quad; the fragment shader evaluates the shape's signed distance (antialiased edge).
struct MarkerInstance {
  float x, y, radius, outlineWidth;
  Rgba8 fill;
  Rgba8 outline;
  float shape;  // MarkerShape as a float (0 circle, 1 square, 2 cross, 3 diamond)
};
static_assert(sizeof(MarkerInstance) == 28);

struct TriVertex {
  float x, y;
  Rgba8 color;
};
static_assert(sizeof(TriVertex) == 12);

struct GlyphInstance {
  float x, y;    // top-left of the glyph cell
  float scale;   // integer magnification
  float glyph;   // glyph index in the atlas
  Rgba8 color;
};
static_assert(sizeof(GlyphInstance) == 20);

struct TexVertex {
  float x, y, u, v;
};

void appendPolylines(const PolylineLayer& layer, const ViewTransform& t, std::vector<SegmentInstance>& out);
void appendSegment(std::array<double, 2> a, std::array<double, 2> b, float widthPx, Rgba color,
                   std::vector<SegmentInstance>& out);
void appendMarkers(const PointLayer& layer, const ViewTransform& t, std::vector<MarkerInstance>& out);
void appendMarker(std::array<double, 2> centre, const Marker& m, std::vector<MarkerInstance>& out);
// Fills of the polygons that have one (ear clipping), and their outlines.
void appendPolygonFills(const PolygonLayer& layer, const ViewTransform& t, std::vector<TriVertex>& out);
void appendPolygonOutlines(const PolygonLayer& layer, const ViewTransform& t, std::vector<SegmentInstance>& out);
void appendRect(const PixelRect& r, Rgba color, std::vector<TriVertex>& out);
void appendRectOutline(const PixelRect& r, float widthPx, Rgba color, std::vector<SegmentInstance>& out);
void appendText(const std::string& text, std::array<double, 2> topLeft, float sizePx, Rgba color,
                std::vector<GlyphInstance>& out);
void appendLabels(const TextLayer& layer, const ViewTransform& t, std::vector<GlyphInstance>& out);
// The map's textured quad: two triangles, uv (0, 0) at the image's top-left (map row height-1).
[[nodiscard]] std::array<TexVertex, 6> imageQuad(const CostMap& map, const ViewTransform& t);

}  // namespace hyposcope::render
