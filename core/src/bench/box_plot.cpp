// SVG box plots (box_plot.hpp), and the problem benchmark's two plots: one box per mode and
// hypothesis count, grouped by hypothesis count.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

#include "hyposcope/bench/benchmark.hpp"
#include "hyposcope/bench/bench_stats.hpp"
#include "hyposcope/bench/box_plot.hpp"
#include "hyposcope/scene/svg_writer.hpp"
#include "report_cells.hpp"

namespace hyposcope {
namespace {

constexpr double kWidth = 760;
constexpr double kHeight = 460;
constexpr double kLeft = 78;  // room for tick labels and the axis title
constexpr double kRight = 24;
constexpr double kTop = 48;
constexpr double kBottom = 92;  // room for the group labels and the footer

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

// Ticks at 1, 2, 2.5 or 5 times a power of ten, about `target` of them, covering [lo, hi].
struct Ticks {
  double lo = 0, hi = 1, step = 0.2;
  int decimals = 1;
};
Ticks niceTicks(double lo, double hi, int target = 6) {
  if (!(hi > lo)) {
    const double pad = std::fabs(lo) > 0 ? std::fabs(lo) * 0.1 : 1.0;
    lo -= pad;
    hi += pad;
  }
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * mag;
  for (double f : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (f * mag >= raw) {
      step = f * mag;
      break;
    }
  }
  Ticks t;
  t.step = step;
  t.lo = std::floor(lo / step + 1e-9) * step;
  t.hi = std::ceil(hi / step - 1e-9) * step;
  t.decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  if (std::fabs(step / std::pow(10.0, -t.decimals) -
                std::round(step / std::pow(10.0, -t.decimals))) > 1e-6) {
    ++t.decimals;  // 2.5 x 10^k needs one more digit
  }
  return t;
}

std::string tickLabel(double v, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::fabs(v) < 1e-12 ? 0.0 : v);
  return buf;
}


void writeAxis(std::ostringstream& os, const Ticks& ticks, double plotW, double plotH,
               const std::function<double(double)>& py, const std::string& yLabel) {
  os << R"(<g class="axis" font-size="12" fill="#222">)"
     << "\n";
  for (int k = 0;; ++k) {
    const double v = ticks.lo + k * ticks.step;
    if (v > ticks.hi + ticks.step * 1e-6) break;
    const double y = py(v);
    os << R"(<line x1=")" << num(kLeft) << R"(" x2=")" << num(kLeft + plotW) << R"(" y1=")"
       << num(y) << R"(" y2=")" << num(y) << R"(" stroke="#e4e4e4"/>)";
    os << R"(<line x1=")" << num(kLeft - 5) << R"(" x2=")" << num(kLeft) << R"(" y1=")" << num(y)
       << R"(" y2=")" << num(y) << R"(" stroke="#222"/>)";
    os << R"(<text x=")" << num(kLeft - 8) << R"(" y=")" << num(y + 4) << R"(" text-anchor="end">)"
       << tickLabel(v, ticks.decimals) << "</text>\n";
  }
  os << R"(<line x1=")" << num(kLeft) << R"(" x2=")" << num(kLeft) << R"(" y1=")" << num(kTop)
     << R"(" y2=")" << num(kTop + plotH) << R"(" stroke="#222"/>)";
  os << R"(<line x1=")" << num(kLeft) << R"(" x2=")" << num(kLeft + plotW) << R"(" y1=")"
     << num(kTop + plotH) << R"(" y2=")" << num(kTop + plotH) << R"(" stroke="#222"/>)"
     << "\n";
  const double cy = kTop + plotH / 2;
  os << R"(<text x="20" y=")" << num(cy)
     << R"(" text-anchor="middle" font-size="13" transform="rotate(-90 20 )" << num(cy)
     << R"lit()">)lit" << escapeXml(yLabel) << "</text>\n</g>\n";
}

