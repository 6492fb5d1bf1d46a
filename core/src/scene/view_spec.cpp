// The view grammar and the trace layer kinds (view_spec.hpp).
#include "hyposcope/scene/view_spec.hpp"

#include <algorithm>

namespace hyposcope {

std::optional<std::size_t> traceLayerKindIndex(std::string_view name) {
  for (std::size_t i = 0; i < kTraceLayerKinds.size(); ++i) {
    if (kTraceLayerKinds[i].name == name) return i;
  }
  return std::nullopt;
}

std::string traceLayerPrefix(std::size_t panel, std::size_t kind) {
  const TraceLayerKind& k = kTraceLayerKinds.at(kind);
  std::string p = "panel" + std::to_string(panel) + "/";
  if (k.group != k.name) p += std::string(k.group) + "/";
  return p + std::string(k.name);
}

std::optional<std::size_t> traceLayerKindOf(const Layer& layer) {
  const std::string_view path = layer.path;
  if (path.substr(0, 5) != "panel") return std::nullopt;
  const std::size_t slash = path.find('/');
  if (slash == std::string_view::npos) return std::nullopt;
  const std::string_view rest = path.substr(slash + 1);
  for (std::size_t i = 0; i < kTraceLayerKinds.size(); ++i) {
    const TraceLayerKind& k = kTraceLayerKinds[i];
    const std::string prefix = k.group != k.name ? std::string(k.group) + "/" + std::string(k.name) : std::string(k.name);
    if (layerPathUnder(rest, prefix)) return i;
  }
  return std::nullopt;
}

std::vector<const Layer*> traceLayersOfKind(const Panel& panel, std::string_view kind) {
  std::vector<const Layer*> out;
  const auto k = traceLayerKindIndex(kind);
  if (!k) return out;
  for (const Layer& l : panel.layers) {
    if (traceLayerKindOf(l) == k) out.push_back(&l);
  }
  return out;
}

Result<void> validateLayerNames(const std::vector<std::string>& layers) {
  for (const auto& l : layers) {
    const bool known = traceLayerKindIndex(l) ||
                       std::find(kSceneExtras.begin(), kSceneExtras.end(), l) != kSceneExtras.end();
    if (!known) {
      std::string list;
      for (const auto& k : kTraceLayerKinds) list += (list.empty() ? "" : ", ") + std::string(k.name);
      for (auto n : kSceneExtras) list += ", " + std::string(n);
      return makeError(ErrorKind::Invalid, "unknown layer '" + l + "'; the layers are: " + list);
    }
  }
  return {};
}

Result<std::vector<ScenePanelSpec>> parsePanels(std::string_view text, std::uint32_t hypotheses) {
  auto parseOne = [&](std::string_view tok) -> Result<std::uint32_t> {
    std::uint32_t h = 0;
    if (tok == "primary") {
      h = 0;
    } else if (tok == "secondary") {
      h = 1;
    } else if (tok == "tertiary") {
      h = 2;
    } else if (!tok.empty() && std::all_of(tok.begin(), tok.end(), [](char c) { return c >= '0' && c <= '9'; }) &&
               tok.size() < 4) {
      h = static_cast<std::uint32_t>(std::stoul(std::string(tok)));
    } else {
      return makeError(ErrorKind::Invalid, "unknown panel '" + std::string(tok) +
                                               "': use primary, secondary, tertiary, a hypothesis number, "
                                               "overlay, or numbers joined by + for one panel");
    }
    if (h >= hypotheses) {
      return makeError(ErrorKind::Invalid, "panel '" + std::string(tok) + "' names hypothesis " + std::to_string(h) +
                                               " but the trace has " + std::to_string(hypotheses));
    }
    return h;
  };
  std::vector<ScenePanelSpec> out;
  if (text == "overlay") {
    ScenePanelSpec p;
    for (std::uint32_t h = 0; h < hypotheses; ++h) p.hypotheses.push_back(h);
    p.title = "all hypotheses overlaid";
    out.push_back(p);
    return out;
  }
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string_view panel = text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    ScenePanelSpec spec;
    std::size_t s2 = 0;
    while (s2 <= panel.size()) {
      const std::size_t plus = panel.find('+', s2);
      auto h = parseOne(panel.substr(s2, plus == std::string_view::npos ? std::string_view::npos : plus - s2));
      if (!h) return h.error();
      spec.hypotheses.push_back(*h);
      if (plus == std::string_view::npos) break;
      s2 = plus + 1;
    }
    out.push_back(spec);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

std::string formatPanels(const std::vector<ScenePanelSpec>& panels) {
  std::string out;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    if (i > 0) out += ",";
    for (std::size_t j = 0; j < panels[i].hypotheses.size(); ++j) {
      if (j > 0) out += "+";
      out += std::to_string(panels[i].hypotheses[j]);
    }
  }
  return out;
}

}  // namespace hyposcope
