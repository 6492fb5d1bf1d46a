#include "view_params.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hyposcope/scene/view_spec.hpp"

namespace hyposcope::server {

namespace {

std::string joined(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : ",") + i;
  return s;
}

std::optional<std::vector<std::string>> layerList(QueryReader& q, const char* name, bool kindsOnly) {
  const auto text = q.text(name);
  if (!text) return std::nullopt;
  auto items = splitList(*text);
  if (auto v = validateLayerNames(items); !v) {
    q.fail(badParameter(name, std::string(name) + ": " + v.error().message));
    return std::nullopt;
  }
  if (kindsOnly) {
    for (const auto& i : items) {
      if (!traceLayerKindIndex(i)) {
        q.fail(badParameter(name, std::string(name) + ": '" + i + "' is not a layer kind that can be hidden"));
        return std::nullopt;
      }
    }
  }
  // Canonical: sorted and unique, so equal views share one cache entry.
  std::sort(items.begin(), items.end());
  items.erase(std::unique(items.begin(), items.end()), items.end());
  return items;
}

}  // namespace

std::string ViewRequest::sceneKey() const {
  std::string key = "p=" + panels + "|l=" + joined(options.layers) + "|h=" + joined(options.hidden) + "|r=";
  if (options.region) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%.9g,%.9g,%.9g,%.9g", options.region->minX, options.region->minY,
                  options.region->maxX, options.region->maxY);
    key += buf;
  }
  return key + "|c=" + palette;
}

std::string ViewRequest::sizeKey() const {
  return (width ? std::to_string(*width) : std::string("auto")) + "x" +
         (height ? std::to_string(*height) : std::string("auto")) + (fill ? "/fill" : "");
}

ViewRequest readView(QueryReader& q, int maxSide) {
  ViewRequest v;
  if (auto p = q.text("panels", 200)) {
    if (p->empty()) q.fail(badParameter("panels", "panels must not be empty (leave it out for the default)"));
    v.panels = *p;
  }
  if (auto l = layerList(q, "layers", false)) {
    if (l->empty()) q.fail(badParameter("layers", "layers must name at least one layer (leave it out for all)"));
    v.options.layers = *l;
  }
  if (auto h = layerList(q, "hidden", true)) v.options.hidden = *h;
  if (auto r = q.text("region", 200)) {
    const auto parts = splitList(*r);
    std::vector<double> n;
    for (const auto& p : parts) {
      if (auto d = parseNumber(p); d && std::abs(*d) < 1e7) n.push_back(*d);
    }
    if (parts.size() != 4 || n.size() != 4) {
      q.fail(badParameter("region", "region must be x0,y0,x1,y1 in metres, got '" + r->substr(0, 60) + "'"));
    } else if (!(n[2] > n[0] && n[3] > n[1])) {
      q.fail(badParameter("region", "region must have x1 > x0 and y1 > y0"));
    } else {
      v.options.region = Bounds2{n[0], n[1], n[2], n[3]};
    }
  }
  if (auto c = q.choice("palette", {"paper", "colorblind"})) {
    v.palette = *c;
    v.options.palette = *c == "paper" ? Palette::paper() : Palette::colorBlindSafe();
  }
  const std::string sideRange = "1.." + std::to_string(maxSide);
  if (auto s = q.text("size", 40)) {
    const auto x = s->find('x');
    const auto w = x == std::string::npos ? std::nullopt : parseUnsigned(s->substr(0, x));
    const auto h = x == std::string::npos ? std::nullopt : parseUnsigned(s->substr(x + 1));
    if (!w || !h || *w < 1 || *h < 1 || *w > static_cast<std::uint64_t>(maxSide) ||
        *h > static_cast<std::uint64_t>(maxSide)) {
      q.fail(badParameter("size", "size must be WxH with each side in " + sideRange + " pixels (the server's cap), got '" +
                                      *s + "'"));
    } else {
      v.width = static_cast<int>(*w);
      v.height = static_cast<int>(*h);
    }
  }
  if (auto w = q.integer("width", 1, maxSide)) {
    if (v.width) q.fail(badParameter("width", "give size=WxH or width=W, not both"));
    v.width = static_cast<int>(*w);
  }
  if (auto f = q.choice("fit", {"contain", "fill"})) {
    v.fill = *f == "fill";
    if (v.fill && !v.height) q.fail(badParameter("fit", "fit=fill needs size=WxH (the area the maps fill)"));
  }
  return v;
}

Checked<TraceViewOptions> resolveView(const ViewRequest& view, std::uint32_t hypotheses) {
  TraceViewOptions options = view.options;
  if (!view.panels.empty()) {
    auto panels = parsePanels(view.panels, hypotheses);
    if (!panels) return badParameter("panels", "panels: " + panels.error().message);
    options.panels = std::move(*panels);
  }
  return options;
}

std::pair<int, int> imageSize(const ViewRequest& view, const Scene& scene, int maxSide) {
  if (view.width && view.height) return {*view.width, *view.height};
  const int width = view.width.value_or(1024);
  const int panels = std::max<int>(1, static_cast<int>(scene.panels.size()));
  const auto [sw, sh] = suggestedImageSize(scene, std::max(1, width / panels), maxSide);
  const double scale = sw > 0 ? static_cast<double>(width) / sw : 1.0;
  const int height = std::clamp(static_cast<int>(std::lround(sh * scale)), 1, maxSide);
  return {width, height};
}

}  // namespace hyposcope::server
