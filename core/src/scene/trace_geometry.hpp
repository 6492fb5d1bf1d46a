// Lattice geometry for trace pictures: primitive curves sampled for drawing, back-pointer paths
// as polylines, and the shapes of the start and goal. Internal to the scene code.
#pragma once

#include <optional>
#include <vector>

#include "hyposcope/scene/scene.hpp"
#include "hyposcope/scene/trace_scene.hpp"
#include "hyposcope/trace/replay.hpp"

namespace hyposcope::scene_detail {

// A polyline whose segments know their direction of travel: reverse[i] tells whether the segment
// that ends at points[i] is driven in reverse (reverse[0] is false and means nothing).
struct DirectedPath {
  std::vector<Point2> points;
  std::vector<bool> reverse;
  void append(Point2 p, bool reverseSegment) {
    points.push_back(p);
    reverse.push_back(points.size() > 1 && reverseSegment);
  }
};

// A directed path cut where the direction changes: forward and reverse runs as polylines, and the
// cusps (the points where it changes).
struct DirectedPieces {
  std::vector<std::vector<Point2>> forward;
  std::vector<std::vector<Point2>> reverse;
  std::vector<Point2> cusps;
};
[[nodiscard]] DirectedPieces splitByDirection(const DirectedPath& path);

// How every picture draws reverse driving (trace scenes and comparison figures alike).
inline constexpr Dash kReverseDash{8.0f, 5.0f};
inline constexpr Rgba kCuspColor{0, 0, 0, 255};
[[nodiscard]] inline Marker cuspMarker(Point2 at, const Palette& palette) {
  Marker m{at, 5.0f, kCuspColor, MarkerShape::Cross};
  m.outline = palette.background;
  m.outlineWidthPx = 1.0f;
  return m;
}

class Geometry {
 public:
  Geometry(const SceneSource& source, double sampleSpacing);

  [[nodiscard]] double spacing() const { return spacing_; }
  [[nodiscard]] Point2 position(const LatticeState& s) const { return src_.position(s); }
  // The primitive from a to b: `hint` when it joins them, else any that does.
  [[nodiscard]] std::optional<std::uint16_t> primitiveBetween(const LatticeState& a, const LatticeState& b,
                                                              std::optional<std::uint16_t> hint = std::nullopt) const;
  // Appends the curve of primitive `id` from state a (skipping its first point when `skipFirst`).
  void appendCurve(std::vector<Point2>& out, const LatticeState& a, std::uint16_t id, bool skipFirst) const;
  // The curve from a to b: the joining primitive, or a straight segment when none does.
  void appendEdge(std::vector<Point2>& out, const LatticeState& a, const LatticeState& b, bool skipFirst,
                  std::optional<std::uint16_t> hint = std::nullopt) const;
  // The same with the edge's direction (its primitive's; b's gear when no primitive joins them).
  void appendEdge(DirectedPath& out, const LatticeState& a, const LatticeState& b, bool skipFirst,
                  std::optional<std::uint16_t> hint = std::nullopt) const;

 private:
  const SceneSource& src_;
  double spacing_;
  std::vector<std::vector<Point2>> reduced_;  // per primitive: its samples thinned to ~spacing_
};

// The nodes' lattice path as a polyline (each edge along its primitive).
[[nodiscard]] std::vector<Point2> nodePathPolyline(const TraceState& s, const Geometry& geo,
                                                   const std::vector<NodeId>& path, ContextId c = 0);
[[nodiscard]] DirectedPath nodeDirectedPath(const TraceState& s, const Geometry& geo, const std::vector<NodeId>& path,
                                          ContextId c = 0);
[[nodiscard]] std::vector<Point2> trajectoryPoints(const std::vector<TrajectoryPose>& t);
// A trajectory's samples; a segment is reverse when either end's speed is negative.
void appendTrajectory(DirectedPath& out, const std::vector<TrajectoryPose>& t);
// Hypothesis h's path (replay.hpp, HypothesisPath) as one polyline.
[[nodiscard]] std::vector<Point2> hypothesisPolyline(const TraceState& s, const Geometry& geo, const HypothesisPath& p);
[[nodiscard]] DirectedPath hypothesisDirectedPath(const TraceState& s, const Geometry& geo, const HypothesisPath& p);
// solutionPolyline (trace_scene.hpp) with the direction of each segment.
[[nodiscard]] DirectedPath solutionDirectedPath(const TraceState& s, const SceneSource& source, double sampleSpacing);

[[nodiscard]] Polygon footprint(const VehicleParams& v, double x, double y, double heading, Rgba fill, Rgba stroke);
[[nodiscard]] Polygon disc(double x, double y, double r, std::optional<Rgba> fill, Rgba stroke);

[[nodiscard]] std::string hypothesisTitle(std::uint32_t h);

}  // namespace hyposcope::scene_detail
