// The scene: what a picture of one search step contains, as plain data in WORLD coordinates
// (metres, y up). It knows nothing about GL. The SVG writer (svg_writer.hpp) and the GL renderer
// (render/) both draw a Scene, and both place it on the image with the SAME layout
// functions declared here (layoutPanels, ViewTransform), so a test can predict where every
// primitive lands in pixels.
//
// Pixel convention: x right, y DOWN, (0,0) is the top-left corner of the image; pixel (i, j)
// covers [i, i+1) x [j, j+1), so its centre is (i + 0.5, j + 0.5).
#pragma once

#include "hyposcope/scene/font.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "hyposcope/world/cost_map.hpp"
#include "hyposcope/world/png_codec.hpp"

namespace hyposcope {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  [[nodiscard]] constexpr Rgba withAlpha(std::uint8_t alpha) const { return {r, g, b, alpha}; }
  bool operator==(const Rgba&) const = default;
};

struct Point2 {
  double x = 0.0;
  double y = 0.0;
  bool operator==(const Point2&) const = default;
};

// ---------------------------------------------------------------------------------------------
// Colours

// The colours a planner picture uses. paper() follows the paper's figures; colorBlindSafe() maps
// the same roles onto the Okabe-Ito palette, which stays distinguishable under the common
// colour-vision deficiencies.
struct Palette {
  Rgba background;
  Rgba expansions;        // expanded edges / search tree
  Rgba open;              // nodes on OPEN
  Rgba revised;           // nodes removed by graph revision
  Rgba invalid;           // nodes marked invalid
  Rgba divergence;        // divergence points
  Rgba solution;          // the final solution
  Rgba primarySolution;   // the solution in the primary hypothesis (before rerouting)
  Rgba secondaryReroute;  // a reroute in a secondary hypothesis
  Rgba singleHypothesis;  // SH planner's path in comparisons
  Rgba multiHypothesis;   // multi-hypothesis planner's path in comparisons
  Rgba everyHypothesis;   // VEH planner's path in comparisons
  Rgba start;
  Rgba goal;
  std::array<Rgba, 3> hypothesisTints;  // primary, secondary, tertiary maps when overlaid

  [[nodiscard]] static Palette paper();
  [[nodiscard]] static Palette colorBlindSafe();
  // The tint of hypothesis h (cycles through hypothesisTints).
  [[nodiscard]] Rgba hypothesisTint(std::size_t h) const { return hypothesisTints[h % hypothesisTints.size()]; }
};

enum class ColorMapKind : std::uint8_t {
  Grey,  // free white -> costly grey -> lethal black; unknown pale blue-grey
  Tint,  // free and unknown transparent; cost and lethal in the tint, alpha rising with cost
};

struct ColorMap {
  ColorMapKind kind = ColorMapKind::Grey;
  Rgba tint{};  // used by Tint
  [[nodiscard]] static ColorMap grey() { return {}; }
  [[nodiscard]] static ColorMap tinted(Rgba tint) { return {ColorMapKind::Tint, tint}; }
  bool operator==(const ColorMap&) const = default;
};

inline constexpr Rgba kUnknownGrey{214, 222, 235, 255};  // pale blue-grey for unknown cells

// The colour of one cost value under a colour map.
[[nodiscard]] Rgba costColor(std::uint8_t cost, const ColorMap& map);
// The whole map as an RGBA image, top row first: image row 0 is the map's row height-1, so the
// image looks the way the map lies in the world (y up). opacity in [0, 1] scales alpha.
[[nodiscard]] RgbaImage colorizeCostMap(const CostMap& map, const ColorMap& colorMap, float opacity = 1.0f);

// ---------------------------------------------------------------------------------------------
// Layers

struct ImageLayer {
  std::shared_ptr<const CostMap> map;  // placement (origin, yaw, resolution) comes with the map
  ColorMap colorMap;
  float opacity = 1.0f;
};

struct Dash {
  float onPx = 6.0f;
  float offPx = 4.0f;
  bool operator==(const Dash&) const = default;
};

struct LineStyle {
  Rgba color{0, 0, 0, 255};
  float widthPx = 1.0f;
  std::optional<Dash> dash;
};

// Many polylines with one style, stored flat (CSR) so a million segments cost two allocations.
// The geometry is shared between copies and copied only when a shared copy is changed, so copying
// a layer (into several panels, into a cached scene) costs no copy of its points, and a copy may be
// read on another thread while the original is rebuilt.
class PolylineLayer {
 public:
  LineStyle style;

  PolylineLayer() = default;
  PolylineLayer(const PolylineLayer&) = default;
  PolylineLayer& operator=(const PolylineLayer&) = default;
  // A moved-from layer is left empty (content id 0), so its id never names content it lost.
  PolylineLayer(PolylineLayer&& other) noexcept;
  PolylineLayer& operator=(PolylineLayer&& other) noexcept;

  void addPolyline(std::span<const Point2> points);
  void addPolyline(std::span<const Point2> points, Rgba color);  // overrides style.color
  void addSegment(Point2 a, Point2 b) { addPolyline(std::array<Point2, 2>{a, b}); }
  void reserve(std::size_t polylines, std::size_t points);

