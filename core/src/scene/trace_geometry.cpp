#include "scene/trace_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "hyposcope/lattice/control_set.hpp"

namespace hyposcope::scene_detail {

Geometry::Geometry(const SceneSource& src, double spacing) : src_(src), spacing_(std::max(0.05, spacing)) {
  const ControlSet& cs = src.space().controlSet();
  reduced_.resize(cs.size());
  for (std::size_t id = 0; id < cs.size(); ++id) {
    const auto& samples = cs.at(static_cast<std::uint16_t>(id)).samples;
    auto& out = reduced_[id];
    double last = -1e9;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (i == 0 || i + 1 == samples.size() || samples[i].s - last >= spacing_) {
        out.push_back({samples[i].x, samples[i].y});
        last = samples[i].s;
      }
    }
  }
}

std::optional<std::uint16_t> Geometry::primitiveBetween(const LatticeState& a, const LatticeState& b,
                                                        std::optional<std::uint16_t> hint) const {
  const ControlSet& cs = src_.space().controlSet();
  auto joins = [&](const Primitive& p) {
    return p.startHeading == a.heading && p.dx == b.x - a.x && p.dy == b.y - a.y && p.endHeading == b.heading;
  };
  if (hint && *hint < cs.size() && joins(cs.at(*hint))) return hint;
  for (std::uint16_t id : cs.idsFrom(a.heading)) {
    if (joins(cs.at(id))) return id;
  }
  return std::nullopt;
}

void Geometry::appendCurve(std::vector<Point2>& out, const LatticeState& a, std::uint16_t id, bool skipFirst) const {
  if (id >= reduced_.size()) return;
  const Point2 o = position(a);
  const auto& pts = reduced_[id];
  for (std::size_t i = skipFirst ? 1 : 0; i < pts.size(); ++i) out.push_back({o.x + pts[i].x, o.y + pts[i].y});
}

void Geometry::appendEdge(std::vector<Point2>& out, const LatticeState& a, const LatticeState& b, bool skipFirst,
                          std::optional<std::uint16_t> hint) const {
  if (auto id = primitiveBetween(a, b, hint)) {
    appendCurve(out, a, *id, skipFirst);
  } else {
    if (!skipFirst) out.push_back(position(a));
    out.push_back(position(b));
  }
}

void Geometry::appendEdge(DirectedPath& out, const LatticeState& a, const LatticeState& b, bool skipFirst,
                          std::optional<std::uint16_t> hint) const {
  std::vector<Point2> pts;
  const auto id = primitiveBetween(a, b, hint);
  appendEdge(pts, a, b, skipFirst, id);
  const bool reverse = id ? src_.space().controlSet().at(*id).reverse : src_.space().reversing(b);
  for (const Point2& p : pts) out.append(p, reverse);
}

DirectedPath nodeDirectedPath(const TraceState& s, const Geometry& geo, const std::vector<NodeId>& path, ContextId c) {
  DirectedPath out;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const ReplayNode node = s.node(path[i], c);
    if (i == 0) {
      out.append(geo.position(node.state), false);
      continue;
    }
    geo.appendEdge(out, s.node(path[i - 1], c).state, node.state, true, node.primitive);
  }
  return out;
}

std::vector<Point2> nodePathPolyline(const TraceState& s, const Geometry& geo, const std::vector<NodeId>& path,
                                     ContextId c) {
  return nodeDirectedPath(s, geo, path, c).points;
}

std::vector<Point2> trajectoryPoints(const std::vector<TrajectoryPose>& t) {
  std::vector<Point2> out;
  out.reserve(t.size());
  for (const auto& p : t) out.push_back({p.x, p.y});
  return out;
}

void appendTrajectory(DirectedPath& out, const std::vector<TrajectoryPose>& t) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    out.append({t[i].x, t[i].y}, t[i].speed < 0.0f || (i > 0 && t[i - 1].speed < 0.0f));
  }
}

DirectedPath hypothesisDirectedPath(const TraceState& s, const Geometry& geo, const HypothesisPath& p) {
  DirectedPath out = nodeDirectedPath(s, geo, p.prefix);
  appendTrajectory(out, p.reroute);
  return out;
}

std::vector<Point2> hypothesisPolyline(const TraceState& s, const Geometry& geo, const HypothesisPath& p) {
  return hypothesisDirectedPath(s, geo, p).points;
}

DirectedPieces splitByDirection(const DirectedPath& path) {
  DirectedPieces out;
  const std::size_t n = path.points.size();
  std::size_t runStart = 0;  // first point of the current run
  for (std::size_t i = 1; i < n; ++i) {
    const bool last = i + 1 == n;
    if (!last && path.reverse[i + 1] == path.reverse[i]) continue;
    auto& runs = path.reverse[i] ? out.reverse : out.forward;
    runs.emplace_back(path.points.begin() + static_cast<std::ptrdiff_t>(runStart),
                      path.points.begin() + static_cast<std::ptrdiff_t>(i) + 1);
    if (!last) out.cusps.push_back(path.points[i]);
    runStart = i;
  }
  return out;
}

Polygon footprint(const VehicleParams& v, double x, double y, double heading, Rgba fill, Rgba stroke) {
  const double c = std::cos(heading), sn = std::sin(heading);
  const double hl = v.length / 2, hw = v.width / 2;
  Polygon p;
  for (auto [dx, dy] : {std::pair{hl, hw}, std::pair{-hl, hw}, std::pair{-hl, -hw}, std::pair{hl, -hw}}) {
    p.points.push_back({x + dx * c - dy * sn, y + dx * sn + dy * c});
  }
  p.fill = fill;
  p.stroke = stroke;
  p.strokeWidthPx = 1.5f;
  return p;
}

Polygon disc(double x, double y, double r, std::optional<Rgba> fill, Rgba stroke) {
  Polygon p;
  for (int i = 0; i < 48; ++i) {
    const double a = 2 * std::numbers::pi * i / 48;
    p.points.push_back({x + r * std::cos(a), y + r * std::sin(a)});
  }
  p.fill = fill;
  p.stroke = stroke;
  p.strokeWidthPx = 1.5f;
  return p;
}

std::string hypothesisTitle(std::uint32_t h) {
  static constexpr const char* kOrdinals[] = {"primary", "secondary", "tertiary"};
  return h < 3 ? std::string(kOrdinals[h]) + " hypothesis (map " + std::to_string(h) + ")"
               : "hypothesis " + std::to_string(h);
}

}  // namespace hyposcope::scene_detail