void writeBox(std::ostringstream& os, const BoxPlotColumn& c, const BoxStats& b, double cx, double boxW,
              double plotH, const std::function<double(double)>& py) {
  os << R"(<g class="box")";
  for (const auto& [key, value] : c.attributes) os << " data-" << key << "=\"" << escapeXml(value) << "\"";
  os << R"( data-n=")" << b.n << R"(">)"
     << "\n";
  if (b.n > 0) {
    const double x0 = cx - boxW / 2;
    os << R"(<line class="whisker" x1=")" << num(cx) << R"(" x2=")" << num(cx) << R"(" y1=")"
       << num(py(b.whiskerHigh)) << R"(" y2=")" << num(py(b.q3)) << R"(" stroke="#222"/>)";
    os << R"(<line class="whisker" x1=")" << num(cx) << R"(" x2=")" << num(cx) << R"(" y1=")"
       << num(py(b.q1)) << R"(" y2=")" << num(py(b.whiskerLow)) << R"(" stroke="#222"/>)";
    for (double w : {b.whiskerLow, b.whiskerHigh}) {
      os << R"(<line class="cap" x1=")" << num(cx - boxW / 4) << R"(" x2=")" << num(cx + boxW / 4)
         << R"(" y1=")" << num(py(w)) << R"(" y2=")" << num(py(w)) << R"(" stroke="#222"/>)";
    }
    const double top = py(b.q3);
    os << "\n"
       << R"(<rect class="iqr" x=")" << num(x0) << R"(" y=")" << num(top) << R"(" width=")"
       << num(boxW) << R"(" height=")" << num(std::max(py(b.q1) - top, 0.5))
       << R"(" fill="#c8c8c8" stroke="#222"/>)";
    os << R"(<line class="median" x1=")" << num(x0) << R"(" x2=")" << num(x0 + boxW)
       << R"(" y1=")" << num(py(b.median)) << R"(" y2=")" << num(py(b.median))
       << R"(" stroke="#d62728" stroke-width="2"/>)"
       << "\n";
    for (double o : b.outliers) {
      os << R"(<circle class="outlier" cx=")" << num(cx) << R"(" cy=")" << num(py(o))
         << R"(" r="3" fill="none" stroke="#222"/>)";
    }
    if (!b.outliers.empty()) os << "\n";
  } else {
    os << R"(<text x=")" << num(cx) << R"(" y=")" << num(kTop + plotH / 2)
       << R"(" text-anchor="middle" font-size="11" fill="#888">no data</text>)"
       << "\n";
  }
  const double ly = kTop + plotH;
  os << R"(<text x=")" << num(cx) << R"(" y=")" << num(ly + 18)
     << R"(" text-anchor="middle" font-size="13">)" << escapeXml(c.label) << "</text>";
  os << R"(<text x=")" << num(cx) << R"(" y=")" << num(ly + 34)
     << R"(" text-anchor="middle" font-size="11" fill="#444">)" << escapeXml(c.sublabel) << "</text>";
  os << R"(<text x=")" << num(cx) << R"(" y=")" << num(ly + 49)
     << R"(" text-anchor="middle" font-size="10" fill="#777">n=)" << b.n << "</text>\n</g>\n";
}

}  // namespace

