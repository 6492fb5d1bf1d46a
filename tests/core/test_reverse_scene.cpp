// Pictures of reverse driving: the trace scene draws the solution's reverse runs dashed and marks
// each cusp, and so does the comparison figure (what the SVG figures, the renderer, the viewer
// and the web inspector draw from).
#include <gtest/gtest.h>

#include "hyposcope/scene/figure.hpp"
#include "hyposcope/scene/trace_scene.hpp"
#include "hyposcope/trace/replay.hpp"
#include "hyposcope/trace/trace_metadata.hpp"
#include "reverse_fixtures.hpp"

namespace hyposcope {
namespace {

using testing::backOutAndTurn;

// The trace scene draws the reverse run dashed and marks the cusp; so does the comparison figure.
TEST(ReverseScene, ReverseRunsAreDashedAndCuspsMarked) {
  const Problem p = backOutAndTurn();
  RecordingSink sink;
  const SolveResult r = makePlanner(Mode::SH)->solve(p, StopCondition::none(), &sink);
  ASSERT_TRUE(hasSolution(r.status));
  const Trace trace = Trace::fromEvents(traceMetadata(p), sink.take());
  Replay replay(trace);
  const auto state = replay.stateAt(trace.size() - 1).value();
  const auto source = SceneSource::fromProblem(p).value();
  const auto scene = buildScene(state, source).value();
  ASSERT_FALSE(scene.panels.empty());
  const Panel& panel = scene.panels[0];
  const Layer* reverse = nullptr;
  const Layer* cusps = nullptr;
  for (const Layer& l : panel.layers) {
    if (l.path.ends_with("/solution/reverse")) reverse = &l;
    if (l.path.ends_with("/solution/cusps")) cusps = &l;
  }
  ASSERT_NE(reverse, nullptr);
  ASSERT_NE(cusps, nullptr);
  const auto& dashed = std::get<PolylineLayer>(reverse->content);
  EXPECT_TRUE(dashed.style.dash.has_value());
  EXPECT_GE(dashed.polylineCount(), 1u);
  EXPECT_GE(std::get<PointLayer>(cusps->content).markers.size(), 1u);
  bool legend = false;
  for (const auto& e : scene.legend.entries) legend = legend || e.label.find("cusp") != std::string::npos;
  EXPECT_TRUE(legend);

  const ModeRun runs[] = {{Mode::SH, r}};
  const Scene figure = comparisonFigure(p, runs, Palette::paper());
  bool figureDashed = false, figureCusp = false;
  for (const Layer& l : figure.panels.at(0).layers) {
    if (const auto* line = std::get_if<PolylineLayer>(&l.content)) figureDashed = figureDashed || line->style.dash.has_value();
    if (const auto* pts = std::get_if<PointLayer>(&l.content)) figureCusp = figureCusp || (l.path.ends_with("/cusps") && !pts->markers.empty());
  }
  EXPECT_TRUE(figureDashed);
  EXPECT_TRUE(figureCusp);
}

}  // namespace
}  // namespace hyposcope
