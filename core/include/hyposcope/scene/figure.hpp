// The paper's comparison figure: the same problem planned in several modes, every mode's primary
// trajectory drawn over each of the disagreeing maps (its SH-vs-multi-hypothesis and
// GEGRH-vs-VEH figures). GL-free; `hyposcope figure`, the viewer's compare view and the server use it.
#pragma once

#include <span>
#include <vector>

#include "hyposcope/problem/problem.hpp"
#include "hyposcope/scene/scene.hpp"
#include "hyposcope/search/planner.hpp"

namespace hyposcope {

struct ModeRun {
  Mode mode = Mode::SH;
  SolveResult result;
};

// A mode's colour in comparisons: SH singleHypothesis, VEH everyHypothesis, the rest multiHypothesis.
[[nodiscard]] Rgba modeColor(Mode mode, const Palette& palette);

// One panel per map (at most three, newest first), each showing every run's trajectory (each later
// mode a little thinner, so coinciding paths stay visible), the start and the goal region; the
// legend gives each mode's path duration. The region is every trajectory, start and goal, with a
// margin.
[[nodiscard]] Scene comparisonFigure(const Problem& problem, std::span<const ModeRun> runs,
                                     const Palette& palette = Palette::paper());

}  // namespace hyposcope
