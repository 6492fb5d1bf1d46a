// SVG box plots in the style of the paper's figure: one box per column (grey box from the 25th to
// the 75th percentile, red median line, whiskers at the furthest point within 1.5 IQR, outliers as
// open dots), columns grouped with a dotted separator between groups, a y axis with ticks, grid
// lines and labels. The problem benchmark and the drive benchmark both draw with it.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace hyposcope {

struct BoxPlotColumn {
  std::string label;     // under the box, e.g. "GEGRH"
  std::string sublabel;  // under the label, e.g. "3 maps"
  int group = 0;         // columns of one group sit together; a separator between groups
  std::vector<double> samples;
  std::vector<std::pair<std::string, std::string>> attributes;  // data-* attributes of its <g>
};

struct BoxPlotSpec {
  std::string title;    // <title>
  std::string desc;     // <desc>: what produced the numbers
  std::string heading;  // drawn above the plot
  std::string yLabel;   // the y axis title
  std::string footer;   // the last line under the plot
  std::vector<BoxPlotColumn> columns;
  bool fromZero = false;  // the y axis starts at 0
  // A dashed line at `limit` (when > 0) if the data reach 60 % of it; otherwise the footer gets
  // `limitHiddenNote`, so that the boxes are not squashed flat under a far line.
  double limit = 0.0;
  std::string limitLabel = "time limit";
  std::string limitHiddenNote;
};

[[nodiscard]] std::string boxPlotSvg(const BoxPlotSpec& spec);

}  // namespace hyposcope
