// buildScene from replayed trace states: layer counts equal the state's own counts, geometry lies
// where the search was, options select layers and panels, and bad names are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "hyposcope/base/rng.hpp"

#include "hyposcope/trace/trace_metadata.hpp"
#include "hyposcope/scene/trace_scene.hpp"
#include "hyposcope/session/trace_problem.hpp"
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

// Every layer of one kind in a panel (a kind is split into blocks of nodes) merged into one.
PolylineLayer linesOf(const Panel& p, const std::string& kind) {
  PolylineLayer all;
  for (const Layer* l : traceLayersOfKind(p, kind)) {
    const auto& lines = std::get<PolylineLayer>(l->content);
    for (std::size_t i = 0; i < lines.polylineCount(); ++i) all.addPolyline(lines.polyline(i));
  }
  return all;
}

std::size_t markersOf(const Panel& p, const std::string& kind) {
  std::size_t n = 0;
  for (const Layer* l : traceLayersOfKind(p, kind)) n += std::get<PointLayer>(l->content).markers.size();
  return n;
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
      const PolylineLayer exp = linesOf(panel, "expansions");
      EXPECT_EQ(exp.polylineCount(), tree) << "step " << k;
      EXPECT_EQ(markersOf(panel, "open"), counts[1]);
      EXPECT_EQ(markersOf(panel, "revised"), counts[4]);
      EXPECT_EQ(markersOf(panel, "invalid"), counts[5]);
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
    const auto kind = traceLayerKindOf(l);
    ASSERT_TRUE(kind.has_value()) << l.path;
    EXPECT_TRUE(kTraceLayerKinds[*kind].name == "maps" || kTraceLayerKinds[*kind].name == "solution") << l.path;
    maps += kTraceLayerKinds[*kind].name == "maps";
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
  // Named: a range-for over a temporary's member would read it after it is gone (ASan found it).
  const PolylineLayer expansions = linesOf(shScene.panels[0], "expansions");
  for (const Point2& q : expansions.points()) {
    ASSERT_TRUE(r.contains(q.x, q.y)) << q.x << ", " << q.y;
  }
  TraceViewOptions whole;
  whole.region = sh.problem.world.at(0).worldBounds();
  shScene = buildScene(shState, source, whole).value();
  const auto [w, h] = suggestedImageSize(shScene, 1000);
  EXPECT_EQ(w, 1000);
  EXPECT_NEAR(static_cast<double>(h), (1000 - 16) * 16.0 / 24.0 + 16 + 18, 3.0) << "24 m x 16 m maps";
}

bool sameContent(const Layer& a, const Layer& b) {
  if (a.path != b.path || a.visible != b.visible || a.role != b.role || a.content.index() != b.content.index()) return false;
  if (const auto* x = std::get_if<PolylineLayer>(&a.content)) {
    const auto& y = std::get<PolylineLayer>(b.content);
    if (x->polylineCount() != y.polylineCount() || x->points() != y.points()) return false;
    for (std::size_t i = 0; i < x->polylineCount(); ++i) {
      if (x->polyline(i).size() != y.polyline(i).size()) return false;
    }
    return x->style.color == y.style.color && x->style.widthPx == y.style.widthPx;
  }
  if (const auto* x = std::get_if<PointLayer>(&a.content)) {
    const auto& y = std::get<PointLayer>(b.content);
    if (x->markers.size() != y.markers.size()) return false;
    for (std::size_t i = 0; i < x->markers.size(); ++i) {
      if (!(x->markers[i].position == y.markers[i].position) || !(x->markers[i].color == y.markers[i].color)) return false;
    }
    return true;
  }
  if (const auto* x = std::get_if<PolygonLayer>(&a.content)) return x->polygons.size() == std::get<PolygonLayer>(b.content).polygons.size();
  if (const auto* x = std::get_if<ImageLayer>(&a.content)) return x->map == std::get<ImageLayer>(b.content).map;
  return true;
}