  [[nodiscard]] std::size_t polylineCount() const { return data_ ? data_->starts.size() : 0; }
  [[nodiscard]] std::span<const Point2> polyline(std::size_t i) const;
  [[nodiscard]] Rgba color(std::size_t i) const {
    return !data_ || data_->colors.empty() ? style.color : data_->colors[i];
  }
  [[nodiscard]] std::size_t segmentCount() const;
  [[nodiscard]] const std::vector<Point2>& points() const;
  [[nodiscard]] bool hasPerPolylineColors() const { return data_ && !data_->colors.empty(); }

  // Names the geometry and per-polyline colours (not `style`): two layers with the same id hold
  // the same content. Every add* call gives the layer a new id from a process-wide counter (never
  // reused); a copy keeps its original's id; an empty layer has id 0. A renderer may key cached
  // GPU buffers on it, so a scene rebuilt each frame from the same layers costs no re-upload.
  [[nodiscard]] std::uint64_t contentId() const { return contentId_; }

 private:
  struct Storage {
    std::vector<Point2> points;
    std::vector<std::uint32_t> starts;  // first point of each polyline in points
    std::vector<Rgba> colors;           // empty, or one per polyline
  };
  Storage& writable();  // the storage, copied first when another layer shares it
  std::shared_ptr<Storage> data_;  // null while empty
  std::uint64_t contentId_ = 0;
};

enum class MarkerShape : std::uint8_t { Circle, Square, Cross, Diamond };

struct Marker {
  Point2 position;
  float radiusPx = 4.0f;
  Rgba color{0, 0, 0, 255};
  MarkerShape shape = MarkerShape::Circle;
  Rgba outline{0, 0, 0, 0};   // drawn inside the radius when outlineWidthPx > 0
  float outlineWidthPx = 0.0f;
};

struct PointLayer {
  std::vector<Marker> markers;
  // 0, or a name its builder gave these markers (newContentId()): two point layers with the same
  // non-zero id hold the same markers, so a renderer may reuse what it made of them. Whoever
  // changes the markers of a named layer must give it a new id (or 0).
  std::uint64_t contentId = 0;
};

// A content id never given before in this process (PolylineLayer and PointLayer ids).
[[nodiscard]] std::uint64_t newContentId();

struct Polygon {
  std::vector<Point2> points;  // simple polygon, either winding, not closed explicitly
  std::optional<Rgba> fill;
  Rgba stroke{0, 0, 0, 255};
  float strokeWidthPx = 1.0f;  // 0: no outline
};

struct PolygonLayer {
  std::vector<Polygon> polygons;
};

enum class TextAlign : std::uint8_t { Left, Center, Right };

struct TextLabel {
  Point2 anchor;          // world position
  std::string text;       // UTF-8; what fontCharset() lacks is drawn as '?' (font.hpp)
  Rgba color{0, 0, 0, 255};
  float sizePx = 12.0f;   // em size in pixels, the SVG font-size
  TextAlign align = TextAlign::Left;
  float offsetXPx = 0.0f;  // pixel offset from the anchor (y down)
  float offsetYPx = 0.0f;
};

struct TextLayer {
  std::vector<TextLabel> labels;
};

using LayerContent = std::variant<ImageLayer, PolylineLayer, PointLayer, PolygonLayer, TextLayer>;

// What a layer is for, as data the legend placement and the front ends read (never its path).
enum class LayerRole : std::uint8_t {
  Content,  // paths, markers, shapes: what a legend must not cover
  Map,      // a cost map under everything
  Tree,     // a search tree: it fills the map, so the legend placement ignores it
  Nodes,    // many small markers of search nodes (OPEN, removed, invalid): content the legend avoids
};

struct Layer {
  // Unique within its panel and '/'-separated, from the general to the particular, so a front
  // end can toggle a whole branch: "panel0/search/open/b2" (trace scenes, trace_scene.hpp), or a
  // plain word in hand-made scenes ("maps", "solution").
  std::string path;
  bool visible = true;
  LayerContent content;
  LayerRole role = LayerRole::Content;
};

// True when `path` is `prefix` or lies below it ("panel0/search" covers "panel0/search/open/b2").
[[nodiscard]] bool layerPathUnder(std::string_view path, std::string_view prefix);

// Primitives a layer draws: 1 per image, polylines, markers, polygons or labels.
[[nodiscard]] std::size_t primitiveCount(const Layer& layer);

// ---------------------------------------------------------------------------------------------
// Panels, legend, scale bar, scene

struct Panel {
  std::string title;
  std::optional<Bounds2> region;  // the world rectangle to show; nullopt = bounds of the content
  std::vector<Layer> layers;
  bool scaleBar = true;

  // The layer whose path is exactly `path`.
  [[nodiscard]] Layer* findLayer(std::string_view path);
  [[nodiscard]] const Layer* findLayer(std::string_view path) const;
};

enum class LegendKind : std::uint8_t { Line, Marker, Patch };

struct LegendEntry {
  Rgba color;
  std::string label;
  LegendKind kind = LegendKind::Line;
};

