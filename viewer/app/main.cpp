// hyposcope-viewer (also `hyposcope view`): the desktop debugger. docs/viewer.md.
#include <imgui.h>

#include <chrono>
#include <cstring>
#include <iostream>
#include <optional>
#include <string>

#include "backend.hpp"
#include "hyposcope/base/build_info.hpp"
#include "script_runner.hpp"
#include "viewer_app.hpp"

namespace {

constexpr const char* kUsage =
    "usage: hyposcope-viewer [TRACE | PROBLEM | DRIVE] [options]\n"
    "       hyposcope view [TRACE | PROBLEM | DRIVE] [options]\n"
    "\n"
    "The desktop debugger: step through a planner's search event by event. A trace file opens as\n"
    "it is; a problem file is planned in a worker thread and the search is shown while it grows; a\n"
    "recorded drive (hyposcope drive --out DIR: DIR or DIR/drive.json) opens cycle by cycle.\n"
    "\n"
    "options:\n"
    "  --mode M          plan a problem in M: sh, veh, peh, geh, gegrh (default: the problem's own)\n"
    "  --problem FILE    the problem of a trace whose metadata names none that can be found\n"
    "  --compare X       a second trace file, or a mode to plan the problem in, to compare with\n"
    "  --size WxH        window size (default 1600x900)\n"
    "  --script FILE     run the commands of FILE (docs/viewer.md, \"Scripts\"), then quit\n"
    "  --no-vsync        draw frames as fast as they come\n"
    "  --help            this text\n"
    "\n"
    "Keys: docs/shortcuts.md, or press ? in the viewer.\n";

struct Args {
  std::optional<std::string> file;
  std::optional<hyposcope::Mode> mode;
  std::optional<std::string> problem;
  std::optional<std::string> compare;
  std::optional<std::string> script;
  int width = 1600;
  int height = 900;
  bool vsync = true;
};

std::optional<Args> parse(int argc, char** argv, int& exitCode) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto value = [&]() -> std::optional<std::string> {
      if (i + 1 >= argc) return std::nullopt;
      return std::string(argv[++i]);
    };
    if (s == "--help" || s == "-h") {
      std::cout << kUsage;
      exitCode = 0;
      return std::nullopt;
    }
    std::optional<std::string> v;
    if (s == "--mode" || s == "--problem" || s == "--compare" || s == "--script" || s == "--size") {
      v = value();
      if (!v) {
        std::cerr << "hyposcope-viewer: " << s << " needs a value (see --help)\n";
        exitCode = 2;
        return std::nullopt;
      }
    }
    if (s == "--mode") {
      auto m = hyposcope::parseMode(*v);
      if (!m) {
        std::cerr << "hyposcope-viewer: " << m.error().message << "\n";
        exitCode = 2;
        return std::nullopt;
      }
      a.mode = *m;
    } else if (s == "--problem") {
      a.problem = v;
    } else if (s == "--compare") {
      a.compare = v;
    } else if (s == "--script") {
      a.script = v;
    } else if (s == "--size") {
      if (std::sscanf(v->c_str(), "%dx%d", &a.width, &a.height) != 2 || a.width < 64 || a.height < 64) {
        std::cerr << "hyposcope-viewer: --size wants WIDTHxHEIGHT, at least 64x64, not '" << *v << "'\n";
        exitCode = 2;
        return std::nullopt;
      }
    } else if (s == "--no-vsync") {
      a.vsync = false;
    } else if (!s.empty() && s[0] == '-') {
      std::cerr << "hyposcope-viewer: unknown option '" << s << "' (see --help)\n";
      exitCode = 2;
      return std::nullopt;
    } else if (!a.file) {
      a.file = s;
    } else {
      std::cerr << "hyposcope-viewer: one file at a time ('" << *a.file << "' and '" << s << "')\n";
      exitCode = 2;
      return std::nullopt;
    }
  }
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hyposcope;
  using namespace hyposcope::viewer;
  int exitCode = 0;
  const auto args = parse(argc, argv, exitCode);
  if (!args) return exitCode;

  std::optional<ScriptRunner> script;
  if (args->script) {
    auto commands = readScript(*args->script);
    if (!commands) {
      std::cerr << "hyposcope-viewer: " << commands.error().message << "\n";
      return 2;
    }
    script.emplace(std::move(*commands));
  }
  auto backend = Backend::create({args->width, args->height, "hyposcope viewer", args->vsync && !script});
  if (!backend) {
    std::cerr << "hyposcope-viewer: " << backend.error().message << "\n";
    return 3;
  }
  auto renderer = render::Renderer::create();
  if (!renderer) {
    std::cerr << "hyposcope-viewer: cannot create the renderer: " << renderer.error().message << "\n";
    return 3;
  }
  ViewerDocument doc;
  ViewerApp app(doc, *renderer);
  app.map.adaptive = !script;  // a script's screenshots show the full scene at full size
  doc.inform(Message::Level::Info, buildInfoString() + ", " + backend->glDescription());
  if (args->file) doc.open(*args->file, args->mode, args->problem);
  if (args->compare) {
    if (const auto m = parseMode(*args->compare)) {
      doc.planCompare(*m);
    } else {
      doc.openCompareTrace(*args->compare);
    }
  }

  auto last = std::chrono::steady_clock::now();
  std::string title;
  while (!backend->shouldClose() && !app.quitRequested) {
    const auto now = std::chrono::steady_clock::now();
    const double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    for (const auto& p : backend->takeDroppedPaths()) doc.open(p, args->mode);
    doc.tick(dt);
    if (script && !script->beforeFrame(app, *backend)) break;
    if (doc.title() != title) backend->setTitle(title = doc.title());
    const bool busy = script || doc.playback.playing() || (doc.session() && doc.session()->status().growing);
    backend->frame(busy ? 0.0 : 0.05, [&] {
      const ImVec2 d = ImGui::GetIO().DisplaySize;
      app.buildFrame(d.x, d.y);
    }, [&] {
      if (script) script->afterRender(app, *backend);
    });
  }
  if (script && script->failures() > 0) {
    std::cerr << "hyposcope-viewer: " << script->failures() << " script command(s) failed\n";
    return 1;
  }
  return 0;
}