std::string boxPlotSvg(const BoxPlotSpec& spec) {
  const auto& columns = spec.columns;
  std::vector<BoxStats> boxes;
  double lo = INFINITY;
  double hi = -INFINITY;
  for (const auto& c : columns) {
    boxes.push_back(boxStats(c.samples));
    const auto& b = boxes.back();
    if (b.n == 0) continue;
    lo = std::min({lo, b.whiskerLow, b.outliers.empty() ? b.whiskerLow : b.outliers.front()});
    hi = std::max({hi, b.whiskerHigh, b.outliers.empty() ? b.whiskerHigh : b.outliers.back()});
  }
  const bool anyData = std::isfinite(lo);
  if (!anyData) {
    lo = 0;
    hi = 1;
  }
  const bool drawLimit = spec.limit > 0 && anyData && hi >= 0.6 * spec.limit;
  if (spec.fromZero) lo = std::min(lo, 0.0);
  if (drawLimit) hi = std::max(hi, spec.limit);
  const Ticks ticks = niceTicks(lo, hi);

  // x layout: one slot per box, an extra half slot between groups.
  std::vector<double> slotX;
  double x = 0;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i > 0 && columns[i].group != columns[i - 1].group) x += 0.5;
    slotX.push_back(x);
    x += 1;
  }
  const double slots = std::max(1.0, x);
  const double plotW = kWidth - kLeft - kRight;
  const double plotH = kHeight - kTop - kBottom;
  const double slotW = plotW / slots;
  const double boxW = std::min(56.0, slotW * 0.5);
  auto px = [&](std::size_t i) { return kLeft + (slotX[i] + 0.5) * slotW; };
  const std::function<double(double)> py = [&](double v) {
    return kTop + plotH * (1.0 - (v - ticks.lo) / (ticks.hi - ticks.lo));
  };

  std::ostringstream os;
  os << R"(<svg xmlns="http://www.w3.org/2000/svg" width=")" << kWidth << R"(" height=")" << kHeight
     << R"(" viewBox="0 0 )" << kWidth << " " << kHeight
     << R"(" font-family="DejaVu Sans, Helvetica, Arial, sans-serif">)"
     << "\n";
  os << "<title>" << escapeXml(spec.title) << "</title>\n";
  os << "<desc>" << escapeXml(spec.desc) << "</desc>\n";
  os << R"(<rect width="100%" height="100%" fill="white"/>)"
     << "\n";
  os << R"(<text x=")" << kWidth / 2
     << R"(" y="24" text-anchor="middle" font-size="16" font-weight="bold">)"
     << escapeXml(spec.heading) << "</text>\n";
  writeAxis(os, ticks, plotW, plotH, py, spec.yLabel);
  if (drawLimit) {
    const double y = py(spec.limit);
    os << R"(<g class="time-limit"><line x1=")" << num(kLeft) << R"(" x2=")" << num(kLeft + plotW)
       << R"(" y1=")" << num(y) << R"(" y2=")" << num(y)
       << R"(" stroke="#555" stroke-dasharray="6 4"/>)";
    os << R"(<text x=")" << num(kLeft + plotW - 4) << R"(" y=")" << num(y - 5)
       << R"(" text-anchor="end" font-size="11" fill="#555">)" << escapeXml(spec.limitLabel)
       << "</text></g>\n";
  }
  for (std::size_t i = 1; i < columns.size(); ++i) {
    if (columns[i].group == columns[i - 1].group) continue;
    const double sx = kLeft + (slotX[i] - 0.25) * slotW;
    os << R"(<line class="separator" x1=")" << num(sx) << R"(" x2=")" << num(sx) << R"(" y1=")"
       << num(kTop) << R"(" y2=")" << num(kTop + plotH + 56)
       << R"(" stroke="#bbb" stroke-dasharray="2 3"/>)"
       << "\n";
  }
  for (std::size_t i = 0; i < columns.size(); ++i) writeBox(os, columns[i], boxes[i], px(i), boxW, plotH, py);

  std::string footer = spec.footer;
  if (spec.limit > 0 && !drawLimit && !spec.limitHiddenNote.empty()) footer += spec.limitHiddenNote;
  os << R"(<text class="legend" x="12" y=")" << num(kHeight - 24)
     << R"(" font-size="10" fill="#777">box: 25th-75th percentile · red: median · whiskers: )"
     << R"(furthest point within 1.5 IQR · o: outliers</text>)"
     << "\n";
  os << R"(<text class="footer" x="12" y=")" << num(kHeight - 10)
     << R"(" font-size="10" fill="#777">)" << escapeXml(footer) << "</text>\n";
  os << "</svg>\n";
  return os.str();
}

std::string benchBoxPlotSvg(const BenchResults& results, BoxPlotMetric metric) {
  const bool duration = metric == BoxPlotMetric::PathDuration;
  const std::string what = duration ? "Path duration" : "Planning time";
  BoxPlotSpec spec;
  spec.title = what + " per mode and hypothesis count: " + results.datasetName;
  spec.desc = "hyposcope bench " + std::string(kBenchFormat) + " " + std::to_string(kBenchFormatVersion);
  for (const auto& s : results.sources) {
    spec.desc += "; " + s.date + " " + s.machine.cpu + " " + std::to_string(s.machine.cores) + " CPUs, hyposcope " +
                 s.version + " " + s.gitRev + " " + s.buildType + ": " + s.command;
  }
  spec.heading = what + " (" + results.datasetName + ", " + std::to_string(results.datasetProblems) + " problems)";
  spec.yLabel = what + " (s)";
  // Planning time from zero, with the time limit when the data come near it.
  spec.fromZero = !duration;
  if (!duration) spec.limit = results.settings.timeLimit;
  char note[64];
  std::snprintf(note, sizeof note, " · time limit %g s (above the scale)", results.settings.timeLimit);
  spec.limitHiddenNote = note;
  for (const auto& g : summarizeRuns(results.runs, results.settings)) {
    spec.columns.push_back({report::upper(modeName(g.mode)),
                            std::to_string(g.hypotheses) + (g.hypotheses == 1 ? " map" : " maps"),
                            g.hypotheses,
                            duration ? g.pathDurations : g.planningTimes,
                            {{"mode", std::string(modeName(g.mode))}, {"hypotheses", std::to_string(g.hypotheses)}}});
  }
  if (!results.sources.empty()) {
    const auto& s = results.sources.front();
    spec.footer = "hyposcope " + s.version + " " + s.gitRev + " " + s.buildType + " · " + s.machine.cpu + " · " + s.date;
    if (results.sources.size() > 1) spec.footer += " · " + std::to_string(results.sources.size()) + " shards";
  }
  spec.footer += duration ? " · solved runs only" : " · every run that planned";
  if (!results.timingComparable()) spec.footer += " · timings NOT comparable (parallel or mixed runs)";
  return boxPlotSvg(spec);
}

}  // namespace hyposcope
