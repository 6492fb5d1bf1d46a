// The real viewer in a real window under Xvfb, driven by a script: open a trace, step, run to the
// next graph revision, set a breakpoint and run to it, select a node, toggle layers, switch to
// overlay, resize, plan live, screenshot and dump at each step, quit. The checks read the
// screenshots' pixels and the dumps (what the windows drew), against answers computed here from
// the same trace. Skipped, saying why, only when no X server can be started.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "hyposcope/session/debug_session.hpp"
#include "hyposcope/world/png_codec.hpp"
#include "viewer_fixtures.hpp"

namespace hyposcope::viewer {
namespace {

const std::filesystem::path kSource = HYPOSCOPE_SOURCE_DIR;
const std::filesystem::path kDemo = kSource / "datasets/demo/demo-d00_c04.json";

struct CommandRun {
  int status = -1;
  std::string output;
};

CommandRun runCommand(const std::string& cmd) {
  CommandRun r;
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p) != nullptr) r.output += buf;
  const int s = ::pclose(p);
  r.status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  return r;
}

RgbaImage png(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), {}};
  auto img = decodePng(bytes, p.string());
  EXPECT_TRUE(img.ok()) << p;
  return img ? *img : RgbaImage{};
}

nlohmann::json json(const std::filesystem::path& p) {
  std::ifstream in(p);
  EXPECT_TRUE(in.good()) << p;
  return nlohmann::json::parse(in, nullptr, false);
}

// Pixels inside the dumped panels' map areas for which `pred` holds.
template <class Pred>
std::size_t countInPanels(const RgbaImage& img, const nlohmann::json& dump, Pred pred) {
  std::size_t n = 0;
  for (const auto& p : dump["panels"]) {
    const int x0 = static_cast<int>(p["x"].get<double>()), y0 = static_cast<int>(p["y"].get<double>());
    const int x1 = x0 + static_cast<int>(p["width"].get<double>()), y1 = y0 + static_cast<int>(p["height"].get<double>());
    for (int y = std::max(0, y0); y < std::min(img.height, y1); ++y) {
      for (int x = std::max(0, x0); x < std::min(img.width, x1); ++x) {
        const std::uint8_t* px = &img.pixels[(static_cast<std::size_t>(y) * img.width + x) * 4];
        n += pred(px[0], px[1], px[2]);
      }
    }
  }
  return n;
}

bool near(int a, int b, int tol = 12) { return std::abs(a - b) <= tol; }

// Under AddressSanitizer the viewer process reports leaks inside the GL driver, which is
// unloaded before the report so that they cannot be suppressed by name (tools/sanitizers/); the
// viewer's own logic is leak-checked by its unit tests.
#if defined(__SANITIZE_ADDRESS__)
const std::string kLeakOptions = "ASAN_OPTIONS=${ASAN_OPTIONS}:detect_leaks=0 ";
#else
const std::string kLeakOptions;
#endif

