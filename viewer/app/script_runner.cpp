#include "script_runner.hpp"

#include <fstream>
#include <iostream>

namespace hyposcope::viewer {
namespace {

// Frames drawn after a change before it is captured: ImGui sizes new windows on their first frame.
constexpr int kSettleFrames = 3;

std::optional<Mode> modeArg(const ScriptCommand& c, std::size_t i) {
  if (i >= c.args.size()) return std::nullopt;
  auto m = parseMode(c.args[i]);
  return m ? std::optional<Mode>(*m) : std::nullopt;
}

}  // namespace

void ScriptRunner::fail(ViewerApp& app, const ScriptCommand& c, const std::string& why) {
  ++failures_;
  const std::string text = "script " + c.where() + ": " + why;
  std::cerr << text << "\n";
  app.doc.inform(Message::Level::Error, text);
}

bool ScriptRunner::beforeFrame(ViewerApp& app, Backend& backend) {
  if (done_) return false;
  if (framesToWait_ > 0) {
    --framesToWait_;
    return true;
  }
  if (pendingCapture_) return true;  // taken in afterRender of this frame
  if (waitUntil_) {
    const DebugSession* s = app.doc.session();
    if (s != nullptr && s->status().growing && std::chrono::steady_clock::now() < *waitUntil_) return true;
    waitUntil_.reset();
  }
  if (resizeTo_) {
    const auto fb = backend.framebufferSize();
    if ((fb.width != resizeTo_->first || fb.height != resizeTo_->second) && ++resizeFrames_ < 120) return true;
    resizeTo_.reset();
    framesToWait_ = kSettleFrames;
    return true;
  }
  while (next_ < commands_.size()) {
    const ScriptCommand& c = commands_[next_++];
    run(c, app, backend);
    if (framesToWait_ > 0 || pendingCapture_ || waitUntil_ || resizeTo_ || done_) return !done_;
  }
  done_ = true;
  return false;
}

void ScriptRunner::afterRender(ViewerApp& app, Backend& backend) {
  if (!pendingCapture_ || framesToWait_ > 0) return;
  const ScriptCommand c = *pendingCapture_;
  pendingCapture_.reset();
  if (c.verb == "screenshot") {
    if (auto r = writePngFile(backend.readBackBuffer(), c.args[0]); !r) fail(app, c, r.error().message);
  } else {
    nlohmann::json j = app.dump();
    const auto fb = backend.framebufferSize();
    j["window"] = {fb.width, fb.height};
    j["script_failures"] = failures_;
    std::ofstream out(c.args[0]);
    out << j.dump(2) << "\n";
    if (!out) fail(app, c, "cannot write " + c.args[0]);
  }
}

void ScriptRunner::run(const ScriptCommand& c, ViewerApp& app, Backend& backend) {
  ViewerDocument& doc = app.doc;
  const std::string& v = c.verb;
  auto number = [&](std::size_t i) -> std::optional<double> {
    auto n = scriptNumber(c, i);
    if (!n) {
      fail(app, c, n.error().message);
      return std::nullopt;
    }
    return *n;
  };
  auto moved = [&](bool ok) {
    if (!ok) fail(app, c, doc.status);
    framesToWait_ = 1;
  };
  if (v == "open") {
    if (!doc.open(c.args[0], modeArg(c, 1))) fail(app, c, doc.messages().empty() ? "cannot open" : doc.messages().back().text);
  } else if (v == "plan") {
    if (!doc.replan(modeArg(c, 0))) fail(app, c, doc.messages().back().text);
  } else if (v == "wait") {
    const double s = c.args.empty() ? 120.0 : number(0).value_or(120.0);
    waitUntil_ = std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long long>(s * 1000));
  } else if (v == "step") {
    const double n = c.args.empty() ? 1.0 : number(0).value_or(0.0);
    const std::uint64_t k = doc.current();
    doc.moveTo(n >= 0 ? k + static_cast<std::uint64_t>(n) : k - std::min<std::uint64_t>(k, static_cast<std::uint64_t>(-n)));
    framesToWait_ = 1;
  } else if (v == "goto") {
    const auto k = parseEventNumber(c.args[0], doc.session() ? doc.session()->size() : 0);
    if (!k) fail(app, c, k.error().message); else doc.moveTo(*k);
  } else if (v == "first" || v == "last") {
    moved(doc.apply(v == "first" ? Move::First : Move::Last));
  } else if (v == "next" || v == "prev") {
    const auto kind = parseEventKind(c.args[0]);
    if (!kind) return fail(app, c, "unknown event kind '" + c.args[0] + "'");
    doc.chosenKind = *kind;
    moved(doc.apply(v == "next" ? Move::NextOfKind : Move::PreviousOfKind));
  } else if (v == "over" || v == "into" || v == "out") {
    moved(doc.apply(v == "over" ? Move::StepOver : v == "into" ? Move::StepInto : Move::StepOut));
  } else if (v == "break") {
    if (!doc.addBreakpoint(c.args[0])) fail(app, c, doc.messages().back().text);
  } else if (v == "continue" || v == "reverse") {
    moved(doc.apply(v == "continue" ? Move::NextBreakpoint : Move::PreviousBreakpoint));
  } else if (v == "select") {
    const auto x = number(0), y = number(1);
    if (x && y && !doc.selectAt({*x, *y}, 3.0)) fail(app, c, "no node near (" + c.args[0] + ", " + c.args[1] + ")");
    framesToWait_ = 1;
  } else if (v == "select_node") {
    const auto n = number(0);
    if (n) doc.select(static_cast<NodeId>(*n), 0);
  } else if (v == "toggle_layer") {
    const auto i = traceLayerKindIndex(c.args[0]);
    if (!i && c.args[0] != "legend") return fail(app, c, "unknown layer '" + c.args[0] + "'");
    const bool now = i ? doc.layers.shown[*i] : doc.layers.legend;
    const bool on = c.args.size() > 1 ? c.args[1] == "on" : !now;
    doc.layers.set(c.args[0], on);
    framesToWait_ = 1;
  } else if (v == "layout") {
    if (c.args[0] == "overlay") doc.arrangement = {true, std::nullopt};
    else if (c.args[0] == "side") doc.arrangement = {};
    else if (c.args[0] == "only" && c.args.size() > 1) doc.arrangement = {false, static_cast<std::uint32_t>(number(1).value_or(1) - 1)};
    else fail(app, c, "expected side, overlay or only N");
  } else if (v == "key") {
    bool found = false;
    for (const Shortcut& s : shortcuts()) {
      std::string keys(s.keys);
      for (auto [from, to] : {std::pair{"→", "Right"}, {"←", "Left"}, {"↑", "Up"}, {"↓", "Down"}}) {
        if (const auto at = keys.find(from); at != std::string::npos) keys.replace(at, std::string(from).size(), to);
      }
      if (keys == c.args[0] || s.keys == c.args[0]) {
        doc.perform(s.action);
        found = true;
        break;
      }
    }
    if (!found) fail(app, c, "no shortcut '" + c.args[0] + "' (see docs/shortcuts.md)");
    framesToWait_ = 1;
  } else if (v == "resize") {
    const auto w = number(0), h = number(1);
    if (!w || !h || *w < 64 || *h < 64) return fail(app, c, "expected a size of at least 64 x 64");
    backend.setSize(static_cast<int>(*w), static_cast<int>(*h));
    resizeTo_ = std::pair{static_cast<int>(*w), static_cast<int>(*h)};
    resizeFrames_ = 0;
  } else if (v == "frames") {
    framesToWait_ = static_cast<int>(std::max(0.0, number(0).value_or(1)));
  } else if (v == "screenshot" || v == "dump") {
    pendingCapture_ = c;
    framesToWait_ = kSettleFrames;
  } else if (v == "bookmark") {
    if (!doc.setBookmark(c.args[0])) fail(app, c, doc.messages().back().text);
  } else if (v == "cycle") {
    const auto k = number(0);
    if (!k || *k < 0 || !doc.selectCycle(static_cast<std::size_t>(*k))) {
      return fail(app, c, doc.drive() ? doc.status + (doc.messages().empty() ? "" : "; " + doc.messages().back().text)
                                      : "no drive is open (open DIR/drive.json first)");
    }
    doc.state.windows.drive = true;
  } else if (v == "compare") {
    const bool ok = parseMode(c.args[0]) ? doc.planCompare(*parseMode(c.args[0])) : doc.openCompareTrace(c.args[0]);
    if (!ok) fail(app, c, doc.messages().back().text);
    doc.state.windows.compare = true;
  } else if (v == "export") {
    const auto w = number(1), h = number(2);
    if (w && h) {
      if (auto r = app.exportView(c.args[0], static_cast<int>(*w), static_cast<int>(*h)); !r) fail(app, c, r.error().message);
    }
  } else if (v == "window") {
    auto& f = doc.state.windows;
    const bool on = c.args[1] == "on";
    const std::string& n = c.args[0];
    bool* flag = n == "compare" ? &f.compare : n == "parameters" ? &f.parameters : n == "help" ? &f.help
               : n == "export" ? &f.exportView : n == "open" ? &f.openFile : n == "events" ? &f.events
               : n == "map" ? &f.map : n == "drive" ? &f.drive : nullptr;
    if (flag == nullptr) return fail(app, c, "unknown window '" + n + "'");
    *flag = on;
    framesToWait_ = 1;
  } else if (v == "quit") {
    done_ = true;
  }
}

}  // namespace hyposcope::viewer
