// CPU side of the renderer: turns scene primitives into flat instance arrays in PIXEL
// coordinates (y down), using the panel's ViewTransform, except polyline layers, whose segment
// records stay in world units (see SegmentRecord). No GL here; renderer.cpp uploads them.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hyposcope/scene/scene.hpp"

namespace hyposcope::render {

using Rgba8 = std::array<std::uint8_t, 4>;
[[nodiscard]] inline Rgba8 rgba8(Rgba c) { return {c.r, c.g, c.b, c.a}; }

// One thick segment as the line shaders read it (stored twice, see writePolylineRecords). End
// points and the dash phase are in the units of the draw's transform: metres relative to a layer
// origin for a cached polyline layer (the pixel transform is a uniform, so panning or zooming
// reuses the GPU buffer), pixels for the per-frame overlay. The fragment shader computes each
// pixel's coverage of the segment's rectangle analytically (shaders.cpp): antialiased, no MSAA.
//
// Each end is either a square cap (kCapJoin: the segment goes on for half its width, with an
// antialiased edge) or a mitre joint with the neighbouring segment of its polyline: tan of half
// the turn angle there, counter-clockwise positive in the records' frame. At a joint the two
// segments split the pixels along the bisector of their directions, each pixel going to exactly
// one of them, so an opaque or translucent curve is drawn as one shape: no seams where two
// antialiased ends would each cover a pixel in part, no darker dots where two caps would overlap.
struct SegmentRecord {
  float x0, y0, x1, y1;
  float dist0;      // polyline length before this segment, for the dash phase
  float startJoin;  // kCapJoin, or tan(turn / 2) at the joint with the previous segment
  float endJoin;    // kCapJoin, or tan(turn / 2) at the joint with the next segment
  float halfWidth;  // pixels (per record for the overlay; a constant attribute for cached layers)
  Rgba8 color;
};
static_assert(sizeof(SegmentRecord) == 36);
inline constexpr float kCapJoin = 1000.0f;

// Records of every polyline of a layer, relative to origin, in world units. Polyline ends get
// square caps; a joint inside a polyline is a mitre when it turns by less than ~84 degrees, and
// two square caps at sharper turns (a mitre would spike). Zero-length segments are dropped
// unless a polyline has nothing else (then one capped dot). Colours: the per-polyline colour when
// the layer has them, else style.color (the renderer passes a constant then).
//
// Each record is written twice in a row (out[2k] == out[2k+1]): a wide GL line reads one per
// vertex, without instancing, which llvmpipe draws faster (docs/rendering.md); the quad path
// reads every other record as an instance. out must
// hold 2 * layer.segmentCount() records; returns how many segments were written (at most
// segmentCount()).
std::size_t writePolylineRecords(const PolylineLayer& layer, Point2 origin, SegmentRecord* out);
// The centre of the bounding box of the layer's points: the origin that keeps float offsets small.
[[nodiscard]] Point2 recordOrigin(const PolylineLayer& layer);

// Pixel-space records (overlay, legend, polygon outlines): square caps at both ends.
void appendSegment(std::array<double, 2> a, std::array<double, 2> b, float widthPx, Rgba color,
                   std::vector<SegmentRecord>& out);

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
  float x, y, width, height;  // screen rectangle, whole pixels
  float u, v;                 // atlas texel at its top-left
  Rgba8 color;
};
static_assert(sizeof(GlyphInstance) == 28);

struct TexVertex {
  float x, y, u, v;
};

void appendMarkers(const PointLayer& layer, const ViewTransform& t, std::vector<MarkerInstance>& out);
void appendMarker(std::array<double, 2> centre, const Marker& m, std::vector<MarkerInstance>& out);
// Fills of the polygons that have one (ear clipping), and their outlines.
void appendPolygonFills(const PolygonLayer& layer, const ViewTransform& t, std::vector<TriVertex>& out);
void appendPolygonOutlines(const PolygonLayer& layer, const ViewTransform& t, std::vector<SegmentRecord>& out);
void appendRect(const PixelRect& r, Rgba color, std::vector<TriVertex>& out);
void appendRectOutline(const PixelRect& r, float widthPx, Rgba color, std::vector<SegmentRecord>& out);
// The map's textured quad: two triangles, uv (0, 0) at the image's top-left (map row height-1).
[[nodiscard]] std::array<TexVertex, 6> imageQuad(const CostMap& map, const ViewTransform& t);

}  // namespace hyposcope::render