class ViewerScript : public ::testing::Test {
 protected:
  void SetUp() override {
    if (runCommand("command -v xvfb-run").status != 0) GTEST_SKIP() << "xvfb-run is not installed (Debian package xvfb; make deps)";
    const CommandRun probe = runCommand("xvfb-run -a -s '-screen 0 640x480x24' true");
    if (probe.status != 0) GTEST_SKIP() << "no X server could be started under xvfb-run: " << probe.output;
    dir = testing::viewerTempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override {
    if (!dir.empty() && !HasFailure()) std::filesystem::remove_all(dir);
  }
  std::filesystem::path dir;
};

TEST_F(ViewerScript, DrivesTheRealViewerUnderXvfb) {
  // The trace the script opens, recorded here so the expected answers come from it.
  const auto tracePath = dir / "gegrh.hpstrace";
  {
    Problem p = readProblem(kDemo).value();
    p.planner.mode = Mode::GEGRH;
    SessionPlanOptions options;
    options.traceFile = tracePath;
    auto s = DebugSession::plan(p, options);
    ASSERT_TRUE(s.ok()) << s.error().message;
    s->wait();
  }
  DebugSession session = DebugSession::openFile(tracePath).value();
  ASSERT_NE(session.problem(), nullptr);
  ASSERT_EQ(session.hypothesisCount(), 3u);
  const auto revision = session.next(EventKind::GraphRevised, 10);
  ASSERT_TRUE(revision) << "the demo's GEGRH search revises its graph";
  const auto& sol = session.trace().finalSolution()->path;
  const NodeId chosen = sol[sol.size() / 2];
  const Point2 at = session.sceneSource()->position(*session.replay().createdNodeState(chosen));
  const std::uint64_t last = session.size() - 1;
  const auto touching = session.nextTouchingNode(0, chosen);
  ASSERT_TRUE(touching);
  // Several nodes share a lattice position (headings, speeds): the pick is the session's nearest.
  const auto picked = session.nodeNear(last, at, {.context = 0, .maxDistance = 3.0, .reachedOnly = true});
  ASSERT_TRUE(picked);

  std::ofstream(dir / "run.script") << "open " << tracePath.string() << "\n"
                                    << "last\n"
                                    << "dump " << (dir / "last.json").string() << "\n"
                                    << "screenshot " << (dir / "last.png").string() << "\n"
                                    << "first\nstep 10\n"
                                    << "screenshot " << (dir / "early.png").string() << "\n"
                                    << "dump " << (dir / "early.json").string() << "\n"
                                    << "next graph_revised\n"
                                    << "dump " << (dir / "revision.json").string() << "\n"
                                    << "break node:" << chosen << "\nfirst\ncontinue\n"
                                    << "dump " << (dir / "break.json").string() << "\n"
                                    << "last\nselect " << at.x << " " << at.y << "\n"
                                    << "dump " << (dir / "selected.json").string() << "\n"
                                    << "screenshot " << (dir / "selected.png").string() << "\n"
                                    << "toggle_layer maps off\n"
                                    << "screenshot " << (dir / "expansions_on.png").string() << "\n"
                                    << "toggle_layer expansions off\n"
                                    << "screenshot " << (dir / "expansions_off.png").string() << "\n"
                                    << "dump " << (dir / "expansions_off.json").string() << "\n"
                                    << "toggle_layer maps on\ntoggle_layer expansions on\n"
                                    << "layout overlay\n"
                                    << "dump " << (dir / "overlay.json").string() << "\n"
                                    << "layout side\nresize 1200 760\n"
                                    << "dump " << (dir / "resized.json").string() << "\n"
                                    << "screenshot " << (dir / "resized.png").string() << "\n"
                                    << "plan gegrh\nwait 60\nlast\n"
                                    << "dump " << (dir / "planned.json").string() << "\n"
                                    << "screenshot " << (dir / "planned.png").string() << "\n"
                                    << "quit\n";
  const std::string cmd = "cd " + dir.string() + " && XDG_CONFIG_HOME=" + dir.string() +
                          " " + kLeakOptions + "timeout 300 xvfb-run -a -s '-screen 0 1920x1080x24' " + HYPOSCOPE_VIEWER +
                          " --size 1600x900 --script " + (dir / "run.script").string();
  const CommandRun run = runCommand(cmd);
  ASSERT_EQ(run.status, 0) << run.output;

  const Palette pal = Palette::paper();
  auto solutionGreen = [&](int r, int g, int b) { return near(r, pal.solution.r) && near(g, pal.solution.g) && near(b, pal.solution.b); };

  // At the last event: three panels side by side (three maps), the solution drawn in its colour.
  const auto lastDump = json(dir / "last.json");
  EXPECT_EQ(lastDump["event"], last);
  ASSERT_EQ(lastDump["panels"].size(), 3u);
  const RgbaImage lastPng = png(dir / "last.png");
  EXPECT_EQ(lastPng.width, 1600);
  EXPECT_EQ(lastPng.height, 900);
  const std::size_t greenLast = countInPanels(lastPng, lastDump, solutionGreen);
  EXPECT_GT(greenLast, 150u);
  // Each panel shows a map: mostly light pixels (free cells), unlike the dark ImGui background.
  for (std::size_t p = 0; p < 3; ++p) {
    nlohmann::json one = lastDump;
    one["panels"] = nlohmann::json::array({lastDump["panels"][p]});
    const std::size_t light = countInPanels(lastPng, one, [](int r, int g, int b) { return r > 200 && g > 200 && b > 200; });
    const double area = one["panels"][0]["width"].get<double>() * one["panels"][0]["height"].get<double>();
    EXPECT_GT(light, 0.3 * area) << "panel " << p;
  }
  // Event 10: no solution yet, so (almost) none of its colour.
  const auto earlyDump = json(dir / "early.json");
  EXPECT_EQ(earlyDump["event"], 10);
  EXPECT_LT(countInPanels(png(dir / "early.png"), earlyDump, solutionGreen), greenLast / 10);

  EXPECT_EQ(json(dir / "revision.json")["event"], *revision);
  EXPECT_EQ(json(dir / "revision.json")["event_kind"], "graph_revised");
  const auto breakDump = json(dir / "break.json");
  EXPECT_EQ(breakDump["event"], *touching);
  EXPECT_EQ(breakDump["breakpoints"][0], "node:" + std::to_string(chosen));

  // The node clicked: selected, its panel names it, and it is drawn in the selection colour.
  const auto sel = json(dir / "selected.json");
  EXPECT_EQ(sel["selection"]["node"], *picked);
  ASSERT_FALSE(sel["node_panel"].empty());
  EXPECT_EQ(sel["node_panel"][0], "node " + std::to_string(*picked));
  const RgbaImage selPng = png(dir / "selected.png");
  const std::size_t orange = countInPanels(selPng, sel, [](int r, int g, int b) { return near(r, 255) && near(g, 140) && b < 40; });
  EXPECT_GT(orange, 20u) << "the selected node's marker and chain";

  // Expansions toggled off (maps hidden, so the tree's dark lines stand alone): they disappear.
  const auto offDump = json(dir / "expansions_off.json");
  EXPECT_EQ(offDump["layers_hidden"], nlohmann::json::array({"maps", "expansions"}));
  auto dark = [](const std::uint8_t* p) { return p[0] < 120 && p[1] < 120 && p[2] < 120; };
  const RgbaImage on = png(dir / "expansions_on.png"), off = png(dir / "expansions_off.png");
  ASSERT_EQ(on.pixels.size(), off.pixels.size());
  std::size_t darkOn = 0, vanished = 0, appeared = 0;
  for (const auto& p : offDump["panels"]) {
    const int x0 = static_cast<int>(p["x"].get<double>()), y0 = static_cast<int>(p["y"].get<double>());
    const int x1 = x0 + static_cast<int>(p["width"].get<double>()), y1 = y0 + static_cast<int>(p["height"].get<double>());
    for (int y = std::max(0, y0); y < std::min(on.height, y1); ++y) {
      for (int x = std::max(0, x0); x < std::min(on.width, x1); ++x) {
        const std::size_t i = (static_cast<std::size_t>(y) * on.width + x) * 4;
        const bool a = dark(&on.pixels[i]), b = dark(&off.pixels[i]);
        darkOn += a;
        vanished += a && !b;
        appeared += !a && b;
      }
    }
  }
  EXPECT_GT(darkOn, 5000u);
  // Most dark pixels were the tree's; the rest (markers' outlines, labels, scale bar) stay.
  EXPECT_GT(vanished, darkOn / 2) << "dark " << darkOn << " vanished " << vanished;
  EXPECT_LT(appeared, darkOn / 50) << "appeared " << appeared;

  EXPECT_EQ(json(dir / "overlay.json")["panels"].size(), 1u);
  const auto resized = json(dir / "resized.json");
  EXPECT_EQ(resized["window"], nlohmann::json::array({1200, 760}));
  EXPECT_EQ(png(dir / "resized.png").width, 1200);
  EXPECT_EQ(resized["panels"].size(), 3u);

  // Planned live in the window: a GEGRH trace of its own, to the end, its solution drawn.
  const auto planned = json(dir / "planned.json");
  EXPECT_EQ(planned["mode"], "gegrh");
  EXPECT_EQ(planned["growing"], false);
  EXPECT_GT(planned["events"].get<std::uint64_t>(), 100u);
  EXPECT_GT(countInPanels(png(dir / "planned.png"), planned, solutionGreen), 150u);
  EXPECT_EQ(planned["script_failures"], 0);
}

TEST_F(ViewerScript, BadInputIsAMessageInTheWindowNotACrash) {
  std::ofstream(dir / "garbage.hpstrace") << "HPSTRACE but nothing after";
  std::ofstream(dir / "broken.json") << "{\"format\": ";
  std::ofstream(dir / "bad.script") << "open " << (dir / "garbage.hpstrace").string() << "\n"
                                    << "open " << (dir / "broken.json").string() << "\n"
                                    << "open " << (kSource / "tests/data/traces/trace_v3.hpstrace").string() << "\n"
                                    << "last\n"
                                    << "dump " << (dir / "after.json").string() << "\n"
                                    << "screenshot " << (dir / "after.png").string() << "\n"
                                    << "quit\n";
  const std::string cmd = "cd " + dir.string() + " && XDG_CONFIG_HOME=" + dir.string() +
                          " " + kLeakOptions + "timeout 120 xvfb-run -a -s '-screen 0 1920x1080x24' " + HYPOSCOPE_VIEWER +
                          " --size 1280x720 --script " + (dir / "bad.script").string();
  const CommandRun run = runCommand(cmd);
  EXPECT_EQ(run.status, 1) << "two opens failed: the script says so in its exit code\n" << run.output;
  EXPECT_NE(run.output.find("garbage.hpstrace"), std::string::npos) << run.output;
  const auto after = json(dir / "after.json");
  EXPECT_EQ(after["open"], true);
  EXPECT_GT(after["events"].get<std::uint64_t>(), 0u);
  std::string all;
  for (const auto& m : after["messages"]) all += m.get<std::string>() + "\n";
  EXPECT_NE(all.find("cannot open trace"), std::string::npos) << all;
  EXPECT_NE(all.find("cannot read problem"), std::string::npos) << all;
  EXPECT_EQ(png(dir / "after.png").width, 1280);
}

TEST_F(ViewerScript, StepsThroughARecordedDriveByCycleAndByEvent) {
  const CommandRun rec = runCommand(std::string("\"") + HYPOSCOPE_CLI + "\" drive " +
                                    (kSource / "tests/data/drives/block.json").string() +
                                    " --mode gegrh --hypotheses 2 --quiet --out " + (dir / "drive").string());
  ASSERT_TRUE(rec.status == 0 || rec.status == 3) << rec.output;
  std::ofstream(dir / "drive.script") << "open " << (dir / "drive").string() << "\n"
                                      << "goto 40\n"
                                      << "cycle 2\n"
                                      << "dump " << (dir / "c2.json").string() << "\n"
                                      << "screenshot " << (dir / "c2.png").string() << "\n"
                                      << "key ]\n"
                                      << "dump " << (dir / "c3.json").string() << "\n"
                                      << "cycle 99999\n"
                                      << "quit\n";
  const std::string cmd = "cd " + dir.string() + " && XDG_CONFIG_HOME=" + dir.string() +
                          " " + kLeakOptions + "timeout 120 xvfb-run -a -s '-screen 0 1920x1080x24' " + HYPOSCOPE_VIEWER +
                          " --size 1600x900 --script " + (dir / "drive.script").string();
  const CommandRun run = runCommand(cmd);
  EXPECT_EQ(run.status, 1) << "only 'cycle 99999' fails\n" << run.output;
  const auto c2 = json(dir / "c2.json");
  EXPECT_EQ(c2["cycle"], 2);
  EXPECT_GE(c2["cycles"].get<int>(), 4);
  EXPECT_NE(c2["source"].get<std::string>().find("cycle 2 of"), std::string::npos) << c2["source"];
  const auto events = c2["events"].get<std::uint64_t>();
  ASSERT_GT(events, 0u);
  EXPECT_EQ(c2["event"].get<std::uint64_t>(), std::min<std::uint64_t>(40, events - 1)) << "the event carried over";
  EXPECT_EQ(c2["drive_error"], "");
  EXPECT_EQ(c2["mode"], "gegrh");
  const auto c3 = json(dir / "c3.json");
  EXPECT_EQ(c3["cycle"], 3) << "] is the next cycle";
  EXPECT_EQ(c3["script_failures"], 0);
  // The Drive window's playback draws the cycle's plan in the multi-hypothesis colour.
  const RgbaImage shot = png(dir / "c2.png");
  const Rgba plan = Palette::paper().multiHypothesis;
  std::size_t planPixels = 0;
  for (std::size_t i = 0; i + 3 < shot.pixels.size(); i += 4) {
    planPixels += std::abs(shot.pixels[i] - plan.r) < 12 && std::abs(shot.pixels[i + 1] - plan.g) < 12 &&
                  std::abs(shot.pixels[i + 2] - plan.b) < 12;
  }
  EXPECT_GT(planPixels, 200u) << "more than the legend's swatch: the plan across the map";
}

}  // namespace
}  // namespace hyposcope::viewer
