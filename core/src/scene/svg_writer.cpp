#include "hyposcope/base/overloaded.hpp"
#include "hyposcope/scene/svg_writer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace hyposcope {

std::string escapeXml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char ch : text) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if (static_cast<unsigned char>(ch) < 0x20 && ch != '\t' && ch != '\n') break;  // not XML 1.0
        out += ch;
    }
  }
  return out;
}

std::string base64Encode(std::span<const std::uint8_t> bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v = (bytes[i] << 16) | (bytes[i + 1] << 8) | bytes[i + 2];
    for (int k = 3; k >= 0; --k) out += kAlphabet[(v >> (6 * k)) & 63];
  }
  if (i < bytes.size()) {
    const bool two = i + 1 < bytes.size();
    const std::uint32_t v = (bytes[i] << 16) | (two ? bytes[i + 1] << 8 : 0);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += two ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

namespace {

// Appends numbers with at most 3 decimals and no trailing zeros: compact and exact enough for
// pixel coordinates (a test compares them with the shared transform to 1e-3).
class SvgOut {
 public:
  std::string s;
  SvgOut& operator<<(std::string_view v) {
    s += v;
    return *this;
  }
  SvgOut& operator<<(double v) {
    if (!std::isfinite(v)) v = 0.0;
    char buf[64];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 3);
    if (ec != std::errc{}) return *this;
    char* p = end;
    while (p > buf && p[-1] == '0') --p;
    if (p > buf && p[-1] == '.') --p;
    if (p - buf == 2 && buf[0] == '-' && buf[1] == '0') { buf[0] = '0'; p = buf + 1; }
    s.append(buf, p);
    return *this;
  }
  SvgOut& operator<<(int v) { return *this << static_cast<double>(v); }
  SvgOut& operator<<(char c) {
    s += c;
    return *this;
  }
  SvgOut& pt(const std::array<double, 2>& p) { return *this << p[0] << ' ' << p[1]; }
};

std::string hexColor(Rgba c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
  return buf;
}

// ` fill="#rrggbb" fill-opacity=".."` (or stroke); "none" for fully transparent.
void paint(SvgOut& o, std::string_view attr, Rgba c) {
  if (c.a == 0) {
    o << " " << attr << "=\"none\"";
    return;
  }
  o << " " << attr << "=\"" << hexColor(c) << "\"";
  if (c.a < 255) o << " " << attr << "-opacity=\"" << c.a / 255.0 << "\"";
}

void writeText(SvgOut& o, std::array<double, 2> topLeft, const std::string& text, float sizePx, Rgba color,
               std::string_view cls) {
  // The same face and em size as the GL renderer's atlas, on the same baseline.
  const FontMetrics m = fontMetrics(sizePx);
  o << "<text class=\"" << cls << "\" x=\"" << topLeft[0] << "\" y=\"" << topLeft[1] + m.ascentPx
    << "\" font-family=\"" << kFontFamily << ", sans-serif\" font-size=\"" << m.sizePx << "\"";
  paint(o, "fill", color);
  o << ">" << escapeXml(displayText(text)) << "</text>\n";
}

Result<void> writeImage(SvgOut& o, const ImageLayer& l, const ViewTransform& t, bool embed) {
  if (!l.map || l.map->empty()) return {};
  const CostMap& m = *l.map;
  const double S = t.scale, r = m.resolution(), c = std::cos(m.origin().yaw), s = std::sin(m.origin().yaw);
  const double H = m.height();
  // image pixel (u, v) -> map local (u r, (H - v) r) -> world -> pixel, as one affine matrix.
  const double a = S * c * r, b = -S * s * r, cc = S * s * r, d = S * c * r;
  const double e = t.offsetX + S * m.origin().x - S * s * r * H;
  const double f = t.offsetY - S * m.origin().y - S * c * r * H;
  o << "<image width=\"" << m.width() << "\" height=\"" << m.height()
    << "\" preserveAspectRatio=\"none\" style=\"image-rendering:pixelated;image-rendering:crisp-edges\""
    << " opacity=\"1\" transform=\"matrix(" << a << ' ' << b << ' ' << cc << ' ' << d << ' ' << e << ' ' << f
    << ")\"";
  if (embed) {
    auto png = encodePng(colorizeCostMap(m, l.colorMap, l.opacity));
    if (!png) return png.error();
    o << " href=\"data:image/png;base64," << base64Encode(png.value()) << "\"";
  }
  o << "/>\n";
  if (!embed) {
    o << "<rect width=\"" << m.width() << "\" height=\"" << m.height() << "\" fill=\"none\" stroke=\"#888888\""
      << " vector-effect=\"non-scaling-stroke\" transform=\"matrix(" << a << ' ' << b << ' ' << cc << ' ' << d
      << ' ' << e << ' ' << f << ")\"/>\n";
  }
  return {};
}

void writePolylines(SvgOut& o, const PolylineLayer& l, const ViewTransform& t) {
  for (std::size_t i = 0; i < l.polylineCount(); ++i) {
    const auto pts = l.polyline(i);
    o << "<path d=\"";
    for (std::size_t k = 0; k < pts.size(); ++k) {
      o << (k == 0 ? "M " : " L ");
      o.pt(t.toPixel(pts[k]));
    }
    o << "\"";
    if (l.color(i) != l.style.color) paint(o, "stroke", l.color(i));
    o << "/>\n";
  }
}

double crossHalfWidth(float radiusPx) { return std::max(0.75, 0.2 * radiusPx); }

void writeMarker(SvgOut& o, const Marker& m, const ViewTransform& t) {
  const auto p = t.toPixel(m.position);
  const double x = p[0], y = p[1];
  const bool outlined = m.outlineWidthPx > 0.0f && m.outline.a > 0;
  const double r = std::max(0.0, m.radiusPx - (outlined ? m.outlineWidthPx / 2.0 : 0.0));
  o << "<path d=\"";
  switch (m.shape) {
    case MarkerShape::Circle:
      o << "M " << x - r << ' ' << y << " a " << r << ' ' << r << " 0 1 0 " << 2 * r << " 0 a " << r << ' ' << r
        << " 0 1 0 " << -2 * r << " 0 Z";
      break;
    case MarkerShape::Square:
      o << "M " << x - r << ' ' << y - r << " h " << 2 * r << " v " << 2 * r << " h " << -2 * r << " Z";
      break;
    case MarkerShape::Diamond:
      o << "M " << x << ' ' << y - r << " L " << x + r << ' ' << y << " L " << x << ' ' << y + r << " L " << x - r
        << ' ' << y << " Z";
      break;
    case MarkerShape::Cross: {
      const double k = m.radiusPx / std::sqrt(2.0);
      o << "M " << x - k << ' ' << y - k << " L " << x + k << ' ' << y + k << " M " << x + k << ' ' << y - k << " L "
        << x - k << ' ' << y + k;
      o << "\" fill=\"none\" stroke-linecap=\"butt\" stroke-width=\"" << 2 * crossHalfWidth(m.radiusPx) << "\"";
      paint(o, "stroke", m.color);
      o << "/>\n";
      return;
    }
  }
  o << "\"";
  paint(o, "fill", m.color);
  if (outlined) {
    paint(o, "stroke", m.outline);
    o << " stroke-width=\"" << m.outlineWidthPx << "\"";
  }
  o << "/>\n";
}

void writePolygon(SvgOut& o, const Polygon& poly, const ViewTransform& t) {
  o << "<path d=\"";
  for (std::size_t k = 0; k < poly.points.size(); ++k) {
    o << (k == 0 ? "M " : " L ");
    o.pt(t.toPixel(poly.points[k]));
  }
  o << " Z\"";
  paint(o, "fill", poly.fill.value_or(Rgba{0, 0, 0, 0}));
  if (poly.strokeWidthPx > 0.0f) {
    paint(o, "stroke", poly.stroke);
    o << " stroke-width=\"" << poly.strokeWidthPx << "\" stroke-linejoin=\"miter\"";
  }
  o << "/>\n";
}

Result<void> writeLayer(SvgOut& o, const Layer& layer, std::size_t panel, std::size_t index,
                        const ViewTransform& t, bool embed) {
  o << "<g class=\"layer\" id=\"p" << static_cast<int>(panel) << "-l" << static_cast<int>(index)
    << "\" data-layer=\"" << escapeXml(layer.path) << "\"";
  Result<void> r;
  std::visit(Overloaded{
                 [&](const ImageLayer& l) {
                   o << ">\n";
                   r = writeImage(o, l, t, embed);
                 },
                 [&](const PolylineLayer& l) {
                   o << " fill=\"none\" stroke-linecap=\"square\" stroke-linejoin=\"round\" stroke-width=\""
                     << l.style.widthPx << "\"";
                   paint(o, "stroke", l.style.color);
                   if (l.style.dash) o << " stroke-dasharray=\"" << l.style.dash->onPx << ' ' << l.style.dash->offPx << "\"";
                   o << ">\n";
                   writePolylines(o, l, t);
                 },
                 [&](const PointLayer& l) {
                   o << ">\n";
                   for (const Marker& m : l.markers) writeMarker(o, m, t);
                 },
                 [&](const PolygonLayer& l) {
                   o << ">\n";
                   for (const Polygon& p : l.polygons) writePolygon(o, p, t);
                 },
                 [&](const TextLayer& l) {
                   o << ">\n";
                   for (const TextLabel& lab : l.labels) writeText(o, labelTopLeft(lab, t), lab.text, lab.sizePx, lab.color, "label");
                 },
             },
             layer.content);
  o << "</g>\n";
  return r;
}

void writeScaleBar(SvgOut& o, const PanelLayout& pl, float textPx) {
  const ScaleBarLayout sb = scaleBarLayout(pl, textPx);
  o << "<g class=\"scalebar\">\n<rect class=\"scalebar-box\" x=\"" << sb.box.x << "\" y=\"" << sb.box.y << "\" width=\""
    << sb.box.width << "\" height=\"" << sb.box.height << "\"";
  paint(o, "fill", kScaleBarBoxColor);
  o << "/>\n<path d=\"M ";
  o.pt({sb.from[0], sb.from[1] - 4}) << " L ";
  o.pt(sb.from) << " L ";
  o.pt(sb.to) << " L ";
  o.pt({sb.to[0], sb.to[1] - 4}) << "\" fill=\"none\" stroke=\"#000000\" stroke-width=\"2\"/>\n";
  writeText(o, sb.labelTopLeft, sb.label, textPx, {0, 0, 0, 255}, "scalebar-label");
  o << "</g>\n";
}

void writeLegend(SvgOut& o, const Scene& scene, const std::vector<PanelLayout>& panels) {
  const auto lay = legendLayout(scene, panels);
  if (!lay) return;
  o << "<g class=\"legend\">\n<rect x=\"" << lay->box.x << "\" y=\"" << lay->box.y << "\" width=\"" << lay->box.width
    << "\" height=\"" << lay->box.height << "\" fill=\"#ffffff\" fill-opacity=\"0.9\" stroke=\"#444444\" stroke-width=\"1\"/>\n";
  for (std::size_t i = 0; i < lay->rows.size(); ++i) {
    const LegendEntry& e = scene.legend.entries[i];
    const PixelRect& sw = lay->rows[i].swatch;
    const double cy = sw.y + sw.height / 2;
    switch (e.kind) {
      case LegendKind::Line:
        o << "<path d=\"M " << sw.x << ' ' << cy << " L " << sw.x + sw.width << ' ' << cy << "\" fill=\"none\" stroke-width=\"3\"";
        paint(o, "stroke", e.color);
        break;
      case LegendKind::Marker: {
        const double r = sw.height / 2 - 1, cx = sw.x + sw.width / 2;
        o << "<path d=\"M " << cx - r << ' ' << cy << " a " << r << ' ' << r << " 0 1 0 " << 2 * r << " 0 a " << r << ' '
          << r << " 0 1 0 " << -2 * r << " 0 Z\"";
        paint(o, "fill", e.color);
        break;
      }
      case LegendKind::Patch:
        o << "<path d=\"M " << sw.x << ' ' << sw.y << " h " << sw.width << " v " << sw.height << " h " << -sw.width
          << " Z\" stroke=\"#444444\" stroke-width=\"0.5\"";
        paint(o, "fill", e.color);
        break;
    }
    o << "/>\n";
    writeText(o, lay->rows[i].textTopLeft, e.label, scene.layout.textPx, {0, 0, 0, 255}, "legend-label");
  }
  o << "</g>\n";
}

}  // namespace

