// buildScene from replayed trace states: layer counts equal the state's own counts, geometry lies
// where the search was, options select layers and panels, and bad names are refused.
#include <gtest/gtest.h>

#include <cmath>

#include "hyposcope/trace/trace_metadata.hpp"
#include "hyposcope/scene/trace_scene.hpp"
#include "planner_fixtures.hpp"

namespace hyposcope {
namespace {

using testing::randomProblem;

struct Planned {
  Problem problem;
  Trace trace;
};

Planned plan(Mode mode, std::uint64_t seed, std::size_t hyps) {
  Problem p = randomProblem(seed, hyps);
  p.planner.mode = mode;
  p.planner.rerouteMaxExpansions = 2000;
  RecordingSink sink;
  (void)makePlanner(mode)->solve(p, StopCondition::none(), &sink);
  Trace t = Trace::fromEvents(traceMetadata(p), sink.take());
  return {std::move(p), std::move(t)};
}

const Layer* layerIn(const Panel& p, const std::string& name) {
  for (const auto& l : p.layers) {
    if (l.name == name) return &l;
  }
  return nullptr;
}

TEST(TraceScene, LayerCountsEqualTheReplayedState) {
  const Planned pl = plan(Mode::GEGRH, 12, 3);
  Replay replay(pl.trace);
  auto source = SceneSource::fromProblem(pl.problem);
  ASSERT_TRUE(source.ok()) << source.error().message;
  for (std::uint64_t k : {pl.trace.size() / 4, pl.trace.size() / 2, pl.trace.size() - 1}) {
    auto s = replay.stateAt(k).value();
    auto scene = buildScene(s, *source);
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    ASSERT_EQ(scene->panels.size(), 3u) << "GEGRH with 3 maps: one panel per hypothesis";
    std::size_t tree = 0;
    for (NodeId id = 0; id < s.nodeCount(0); ++id) {
      const ReplayNode n = s.node(id);
      tree += n.parent != kNoNode && !n.candidate && n.status != ReplayStatus::Removed && n.status != ReplayStatus::Invalid;
    }
    const auto counts = s.statusCounts(0);
    for (const Panel& panel : scene->panels) {
      const auto& exp = std::get<PolylineLayer>(layerIn(panel, "expansions")->content);
      EXPECT_EQ(exp.polylineCount(), tree) << "step " << k;
      EXPECT_EQ(std::get<PointLayer>(layerIn(panel, "open")->content).markers.size(), counts[1]);
      EXPECT_EQ(std::get<PointLayer>(layerIn(panel, "revised")->content).markers.size(), counts[4]);
      EXPECT_EQ(std::get<PointLayer>(layerIn(panel, "invalid")->content).markers.size(), counts[5]);
      // Every expanded edge lies on the map (the lattice never leaves it).
      const Bounds2 b = pl.problem.world.at(0).worldBounds();
      for (const Point2& q : exp.points()) {
        ASSERT_TRUE(q.x >= b.minX - 0.5 && q.x <= b.maxX + 0.5 && q.y >= b.minY - 0.5 && q.y <= b.maxY + 0.5)
            << q.x << ", " << q.y;
      }
      // Edges are curves: primitives longer than a sample spacing carry inner points.
      EXPECT_GT(exp.points().size(), 2 * exp.polylineCount());
    }
  }
}

TEST(TraceScene, SolutionRunsFromStartToGoal) {
  for (Mode m : {Mode::SH, Mode::VEH, Mode::GEH, Mode::GEGRH}) {
    const Planned pl = plan(m, 12, 2);
    Replay replay(pl.trace);
    auto source = SceneSource::fromProblem(pl.problem).value();
    auto s = replay.stateAt(pl.trace.size() - 1).value();
    ASSERT_NE(s.bestSolution(), nullptr) << modeName(m);
    const auto line = solutionPolyline(s, source);
    ASSERT_GE(line.size(), 2u) << modeName(m);
    EXPECT_LT(std::hypot(line.front().x - pl.problem.start.x, line.front().y - pl.problem.start.y), 1.0) << modeName(m);
    EXPECT_LT(std::hypot(line.back().x - pl.problem.goal.x, line.back().y - pl.problem.goal.y),
              pl.problem.goal.positionTolerance + 0.75)
        << modeName(m);
    for (std::size_t i = 1; i < line.size(); ++i) {
      EXPECT_LT(std::hypot(line[i].x - line[i - 1].x, line[i].y - line[i - 1].y), 1.6) << modeName(m) << " jump at " << i;
    }
    // Multi-hypothesis modes follow the primary trajectory; the SolveResult's trajectory is the truth.
    const SolveResult r = makePlanner(m)->solve(pl.problem, StopCondition::none(), nullptr);
    ASSERT_FALSE(r.trajectory.empty());
    EXPECT_LT(std::hypot(line.back().x - r.trajectory.back().x, line.back().y - r.trajectory.back().y), 0.3) << modeName(m);
  }
}

TEST(TraceScene, OptionsChooseLayersAndPanels) {
  const Planned pl = plan(Mode::GEGRH, 13, 3);
  Replay replay(pl.trace);
  auto source = SceneSource::fromProblem(pl.problem).value();
  auto s = replay.stateAt(pl.trace.size() - 1).value();
  TraceViewOptions o;
  o.layers = {"maps", "solution"};
  o.panels = parsePanels("0+1+2", 3).value();
  auto scene = buildScene(s, source, o).value();
  ASSERT_EQ(scene.panels.size(), 1u);
  std::size_t maps = 0;
  for (const auto& l : scene.panels[0].layers) {
    EXPECT_TRUE(l.name == "maps" || l.name == "solution") << l.name;
    maps += l.name == "maps";
  }
  EXPECT_EQ(maps, 3u) << "one grey map and two tinted overlays";
  EXPECT_FALSE(scene.panels[0].scaleBar);
  EXPECT_FALSE(scene.legend.visible);

  EXPECT_EQ(parsePanels("primary,secondary", 3).value().size(), 2u);
  EXPECT_EQ(parsePanels("overlay", 3).value()[0].hypotheses.size(), 3u);
  auto tooMany = parsePanels("0,5", 3);
  ASSERT_FALSE(tooMany.ok());
  EXPECT_NE(tooMany.error().message.find("has 3"), std::string::npos) << tooMany.error().message;
  EXPECT_FALSE(parsePanels("primary,bogus", 3).ok());
  o.layers = {"solution", "expanshuns"};
  auto bad = buildScene(s, source, o);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("expanshuns"), std::string::npos);
  EXPECT_NE(bad.error().message.find("expansions"), std::string::npos) << "the known names are listed";

