// GEGRH's graph revision on the problems where it looped (docs/benchmark.md): marking what the
// hypothesis disputes (revision_scope avoid) takes fewer revisions than marking the divergence
// state alone (state, the paper's), for the same main-search work. No deadline: the runs are
// deterministic, cut by a main-expansion budget instead.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "planner_fixtures.hpp"

namespace hyposcope {
namespace {

struct Case {
  const char* file;  // under datasets/
  std::size_t hyps;
};

SolveResult planWith(const Problem& base, std::size_t hyps, RevisionScope scope) {
  Problem p = base;
  p.world = base.world.newest(hyps);
  p.planner.mode = Mode::GEGRH;
  p.planner.revisionScope = scope;
  StopCondition stop;
  stop.maxExpansions = 4000;
  return makePlanner(Mode::GEGRH)->solve(p, stop, nullptr);
}

TEST(GraphRevision, MarkingTheDisputedGroundCutsRevisionsOnTheProblemsThatLooped) {
  // The runs with the most revisions in the benchmark of docs/benchmark.md (forward reroutes,
  // state revision): 36 to 129 revisions each within the 1 s limit.
  const Case cases[] = {{"field221/field221-d02_c07.json", 3}, {"field221/field221-d03_c09.json", 3},
                        {"field221/field221-d04_c36.json", 2}, {"field221/field221-d05_c27.json", 2},
                        {"drift221/drift221-d00_c28.json", 3}, {"drift221/drift221-d04_c36.json", 3}};
  std::uint64_t before = 0, after = 0;
  for (const Case& c : cases) {
    const auto file = std::filesystem::path(HYPOSCOPE_SOURCE_DIR) / "datasets" / c.file;
    const Problem p = readProblem(file).value();
    const SolveResult state = planWith(p, c.hyps, RevisionScope::State);
    const SolveResult avoid = planWith(p, c.hyps, RevisionScope::Avoid);
    std::printf("%s, %zu maps: revisions %llu (state) -> %llu (avoid), main expansions %llu -> %llu\n", c.file,
                c.hyps, static_cast<unsigned long long>(state.stats.revisions),
                static_cast<unsigned long long>(avoid.stats.revisions),
                static_cast<unsigned long long>(state.stats.expansions),
                static_cast<unsigned long long>(avoid.stats.expansions));
    EXPECT_LT(avoid.stats.revisions, state.stats.revisions) << c.file << ", " << c.hyps << " maps";
    before += state.stats.revisions;
    after += avoid.stats.revisions;
  }
  EXPECT_LT(2 * after, before) << "revisions on these problems at least halve";
}

}  // namespace
}  // namespace hyposcope
