// The figure of successive plans of closed-loop drives, like the paper's first two figures: for
// each drive (one panel per mode) the newest maps of a few consecutive cycles overlaid, each
// tinted, with the plan made at each of those cycles and where the vehicle stood. GL-free.
#pragma once

#include <span>
#include <string>

#include "hyposcope/drive/drive.hpp"
#include "hyposcope/scene/scene.hpp"

namespace hyposcope {

struct DriveFigureRun {
  Mode mode = Mode::SH;
  const DriveResult* result = nullptr;  // its cycles' records keep their maps (keepMapsAt)
};

// cycles: the cycles to show (at most three); a cycle a drive did not reach is left out of its
// panel. The region holds every shown plan and vehicle position, with a margin.
[[nodiscard]] Scene driveFigure(std::span<const DriveFigureRun> runs, std::span<const int> cycles,
                                const Palette& palette = Palette::paper());

}  // namespace hyposcope
