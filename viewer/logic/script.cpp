#include "script.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace hyposcope::viewer {

const std::vector<ScriptVerb>& scriptVerbs() {
  static const std::vector<ScriptVerb> verbs{
      {"open", 1, 2, "open PATH [MODE]: a trace, a recorded drive (DIR or DIR/drive.json), or a problem planned in MODE"},
      {"plan", 0, 1, "plan [MODE]: plan the open problem again (in MODE)"},
      {"wait", 0, 1, "wait [SECONDS]: until the trace stops growing (default 120 s)"},
      {"step", 0, 1, "step [N]: N events forward, back when negative (default 1)"},
      {"goto", 1, 1, "goto EVENT"},
      {"first", 0, 0, "first"},
      {"last", 0, 0, "last"},
      {"next", 1, 1, "next KIND: the next event of a kind (graph_revised, solution_improved, ...)"},
      {"prev", 1, 1, "prev KIND"},
      {"over", 0, 0, "over: step over"},
      {"into", 0, 0, "into: step into"},
      {"out", 0, 0, "out: step out"},
      {"break", 1, -1, "break SPEC: kind:graph_revised, node:412, node:412@3, cell:3,-7, f>25, eps<1.5, reroute_failed"},
      {"continue", 0, 0, "continue: run to the next breakpoint hit"},
      {"reverse", 0, 0, "reverse: run back to the previous breakpoint hit"},
      {"select", 2, 2, "select X Y: the node nearest the world point (m)"},
      {"select_node", 1, 1, "select_node ID"},
      {"toggle_layer", 1, 2, "toggle_layer KIND [on|off]"},
      {"layout", 1, 2, "layout side|overlay|only N"},
      {"key", 1, 1, "key KEYS: press a shortcut as docs/shortcuts.md writes it (R, Shift+R, F5, ...)"},
      {"resize", 2, 2, "resize WIDTH HEIGHT"},
      {"frames", 1, 1, "frames N: draw N frames"},
      {"screenshot", 1, 1, "screenshot PATH.png: the whole window"},
      {"dump", 1, 1, "dump PATH.json: what the windows show (selection, panels, node panel text)"},
      {"bookmark", 1, -1, "bookmark NAME"},
      {"compare", 1, 1, "compare MODE|TRACE: plan the problem in another mode, or open a second trace"},
      {"cycle", 1, 1, "cycle K: a recorded drive's cycle K, at the same event (clamped)"},
      {"export", 3, 3, "export PATH.png|PATH.svg WIDTH HEIGHT: the map view"},
      {"window", 2, 2, "window NAME on|off"},
      {"quit", 0, 0, "quit"},
  };
  return verbs;
}

namespace {

const ScriptVerb* findVerb(std::string_view name) {
  for (const auto& v : scriptVerbs()) {
    if (v.name == name) return &v;
  }
  return nullptr;
}

}  // namespace

Result<std::vector<ScriptCommand>> parseScript(std::string_view text) {
  std::vector<ScriptCommand> out;
  std::istringstream in{std::string(text)};
  std::string raw;
  int line = 0;
  while (std::getline(in, raw)) {
    ++line;
    if (const auto hash = raw.find('#'); hash != std::string::npos) raw.resize(hash);
    std::istringstream words(raw);
    ScriptCommand c;
    c.line = line;
    if (!(words >> c.verb)) continue;
    const ScriptVerb* v = findVerb(c.verb);
    if (v == nullptr) {
      std::string known;
      for (const auto& k : scriptVerbs()) known += (known.empty() ? "" : ", ") + std::string(k.name);
      return makeError(ErrorKind::Parse, "script line " + std::to_string(line) + ": unknown command '" + c.verb +
                                             "' (known: " + known + ")");
    }
    if (v->maxArgs < 0) {
      std::string rest;
      std::getline(words >> std::ws, rest);
      while (!rest.empty() && (rest.back() == ' ' || rest.back() == '\r')) rest.pop_back();
      if (!rest.empty()) c.args.push_back(rest);
    } else {
      std::string w;
      while (words >> w) c.args.push_back(w);
    }
    const int n = static_cast<int>(c.args.size());
    if (n < v->minArgs || (v->maxArgs >= 0 && n > v->maxArgs)) {
      return makeError(ErrorKind::Parse, "script line " + std::to_string(line) + ": usage: " + std::string(v->usage));
    }
    out.push_back(std::move(c));
  }
  return out;
}

Result<std::vector<ScriptCommand>> readScript(const std::string& path) {
  std::ifstream in(path);
  if (!in) return makeError(ErrorKind::Io, "cannot read script " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  auto r = parseScript(ss.str());
  if (!r) return makeError(r.error().kind, path + ": " + r.error().message);
  return r;
}

Result<double> scriptNumber(const ScriptCommand& c, std::size_t i) {
  if (i >= c.args.size()) return makeError(ErrorKind::Invalid, c.where() + ": missing a number");
  try {
    std::size_t used = 0;
    const double v = std::stod(c.args[i], &used);
    if (used != c.args[i].size() || !std::isfinite(v)) throw std::invalid_argument("");
    return v;
  } catch (const std::exception&) {
    return makeError(ErrorKind::Invalid, c.where() + ": '" + c.args[i] + "' is not a number");
  }
}

}  // namespace hyposcope::viewer
