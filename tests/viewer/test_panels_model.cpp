// The GL-free models behind the parameter, node and search panels, scripts and recent files.
#include <gtest/gtest.h>

#include <fstream>

#include "inspect.hpp"
#include "param_form.hpp"
#include "recent_files.hpp"
#include "script.hpp"
#include "viewer_fixtures.hpp"

namespace hyposcope::viewer {
namespace {

const std::filesystem::path kDemo = std::filesystem::path(HYPOSCOPE_SOURCE_DIR) / "datasets/demo/demo-d00_c02.json";

TEST(ParamForm, IsGeneratedFromTheDeclarationsAndAppliesThroughTheReader) {
  const Problem p = readProblem(kDemo).value();
  ParamForm form = ParamForm::fromProblem(p);
  EXPECT_EQ(form.fields().size(), parameterSpecs().size());
  EXPECT_EQ(form.maxHypotheses, 3);
  ASSERT_NE(form.field("planner", "initial_epsilon"), nullptr);
  EXPECT_DOUBLE_EQ(form.field("planner", "initial_epsilon")->value, p.planner.initialEpsilon);
  form.field("planner", "initial_epsilon")->value = 3.5;
  form.field("planner", "reroute_max_expansions")->value = 1234;
  form.field("vehicle", "width")->value = 1.1;
  form.mode = Mode::GEGRH;
  form.hypotheses = 2;
  const Problem q = form.apply(p).value();
  EXPECT_DOUBLE_EQ(q.planner.initialEpsilon, 3.5);
  EXPECT_EQ(q.planner.rerouteMaxExpansions, 1234);
  EXPECT_DOUBLE_EQ(q.vehicle.width, 1.1);
  EXPECT_EQ(q.planner.mode, Mode::GEGRH);
  EXPECT_EQ(q.world.size(), 2u);
  // Out of the declared range: the reader's error names the field.
  form.field("planner", "initial_epsilon")->value = 0.5;
  const auto bad = form.apply(p);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("initial_epsilon"), std::string::npos) << bad.error().message;
  form.field("planner", "initial_epsilon")->value = 2.0;
  form.field("planner", "unknown_cost")->value = 3.5;
  EXPECT_FALSE(form.apply(p).ok());
}

TEST(Script, ParsesEveryVerbAndNamesTheBadLine) {
  const auto ok = parseScript("# a comment\nopen a.json gegrh\n\nstep -3\nbreak kind:graph_revised  \nscreenshot x.png # shot\nquit\n");
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  ASSERT_EQ(ok->size(), 5u);
  EXPECT_EQ((*ok)[0].args, (std::vector<std::string>{"a.json", "gegrh"}));
  EXPECT_EQ((*ok)[1].line, 4);
  EXPECT_EQ(scriptNumber((*ok)[1], 0).value(), -3.0);
  EXPECT_EQ((*ok)[2].args, std::vector<std::string>{"kind:graph_revised"});
  EXPECT_EQ((*ok)[3].args, std::vector<std::string>{"x.png"});
  const auto unknown = parseScript("open a\nfly away\n");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("line 2"), std::string::npos);
  EXPECT_NE(unknown.error().message.find("unknown command 'fly'"), std::string::npos);
  const auto usage = parseScript("resize 100\n");
  ASSERT_FALSE(usage.ok());
  EXPECT_NE(usage.error().message.find("usage: resize WIDTH HEIGHT"), std::string::npos);
  EXPECT_FALSE(scriptNumber(ScriptCommand{1, "step", {"3x"}}, 0).ok());
  EXPECT_FALSE(readScript("/nonexistent/script.txt").ok());
}

TEST(Inspect, NodeLinesAndSearchSummaryFollowTheState) {
  DebugSession s = testing::recordedSession(Mode::GEGRH);
  const auto revised = s.next(EventKind::GraphRevised, 0);
  ASSERT_TRUE(revised);
  const TraceState st = s.stateAt(*revised).value();
  const auto& sol = s.trace().finalSolution()->path;
  const NodeId node = sol[sol.size() / 2];
  const auto lines = nodeInfoLines(s, st, node);
  ASSERT_GE(lines.size(), 5u + s.hypothesisCount());
  EXPECT_EQ(lines[0], "node " + std::to_string(node));
  EXPECT_EQ(lines[1].rfind("lattice x ", 0), 0u);
  // The mask shown is that of the kept edge from the node's parent: found again by a scan.
  const ReplayNode n = st.node(node);
  std::optional<std::uint32_t> want;
  for (std::uint64_t k = 0; k <= st.step(); ++k) {
    const auto* e = std::get_if<EdgeGenerated>(&s.trace().at(k).payload);
    if (e && s.trace().at(k).context == 0 && e->to == node && e->from == n.parent && e->verdict == EdgeVerdict::Kept) {
      want = e->validityMask;
    }
  }
  EXPECT_EQ(parentEdgeMask(s, st, node), want);
  EXPECT_EQ(nodeInfoLines(s, st, 99999999)[1], "does not exist at event " + std::to_string(st.step()));

  const SearchSummary sum = summarizeSearch(s, st, 5);
  EXPECT_EQ(sum.contextStack.front(), "main search");
  EXPECT_LE(sum.openTop.size(), 5u);
  for (std::size_t i = 1; i < sum.openTop.size(); ++i) EXPECT_LE(sum.openTop[i - 1].f, sum.openTop[i].f + 1e-9);
  EXPECT_EQ(sum.hypotheses.size(), st.hypotheses().size());
  EXPECT_EQ(sum.counts, st.statusCounts(0));
  bool diverged = false;
  for (const auto& h : sum.hypotheses) diverged = diverged || h.divergence.rfind("diverges at node", 0) == 0;
  EXPECT_TRUE(diverged) << "a graph revision follows a divergence";
}

TEST(RecentFiles, NewestFirstDistinctCappedAndKept) {
  const auto dir = testing::viewerTempDir("recent");
  RecentFiles r(dir / "sub" / "recent.txt");
  r.load();
  EXPECT_TRUE(r.items().empty());
  for (int i = 0; i < 14; ++i) r.add(dir / ("f" + std::to_string(i)));
  r.add(dir / "f12");
  EXPECT_EQ(r.items().size(), RecentFiles::kMax);
  EXPECT_EQ(r.items()[0], (dir / "f12").string());
  EXPECT_EQ(r.items()[1], (dir / "f13").string());
  RecentFiles again(dir / "sub" / "recent.txt");
  again.load();
  EXPECT_EQ(again.items(), r.items());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hyposcope::viewer
