#include "hyposcope/render/coverage_mask.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

namespace hyposcope::render {

// Wider lines, larger markers and dashes keep the GL path, which draws them exactly.
constexpr float kMaxMaskLineWidthPx = 2.0f;
constexpr float kMaxMaskMarkerRadiusPx = 3.0f;
// Rows per band at least, so a small mask is not split across threads for nothing.
constexpr int kMinBandRows = 64;

std::optional<MaskStyle> maskStyleOf(const Layer& layer) {
  if (!layer.visible) return std::nullopt;
  if (layer.role == LayerRole::Tree) {
    const auto* l = std::get_if<PolylineLayer>(&layer.content);
    if (!l || l->style.dash || l->hasPerPolylineColors() || l->style.widthPx > kMaxMaskLineWidthPx) return std::nullopt;
    return MaskStyle{true, l->style.color, l->style.widthPx, MarkerShape::Square};
  }
  if (layer.role == LayerRole::Nodes) {
    const auto* p = std::get_if<PointLayer>(&layer.content);
    if (!p || p->markers.empty()) return std::nullopt;
    const Marker& m = p->markers.front();
    if ((m.shape != MarkerShape::Square && m.shape != MarkerShape::Circle) || m.radiusPx > kMaxMaskMarkerRadiusPx) {
      return std::nullopt;
    }
    for (const Marker& o : p->markers) {
      if (!(o.color == m.color) || o.shape != m.shape || o.radiusPx != m.radiusPx || o.outlineWidthPx > 0.0f) {
        return std::nullopt;
      }
    }
    return MaskStyle{false, m.color, m.radiusPx, m.shape};
  }
  return std::nullopt;
}

void CoverageMask::begin(int x0, int y0, int x1, int y1) {
  x0_ = x0;
  y0_ = y0;
  w_ = std::max(0, x1 - x0);
  h_ = std::max(0, y1 - y0);
  pts_.clear();
  lines_.clear();
  markers_.clear();
  segments_ = 0;
}

void CoverageMask::add(const Layer& layer, const ViewTransform& t) {
  if (const auto* points = std::get_if<PointLayer>(&layer.content)) {
    for (const Marker& m : points->markers) {
      const auto q = t.toPixel(m.position);
      markers_.push_back({static_cast<float>(q[0] - x0_), static_cast<float>(q[1] - y0_), m.radiusPx,
                          static_cast<float>(m.color.a) / 255.0f, m.shape == MarkerShape::Circle});
    }
    return;
  }
  const auto& lines = std::get<PolylineLayer>(layer.content);
  // As the GL path draws it: at least 1 px wide.
  const float hw = std::max(lines.style.widthPx, 1.0f) / 2.0f;
  const float alpha = static_cast<float>(lines.style.color.a) / 255.0f;
  for (std::size_t i = 0; i < lines.polylineCount(); ++i) {
    const auto pts = lines.polyline(i);
    if (pts.empty()) continue;
    Polyline l{static_cast<std::uint32_t>(pts_.size() / 2), static_cast<std::uint32_t>(pts.size()), hw, alpha,
               1e30f, 1e30f, -1e30f, -1e30f};
    for (const Point2& p : pts) {
      const auto q = t.toPixel(p);
      const float x = static_cast<float>(q[0] - x0_), y = static_cast<float>(q[1] - y0_);
      pts_.push_back(x);
      pts_.push_back(y);
      l.minX = std::min(l.minX, x), l.minY = std::min(l.minY, y), l.maxX = std::max(l.maxX, x), l.maxY = std::max(l.maxY, y);
    }
    segments_ += std::max<std::size_t>(pts.size(), 2) - 1;
    lines_.push_back(l);
  }
}

namespace {

// The fraction of a pixel below x, measured from its centre along a direction with absolute
// components (big, small): the line shader's pixelCdf (shaders.cpp), so a line's ink per unit
// length is the same at every angle and sub-pixel offset.
inline float pixelCdf(float x, float big, float small) {
  const float s = big + small;
  const float t = std::clamp(x + 0.5f * s, 0.0f, s);
  const float v = s - t;
  const float k = 0.5f / (big * small);
  return t < small ? t * t * k : (t > big ? 1.0f - v * v * k : (t - 0.5f * small) / big);
}

}  // namespace

// One polyline's coverage of rows [rowBegin, rowEnd), folded into transmit_. Beside a segment a
// pixel's coverage is the shader's exact strip coverage; past its ends (the polyline's ends, the
// outside of its joints) the distance to the end point gives a box-filtered round cap.
void CoverageMask::rasteriseLine(const Polyline& l, int rowBegin, int rowEnd, std::vector<float>& scratch) {
  const float hw = l.halfWidth;
  const float reach = hw + 0.75f;  // strip coverage is zero beyond hw + (big + small) / 2 <= hw + 0.71
  const float capReach = hw + 0.5f;
  const float capReach2 = capReach * capReach;
  // The pixels whose centres may be covered: i + 0.5 within reach of the box.
  const int bx0 = std::max(0, static_cast<int>(std::floor(l.minX - reach - 0.5f)));
  const int by0 = std::max(rowBegin, static_cast<int>(std::floor(l.minY - reach - 0.5f)));
  const int bx1 = std::min(w_, static_cast<int>(std::ceil(l.maxX + reach + 0.5f)));
  const int by1 = std::min(rowEnd, static_cast<int>(std::ceil(l.maxY + reach + 0.5f)));
  if (bx0 >= bx1 || by0 >= by1) return;
  const int bw = bx1 - bx0;
  scratch.assign(static_cast<std::size_t>(bw) * static_cast<std::size_t>(by1 - by0), 0.0f);
  const float* p = pts_.data() + 2 * static_cast<std::size_t>(l.first);
  const std::uint32_t segs = std::max<std::uint32_t>(l.count, 2) - 1;
  for (std::uint32_t s = 0; s < segs; ++s) {
    const float ax = p[2 * s], ay = p[2 * s + 1];
    const float bx = l.count > 1 ? p[2 * s + 2] : ax, by = l.count > 1 ? p[2 * s + 3] : ay;
    const float dx = bx - ax, dy = by - ay;
    const float len = std::sqrt(dx * dx + dy * dy);
    const float ux = len > 1e-6f ? dx / len : 1.0f, uy = len > 1e-6f ? dy / len : 0.0f;
    const float big = std::max(std::abs(ux), std::abs(uy));
    const float small = std::max(std::min(std::abs(ux), std::abs(uy)), 1e-3f);
    const int sx0 = std::max(bx0, static_cast<int>(std::floor(std::min(ax, bx) - reach - 0.5f)));
    const int sy0 = std::max(by0, static_cast<int>(std::floor(std::min(ay, by) - reach - 0.5f)));
    const int sx1 = std::min(bx1, static_cast<int>(std::ceil(std::max(ax, bx) + reach + 0.5f)));
    const int sy1 = std::min(by1, static_cast<int>(std::ceil(std::max(ay, by) + reach + 0.5f)));
    for (int y = sy0; y < sy1; ++y) {
      const float cy = static_cast<float>(y) + 0.5f - ay;
      float* row = scratch.data() + static_cast<std::size_t>(y - by0) * static_cast<std::size_t>(bw) - bx0;
      for (int x = sx0; x < sx1; ++x) {
        const float cx = static_cast<float>(x) + 0.5f - ax;
        const float along = cx * ux + cy * uy;
        float c = 0.0f;
        if (along >= 0.0f && along <= len) {
          const float side = std::abs(ux * cy - uy * cx);
          if (side >= reach) continue;
          c = pixelCdf(hw - side, big, small) - pixelCdf(-hw - side, big, small);
        } else {
          const float ex = along < 0.0f ? cx : cx - dx, ey = along < 0.0f ? cy : cy - dy;
          const float d2 = ex * ex + ey * ey;
          if (d2 >= capReach2) continue;
          c = std::min(capReach - std::sqrt(d2), 1.0f);
        }
        row[x] = std::max(row[x], c);
      }
    }
  }
  for (int y = by0; y < by1; ++y) {
    const float* row = scratch.data() + static_cast<std::size_t>(y - by0) * static_cast<std::size_t>(bw) - bx0;
    float* out = transmit_ + static_cast<std::size_t>(y) * static_cast<std::size_t>(w_);
    for (int x = bx0; x < bx1; ++x) {
      if (row[x] > 0.0f) out[x] *= 1.0f - l.alpha * row[x];
    }
  }
}

// One marker's coverage of rows [rowBegin, rowEnd): the marker shader's signed distance.
void CoverageMask::rasteriseDot(const Dot& d, int rowBegin, int rowEnd) {
  const float reach = d.radius + 0.5f;
  const int x0 = std::max(0, static_cast<int>(std::floor(d.x - reach - 0.5f)));
  const int y0 = std::max(rowBegin, static_cast<int>(std::floor(d.y - reach - 0.5f)));
  const int x1 = std::min(w_, static_cast<int>(std::ceil(d.x + reach + 0.5f)));
  const int y1 = std::min(rowEnd, static_cast<int>(std::ceil(d.y + reach + 0.5f)));
  for (int y = y0; y < y1; ++y) {
    const float qy = static_cast<float>(y) + 0.5f - d.y;
    float* out = transmit_ + static_cast<std::size_t>(y) * static_cast<std::size_t>(w_);
    for (int x = x0; x < x1; ++x) {
      const float qx = static_cast<float>(x) + 0.5f - d.x;
      float sd = 0.0f;
      if (d.round) {
        sd = std::sqrt(qx * qx + qy * qy) - d.radius;
      } else {
        const float ex = std::abs(qx) - d.radius, ey = std::abs(qy) - d.radius;
        const float ox = std::max(ex, 0.0f), oy = std::max(ey, 0.0f);
        sd = std::sqrt(ox * ox + oy * oy) + std::min(std::max(ex, ey), 0.0f);
      }
      const float c = std::clamp(0.5f - sd, 0.0f, 1.0f);
      if (c > 0.0f) out[x] *= 1.0f - d.alpha * c;
    }
  }
}

void CoverageMask::rasteriseBand(int rowBegin, int rowEnd, std::vector<float>& scratch) {
  for (const Polyline& l : lines_) rasteriseLine(l, rowBegin, rowEnd, scratch);
  for (const Dot& d : markers_) rasteriseDot(d, rowBegin, rowEnd);
}

void CoverageMask::rasterise(std::vector<float>& transmit) {
  transmit.resize(static_cast<std::size_t>(w_) * static_cast<std::size_t>(h_), 1.0f);
  transmit_ = transmit.data();
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int bands = std::clamp(h_ / kMinBandRows, 1, std::min(cores, 8));
  scratch_.resize(static_cast<std::size_t>(bands));
  std::vector<std::thread> workers;
  for (int b = 1; b < bands; ++b) {
    workers.emplace_back(
        [this, b, bands] { rasteriseBand(h_ * b / bands, h_ * (b + 1) / bands, scratch_[static_cast<std::size_t>(b)]); });
  }
  rasteriseBand(0, h_ / bands, scratch_[0]);
  for (auto& w : workers) w.join();
  transmit_ = nullptr;
}

CoverageMask::Box CoverageMask::coveredBox(const std::vector<float>& transmit, int width) {
  Box b{width, 0, 0, 0};
  if (width <= 0) return {};
  const int height = static_cast<int>(transmit.size() / static_cast<std::size_t>(width));
  bool any = false;
  for (int y = 0; y < height; ++y) {
    const float* row = transmit.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
    int first = -1, last = -1;
    for (int x = 0; x < width; ++x) {
      if (row[x] < 1.0f) {
        if (first < 0) first = x;
        last = x;
      }
    }
    if (first < 0) continue;
    if (!any) b.y0 = y;
    any = true;
    b.y1 = y + 1;
    b.x0 = std::min(b.x0, first);
    b.x1 = std::max(b.x1, last + 1);
  }
  return any ? b : Box{};
}

void CoverageMask::toRgba(const std::vector<float>& transmit, int width, Box box, Rgba color,
                          std::vector<std::uint8_t>& rgba) {
  const int w = std::max(0, box.x1 - box.x0), h = std::max(0, box.y1 - box.y0);
  rgba.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  std::uint8_t* out = rgba.data();
  for (int y = box.y0; y < box.y1; ++y) {
    const float* row = transmit.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
    for (int x = box.x0; x < box.x1; ++x) {
      *out++ = color.r;
      *out++ = color.g;
      *out++ = color.b;
      *out++ = static_cast<std::uint8_t>(std::lround(255.0f * (1.0f - row[x])));
    }
  }
}

}  // namespace hyposcope::render
