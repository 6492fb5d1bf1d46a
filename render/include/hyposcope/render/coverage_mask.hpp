// GL-free: the renderer draws the masks it makes; tests check the coverage without a context.
// Search trees and node markers rasterised on the CPU. A tree is ~10^5 thin segments of one
// colour and OPEN ~10^4 small squares; on llvmpipe each GL primitive costs a setup and a fragment
// shader over its footprint, while the same coverage computed on the CPU into a mask costs a
// fraction of that (docs/rendering.md). The mask is drawn as one textured quad.
//
// Coverage follows the shaders: beside a segment a pixel gets the line shader's exact coverage of
// the segment's strip (the same ink per unit length at every angle); past a segment's end, a
// round cap of clamp(hw + 0.5 - d, 0, 1), d the distance to the end point. Each polyline is
// blended once, its segments' coverages combined by max, so joints add no darker dots. A marker
// covers a pixel by clamp(0.5 - sd, 0, 1), sd its signed distance, as the marker shader computes. Primitives of one mask share one colour, so they combine as
// translucent layers do, in any order: alpha = 1 - prod(1 - a * coverage).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "hyposcope/scene/scene.hpp"

namespace hyposcope::render {

// What the layers of one mask share; nullopt for a layer the mask does not draw: a polyline
// layer of role Tree (solid, one colour, at most 2 px wide) or a point layer of role Nodes whose
// markers share a colour and a square or round shape of radius at most 3 px, with no outline.
struct MaskStyle {
  bool lines = true;
  Rgba color;
  float size = 0.0f;  // line width or marker radius, px
  MarkerShape shape = MarkerShape::Square;
  bool operator==(const MaskStyle&) const = default;
};
[[nodiscard]] std::optional<MaskStyle> maskStyleOf(const Layer& layer);

class CoverageMask {
 public:
  // Starts an empty mask over framebuffer pixels [x0, x1) x [y0, y1).
  void begin(int x0, int y0, int x1, int y1);
  // Adds the layer's primitives drawn with t (world to framebuffer pixels).
  void add(const Layer& layer, const ViewTransform& t);
  // Rasterises what was added (in horizontal bands, one thread each) into `transmit`: width() x
  // height() factors, top row first, each multiplied by prod(1 - a * coverage) of its pixel (start
  // from all ones for an empty mask, or from another mask's to draw over it).
  void rasterise(std::vector<float>& transmit);
  // The covered part of `transmit` (a mask `width` pixels wide): the smallest rectangle
  // [x0, x1) x [y0, y1) holding every pixel with some coverage; empty (x0 == x1) when none has.
  struct Box {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    [[nodiscard]] bool empty() const { return x0 >= x1 || y0 >= y1; }
  };
  [[nodiscard]] static Box coveredBox(const std::vector<float>& transmit, int width);
  // That rectangle of `transmit` as straight-alpha RGBA in `color` (alpha = 1 - transmit), top
  // row first.
  static void toRgba(const std::vector<float>& transmit, int width, Box box, Rgba color, std::vector<std::uint8_t>& rgba);

  [[nodiscard]] int width() const { return w_; }
  [[nodiscard]] int height() const { return h_; }
  [[nodiscard]] std::size_t segments() const { return segments_; }
  [[nodiscard]] std::size_t markers() const { return markers_.size(); }

 private:
  struct Polyline {
    std::uint32_t first = 0, count = 0;  // points in pts_
    float halfWidth = 0.5f, alpha = 1.0f;
    float minX = 0, minY = 0, maxX = 0, maxY = 0;
  };
  struct Dot {
    float x = 0, y = 0, radius = 1, alpha = 1;
    bool round = false;
  };
  void rasteriseBand(int rowBegin, int rowEnd, std::vector<float>& scratch);
  void rasteriseLine(const Polyline& l, int rowBegin, int rowEnd, std::vector<float>& scratch);
  void rasteriseDot(const Dot& d, int rowBegin, int rowEnd);
  int x0_ = 0, y0_ = 0, w_ = 0, h_ = 0;
  float* transmit_ = nullptr;  // the buffer rasterise() works on
  std::vector<float> pts_;       // every polyline's points in mask pixels (x, y pairs)
  std::vector<Polyline> lines_;
  std::vector<Dot> markers_;
  std::vector<std::vector<float>> scratch_;  // per band: one polyline's coverage over its box
  std::size_t segments_ = 0;
};

}  // namespace hyposcope::render
