// The map view's geometry, GL-free: the camera (one world rectangle for every panel, so pan and
// zoom are synchronised), the panel arrangement (side by side, overlaid, one panel alone), the
// layers hidden, the per-hypothesis map opacity, and picking from a pixel to a panel and a world
// point. Eigen does the vector and affine work.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <utility>

#include <Eigen/Geometry>

#include "hyposcope/scene/scene.hpp"
#include "hyposcope/scene/trace_scene.hpp"

namespace hyposcope::viewer {

class MapCamera {
 public:
  // Frames `content`: until the person pans or zooms, every region() shows all of it (with a
  // 5 % margin) whatever the viewport's aspect.
  void fit(const Bounds2& content);
  [[nodiscard]] bool fitted() const { return content_.has_value(); }
  [[nodiscard]] bool userMoved() const { return userMoved_; }
  void forget() {
    content_.reset();
    userMoved_ = false;
  }
  // The world rectangle shown in a viewport of the given aspect (width / height).
  [[nodiscard]] Bounds2 region(double aspect) const;
  // Drags the view by a pixel delta (x right, y down) at `pixelsPerMetre`.
  void pan(Eigen::Vector2d pixelDelta, double pixelsPerMetre);
  // Zooms by `factor` (> 1: closer) keeping the world point `anchor` where it is on screen.
  void zoomAt(Eigen::Vector2d anchor, double factor);
  [[nodiscard]] Eigen::Vector2d center() const { return view(lastAspect_).first; }
  [[nodiscard]] double halfHeight() const { return view(lastAspect_).second; }

 private:
  // Centre and half-height of the region for a viewport aspect.
  [[nodiscard]] std::pair<Eigen::Vector2d, double> view(double aspect) const;
  void takeOver();  // the person moves the view: it stops following the content

  std::optional<Bounds2> content_;
  Eigen::Vector2d center_{0.0, 0.0};
  double halfHeight_ = 10.0;  // m: half the height of the region shown
  bool userMoved_ = false;
  mutable double lastAspect_ = 1.0;
};

// The aspect (width / height) of panel p's map area in an image of width x height: its cell
// less the margins and the title strip, as layoutPanels() places it.
[[nodiscard]] double panelAreaAspect(const Scene& scene, std::size_t p, int width, int height);

// World -> pixel as an Eigen affine map (the same mapping as ViewTransform::toPixel).
[[nodiscard]] Eigen::Affine2d toAffine(const ViewTransform& t);

struct PanelArrangement {
  bool overlay = false;                // every hypothesis in one panel, tinted
  std::optional<std::uint32_t> only;   // one panel alone (keys 1..3); nullopt: all
};

// The panels for a trace of `hypotheses` maps (at most 3 panels side by side).
[[nodiscard]] std::vector<ScenePanelSpec> panelSpecs(std::uint32_t hypotheses, const PanelArrangement& a);

// Which layer kinds are shown, and how opaque each hypothesis's map is.
struct LayerVisibility {
  std::array<bool, kTraceLayerKinds.size()> shown = allShown();
  std::array<float, 3> mapOpacity{1.0f, 0.6f, 0.6f};  // primary, secondary, tertiary (overlay)
  bool legend = false;  // in a window-sized panel it hides a third of the map; Layers turns it on

  [[nodiscard]] static std::array<bool, kTraceLayerKinds.size()> allShown() {
    std::array<bool, kTraceLayerKinds.size()> a{};
    a.fill(true);
    return a;
  }
  // Shows or hides a kind by its --layers name (or "legend"); false for an unknown name.
  bool set(std::string_view kind, bool shown);
  [[nodiscard]] std::vector<std::string> hiddenNames() const;
};

// The scene as drawn: a copy (cheap: layers share their geometry) with each panel's region set
// from the camera for viewports of the given size, and the map opacities applied.
[[nodiscard]] Scene arrangeScene(const Scene& built, const MapCamera& camera, const LayerVisibility& layers,
                                 int width, int height);

struct PanelHit {
  std::size_t panel = 0;
  Point2 world;
};
// The panel whose map area holds pixel (x, y), and the world point there.
[[nodiscard]] std::optional<PanelHit> pickPanel(const std::vector<PanelLayout>& layouts, double x, double y);

}  // namespace hyposcope::viewer
