// Lattice geometry for trace pictures: primitive curves sampled for drawing, back-pointer paths
// as polylines, and the shapes of the start and goal. Internal to the scene code.
#pragma once

#include <optional>
#include <vector>

#include "hyposcope/scene/scene.hpp"
#include "hyposcope/scene/trace_scene.hpp"
#include "hyposcope/trace/replay.hpp"

namespace hyposcope::scene_detail {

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

 private:
  const SceneSource& src_;
  double spacing_;
  std::vector<std::vector<Point2>> reduced_;  // per primitive: its samples thinned to ~spacing_
};

// The nodes' lattice path as a polyline (each edge along its primitive).
[[nodiscard]] std::vector<Point2> nodePathPolyline(const TraceState& s, const Geometry& geo,
                                                   const std::vector<NodeId>& path, ContextId c = 0);
[[nodiscard]] std::vector<Point2> trajectoryPoints(const std::vector<TrajectoryPose>& t);
// Hypothesis h's path (replay.hpp, HypothesisPath) as one polyline.
[[nodiscard]] std::vector<Point2> hypothesisPolyline(const TraceState& s, const Geometry& geo, const HypothesisPath& p);

[[nodiscard]] Polygon footprint(const VehicleParams& v, double x, double y, double heading, Rgba fill, Rgba stroke);
[[nodiscard]] Polygon disc(double x, double y, double r, std::optional<Rgba> fill, Rgba stroke);

[[nodiscard]] std::string hypothesisTitle(std::uint32_t h);

}  // namespace hyposcope::scene_detail