// Every incremental update equals the scene built from nothing at that step, whichever way the
// steps go; stepping forward rebuilds a block or two and keeps the other layers' content ids.
// Steps forward, back and at random through a GEGRH search large enough for many blocks of
// nodes, around its last graph revision, and compares each incremental scene with a fresh build.
// `reuse`: also expect most single steps to keep the tree blocks' content ids.
void checkIncrementalEqualsFresh(RevisionScope scope, RerouteSearch reroutes, bool reuse) {
  Planned pl;
  pl.problem = readProblem(std::string(HYPOSCOPE_SOURCE_DIR) + "/datasets/demo/demo-d00_c05.json").value();
  pl.problem.planner.mode = Mode::GEGRH;
  pl.problem.planner.revisionScope = scope;
  pl.problem.planner.goalReroutes = reroutes;
  RecordingSink sink;
  (void)makePlanner(Mode::GEGRH)->solve(pl.problem, StopCondition::none(), &sink);
  pl.trace = Trace::fromEvents(traceMetadata(pl.problem), sink.take());
  Replay replay(pl.trace);
  ASSERT_GT(replay.createdNodes(), 4 * kSceneBlockNodes);
  auto source = std::make_shared<const SceneSource>(SceneSource::fromProblem(pl.problem).value());
  TraceSceneBuilder builder(source);
  const std::uint64_t n = pl.trace.size();
  // The last revision: by then the tree has many blocks, whichever way reroutes are searched.
  const std::uint64_t revision = replay.previousOfKind(n, EventKind::GraphRevised).value_or(n / 2);
  std::vector<std::uint64_t> steps;
  for (std::uint64_t k = revision - 40; k < revision + 40 && k < n; ++k) steps.push_back(k);  // single steps
  for (std::uint64_t k : {n - 1, n / 3, n / 3 + 1, n / 3 - 1, 5ul, n / 2, n - 2, 0ul}) steps.push_back(k);
  Rng rng(3);
  for (int i = 0; i < 30; ++i) steps.push_back(rng.below(n));
  std::size_t singleSteps = 0, keptIds = 0;
  std::map<std::string, std::uint64_t> previousIds;
  std::optional<std::uint64_t> previous;
  for (std::uint64_t k : steps) {
    const TraceState s = replay.stateAt(k).value();
    TraceViewOptions o;
    o.hidden = k % 2 == 0 ? std::vector<std::string>{"open"} : std::vector<std::string>{};
    const Scene* got = builder.update(s, o).value();
    const Scene want = buildScene(s, *source, o).value();
    ASSERT_EQ(got->panels.size(), want.panels.size()) << "step " << k;
    for (std::size_t p = 0; p < want.panels.size(); ++p) {
      ASSERT_EQ(got->panels[p].layers.size(), want.panels[p].layers.size()) << "step " << k << " panel " << p;
      ASSERT_TRUE(got->panels[p].region.has_value());
      EXPECT_EQ(got->panels[p].region->minX, want.panels[p].region->minX) << "step " << k;
      EXPECT_EQ(got->panels[p].region->maxY, want.panels[p].region->maxY) << "step " << k;
      for (std::size_t i = 0; i < want.panels[p].layers.size(); ++i) {
        ASSERT_TRUE(sameContent(got->panels[p].layers[i], want.panels[p].layers[i]))
            << "step " << k << " layer " << want.panels[p].layers[i].path;
      }
    }
    EXPECT_EQ(got->legend.entries.size(), want.legend.entries.size()) << "step " << k;
    const SceneUpdateStats& st = builder.stats();
    if (previous && k == *previous + 1 && s.iteration() == replay.stateAt(*previous).value().iteration()) {
      ++singleSteps;
      EXPECT_LE(st.blocksBuilt, 3u) << "a step forward rebuilds the blocks it touched, step " << k;
      std::size_t treeLayers = 0, kept = 0;
      for (const Layer& l : got->panels[0].layers) {
        const auto* line = std::get_if<PolylineLayer>(&l.content);
        if (!line || traceLayerKindOf(l) != std::optional<std::size_t>(1)) continue;  // expansions blocks
        ++treeLayers;
        auto it = previousIds.find(l.path);
        if (it != previousIds.end() && it->second == line->contentId()) ++kept;
      }
      EXPECT_GE(kept + st.blocksBuilt, treeLayers) << "every block not rebuilt keeps its content id, step " << k;
      keptIds += kept;
    }
    previousIds.clear();
    for (const Layer& l : got->panels[0].layers) {
      if (const auto* line = std::get_if<PolylineLayer>(&l.content)) previousIds[l.path] = line->contentId();
    }
    previous = k;
  }
  EXPECT_GT(singleSteps, 50u);
  if (reuse) {
    EXPECT_GT(keptIds, singleSteps / 2);
  }
}