Result<std::string> writeSvg(const Scene& scene, const SvgOptions& options) {
  if (auto ok = checkImageSize(options.width, options.height); !ok) return ok.error();
  const auto panels = layoutPanels(scene, options.width, options.height);
  SvgOut o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << options.width << "\" height=\"" << options.height
    << "\" viewBox=\"0 0 " << options.width << ' ' << options.height << "\">\n";
  o << "<rect class=\"background\" x=\"0\" y=\"0\" width=\"" << options.width << "\" height=\"" << options.height << "\"";
  paint(o, "fill", scene.background);
  o << "/>\n<defs>\n";
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const PixelRect& v = panels[i].viewport;
    o << "<clipPath id=\"clip-p" << static_cast<int>(i) << "\"><rect x=\"" << v.x << "\" y=\"" << v.y << "\" width=\""
      << v.width << "\" height=\"" << v.height << "\"/></clipPath>\n";
  }
  o << "</defs>\n";
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const Panel& panel = scene.panels[i];
    const PanelLayout& pl = panels[i];
    o << "<g class=\"panel\" id=\"panel-" << static_cast<int>(i) << "\" data-title=\"" << escapeXml(panel.title) << "\">\n";
    if (!panel.title.empty()) {
      const double w = textWidthPx(panel.title, scene.layout.textPx);
      writeText(o, {pl.title.x + (pl.title.width - w) / 2, pl.title.y + (pl.title.height - textHeightPx(scene.layout.textPx)) / 2},
                panel.title, scene.layout.textPx, {0, 0, 0, 255}, "title");
    }
    o << "<g clip-path=\"url(#clip-p" << static_cast<int>(i) << ")\">\n";
    for (std::size_t j = 0; j < panel.layers.size(); ++j) {
      if (!panel.layers[j].visible) continue;
      if (auto r = writeLayer(o, panel.layers[j], i, j, pl.transform, options.embedMaps); !r) return r.error();
    }
    o << "</g>\n<rect class=\"frame\" x=\"" << pl.viewport.x << "\" y=\"" << pl.viewport.y << "\" width=\""
      << pl.viewport.width << "\" height=\"" << pl.viewport.height << "\" fill=\"none\" stroke=\"#444444\" stroke-width=\"1\"/>\n";
    if (panel.scaleBar) writeScaleBar(o, pl, scene.layout.textPx);
    o << "</g>\n";
  }
  writeLegend(o, scene, panels);
  o << "</svg>\n";
  return std::move(o.s);
}

Result<void> writeSvgFile(const Scene& scene, const SvgOptions& options, const std::filesystem::path& file) {
  auto svg = writeSvg(scene, options);
  if (!svg) return svg.error();
  std::ofstream out(file, std::ios::binary);
  if (!out) return makeError(ErrorKind::Io, file.string() + ": cannot open for writing");
  out.write(svg->data(), static_cast<std::streamsize>(svg->size()));
  if (!out) return makeError(ErrorKind::Io, file.string() + ": write failed");
  return {};
}

}  // namespace hyposcope