  // SH shows the primary only; the suggested size follows the panel aspect.
  const Planned sh = plan(Mode::SH, 13, 3);
  Replay rsh(sh.trace);
  const TraceState shState = rsh.stateAt(sh.trace.size() - 1).value();
  auto shScene = buildScene(shState, source).value();
  EXPECT_EQ(shScene.panels.size(), 1u);
  // By default the panel frames the search: start, goal and every reached node lie inside.
  ASSERT_TRUE(shScene.panels[0].region.has_value());
  const Bounds2 r = *shScene.panels[0].region;
  EXPECT_TRUE(r.contains(sh.problem.start.x, sh.problem.start.y));
  EXPECT_TRUE(r.contains(sh.problem.goal.x, sh.problem.goal.y));
  for (const Point2& q : std::get<PolylineLayer>(shScene.panels[0].findLayer("expansions")->content).points()) {
    ASSERT_TRUE(r.contains(q.x, q.y)) << q.x << ", " << q.y;
  }
  TraceViewOptions whole;
  whole.region = sh.problem.world.at(0).worldBounds();
  shScene = buildScene(shState, source, whole).value();
  const auto [w, h] = suggestedImageSize(shScene, 1000);
  EXPECT_EQ(w, 1000);
  EXPECT_NEAR(static_cast<double>(h), (1000 - 16) * 16.0 / 24.0 + 16 + 18, 3.0) << "24 m x 16 m maps";
}

TEST(TraceScene, ProblemForTraceChecksTheMaps) {
  const std::string file = std::string(HYPOSCOPE_SOURCE_DIR) + "/datasets/demo/demo-d00_c02.json";
  Problem p = readProblem(file).value();
  nlohmann::json meta = traceMetadata(p);
  Trace noFile = Trace::fromEvents(meta, {});
  auto missing = problemForTrace(noFile);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("--problem"), std::string::npos);
  meta["problem"]["file"] = file;
  auto ok = problemForTrace(Trace::fromEvents(meta, {}));
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  EXPECT_EQ(ok->world.size(), p.world.size());
  meta["maps"][1]["hash"] = "fnv1a64:0000000000000000";
  auto changed = problemForTrace(Trace::fromEvents(meta, {}));
  ASSERT_FALSE(changed.ok());
  EXPECT_NE(changed.error().message.find(p.mapPaths[1]), std::string::npos) << changed.error().message;
  // An explicit problem file wins over the recorded one.
  meta["problem"]["file"] = "/nonexistent/problem.json";
  meta["maps"][1]["hash"] = costMapContentHashString(p.world.at(1));
  EXPECT_FALSE(problemForTrace(Trace::fromEvents(meta, {})).ok());
  EXPECT_TRUE(problemForTrace(Trace::fromEvents(meta, {}), std::filesystem::path(file)).ok());
}

}  // namespace
}  // namespace hyposcope