TEST(TraceScene, IncrementalUpdatesEqualAFreshBuild) {
  checkIncrementalEqualsFresh(RevisionScope::State, RerouteSearch::Forward, true);
}

// With backward reroutes and revisions that mark disputed ground, stepping back past a node's
// creation must rebuild the block that held it (it did not). Fewer single steps keep their
// blocks' ids around this trace's last revision (28 of 78 measured), so reuse is not asserted.
TEST(TraceScene, IncrementalUpdatesEqualAFreshBuildWhenRevisionsAvoidDisputes) {
  checkIncrementalEqualsFresh(RevisionScope::Avoid, RerouteSearch::Backward, false);
}

// The trace's own metadata finds its problem: the file it names, else the problem it records;
// every map is checked against its recorded hash, and what is missing is named.
TEST(TraceScene, ProblemForTraceChecksTheMaps) {
  const std::string file = std::string(HYPOSCOPE_SOURCE_DIR) + "/datasets/demo/demo-d00_c02.json";
  Problem p = readProblem(file).value();
  nlohmann::json meta = traceMetadata(p);
  ASSERT_EQ(meta["problem"]["file"], std::filesystem::absolute(file).lexically_normal().string());
  auto byFile = problemForTrace(meta, "t.hpstrace");
  ASSERT_TRUE(byFile.ok()) << byFile.error().message;
  EXPECT_EQ(byFile->sourceFile, p.sourceFile);
  // The file moved: the problem recorded in the trace, maps at their absolute paths.
  meta["problem"]["file"] = "/nonexistent/problem.json";
  auto byDocument = problemForTrace(meta, "t.hpstrace");
  ASSERT_TRUE(byDocument.ok()) << byDocument.error().message;
  EXPECT_EQ(byDocument->world.size(), p.world.size());
  EXPECT_EQ(byDocument->start, p.start);
  EXPECT_EQ(byDocument->goal, p.goal);
  // Neither: the error names the trace, the missing file and the way out.
  nlohmann::json bare = meta;
  bare["problem"].erase("document");
  auto missing = problemForTrace(bare, "t.hpstrace");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("t.hpstrace"), std::string::npos) << missing.error().message;
  EXPECT_NE(missing.error().message.find("/nonexistent/problem.json"), std::string::npos) << missing.error().message;
  EXPECT_NE(missing.error().message.find("--problem"), std::string::npos) << missing.error().message;
  // A recorded map that is gone is named.
  nlohmann::json gone = meta;
  gone["problem"]["document"]["maps"][1] = "/nonexistent/map.yaml";
  auto noMap = problemForTrace(gone, "t.hpstrace");
  ASSERT_FALSE(noMap.ok());
  EXPECT_NE(noMap.error().message.find("/nonexistent/map.yaml"), std::string::npos) << noMap.error().message;
  // A map whose content changed is refused, naming it.
  meta["problem"]["file"] = file;
  meta["maps"][1]["hash"] = "fnv1a64:0000000000000000";
  auto changed = problemForTrace(meta, "t.hpstrace");
  ASSERT_FALSE(changed.ok());
  EXPECT_NE(changed.error().message.find(p.mapPaths[1]), std::string::npos) << changed.error().message;
  // An explicit problem file wins over the recorded one.
  meta["problem"]["file"] = "/nonexistent/problem.json";
  meta["maps"][1]["hash"] = costMapContentHashString(p.world.at(1));
  EXPECT_TRUE(problemForTrace(meta, "t.hpstrace", std::filesystem::path(file)).ok());
  EXPECT_FALSE(problemForTrace(meta, "t.hpstrace", std::filesystem::path("/nonexistent/other.json")).ok());
}

}  // namespace
}  // namespace hyposcope