// Auto: the corner of the last panel whose legend box covers the least of its lines and markers
// (layers of role Tree not counted: they fill the map), the first
// of TopRight, TopLeft, BottomRight, BottomLeft on a tie; BottomLeft only when the panel has no
// scale bar there.
enum class LegendCorner : std::uint8_t { TopRight, TopLeft, BottomRight, BottomLeft, Auto };

struct Legend {
  std::vector<LegendEntry> entries;
  bool visible = true;  // drawn inside the last panel's map area when it has entries
  LegendCorner corner = LegendCorner::TopRight;
};

struct LayoutOptions {
  int marginPx = 8;     // around each panel's map area
  int titlePx = 18;     // height of the title strip above a panel with a title
  int columns = 0;      // panels per row; 0 = all panels in one row
  float textPx = 12.0f; // titles, legend and scale-bar labels
  // Grow each panel's region about its centre to its map area's aspect, so the map fills the area
  // (an interactive view of a fixed size) instead of being centred in it (a figure).
  bool fillArea = false;
};

struct Scene {
  std::vector<Panel> panels;
  Legend legend;
  LayoutOptions layout;
  Rgba background{255, 255, 255, 255};
};

// Union of the world bounds of the visible content (maps, points, anchors); nullopt when empty.
[[nodiscard]] std::optional<Bounds2> worldBounds(const Panel& panel);
[[nodiscard]] std::optional<Bounds2> worldBounds(const Scene& scene);

// ---------------------------------------------------------------------------------------------
// Layout: the one world -> pixel mapping shared by every back end

struct PixelRect {
  double x = 0.0, y = 0.0, width = 0.0, height = 0.0;
  [[nodiscard]] bool contains(double px, double py) const {
    return px >= x && py >= y && px <= x + width && py <= y + height;
  }
};

// Uniform scale (aspect kept), world y up -> pixel y down.
struct ViewTransform {
  double scale = 1.0;    // pixels per metre
  double offsetX = 0.0;  // pixel x of world x = 0
  double offsetY = 0.0;  // pixel y of world y = 0

  [[nodiscard]] std::array<double, 2> toPixel(Point2 p) const { return {offsetX + p.x * scale, offsetY - p.y * scale}; }
  [[nodiscard]] std::array<double, 2> toPixel(double x, double y) const { return toPixel(Point2{x, y}); }
  [[nodiscard]] Point2 toWorld(double px, double py) const { return {(px - offsetX) / scale, (offsetY - py) / scale}; }
};

// The largest uniform fit of region into viewport, centred.
[[nodiscard]] ViewTransform fitRegion(const Bounds2& region, const PixelRect& viewport);
// region grown about its centre (never shrunk) to the aspect width / height of viewport.
[[nodiscard]] Bounds2 grownToAspect(const Bounds2& region, const PixelRect& viewport);

struct PanelLayout {
  PixelRect cell;      // the panel's share of the image
  PixelRect title;     // title strip (height 0 without a title)
  PixelRect viewport;  // the map area: the content is clipped to it
  Bounds2 region;      // the world rectangle shown
  ViewTransform transform;
};

// Image sizes every back end accepts (SVG and GL alike): 1..kMaxImageSide pixels per side.
inline constexpr int kMaxImageSide = 16384;
// Invalid for a side < 1, TooLarge above kMaxImageSide; the message names the size.
[[nodiscard]] Result<void> checkImageSize(int width, int height);

// One layout per panel for an image of width x height pixels.
[[nodiscard]] std::vector<PanelLayout> layoutPanels(const Scene& scene, int width, int height);

struct ScaleBarLayout {
  double lengthM = 0.0;  // a 1-2-5 number of metres
  std::array<double, 2> from{}, to{};  // pixel end points of the bar
  std::string label;     // "5 m", "200 m", "0.5 m", "2 km"
  std::array<double, 2> labelTopLeft{};  // of the label's text box, above the bar's left end
  PixelRect box;  // backing box around bar, end ticks and label: keeps them legible on dark maps
};
inline constexpr Rgba kScaleBarBoxColor{255, 255, 255, 220};  // white, semi-opaque
// Bottom-left of the viewport, about a fifth of its width; textPx sizes the label (and the box).
[[nodiscard]] ScaleBarLayout scaleBarLayout(const PanelLayout& panel, float textPx = 12.0f);

// Text is measured with the pictures' one typeface: textWidthPx/textHeightPx in font.hpp.

struct LegendRowLayout {
  PixelRect swatch;
  std::array<double, 2> textTopLeft{};
};
struct LegendLayout {
  PixelRect box;
  std::vector<LegendRowLayout> rows;
};
// nullopt when the legend is hidden, empty or there is no panel.
[[nodiscard]] std::optional<LegendLayout> legendLayout(const Scene& scene, const std::vector<PanelLayout>& panels);

// Top-left pixel of a label's text box after its anchor, offset and alignment.
[[nodiscard]] std::array<double, 2> labelTopLeft(const TextLabel& label, const ViewTransform& t);

}  // namespace hyposcope
