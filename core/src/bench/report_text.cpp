// The benchmark's CSV (one row per run) and Markdown summary (the paper's table), and writing
// every output file into a folder.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "hyposcope/bench/benchmark.hpp"
#include "base/json_io.hpp"
#include "report_cells.hpp"

namespace hyposcope {
namespace {

using report::csvField;
using report::fixed;
using report::mdCell;
using report::roundTrip;
using report::upper;
using report::meanCi;
using report::sourceLine;

std::string modeList(const BenchSettings& s) { return report::modeList(s.modes); }

std::string hypothesisList(const BenchSettings& s) {
  std::string out;
  for (int h : s.hypotheses) {
    if (!out.empty()) out += ',';
    out += std::to_string(h);
  }
  return out;
}

std::string settingsLine(const BenchResults& r) {
  return "dataset " + r.datasetName + " (" + std::to_string(r.datasetProblems) +
         " problems), modes " + modeList(r.settings) + ", hypotheses " +
         hypothesisList(r.settings) + ", time limit " + roundTrip(r.settings.timeLimit) +
         " s, initial epsilon " + roundTrip(r.settings.epsilon);
}

std::string notComparableReason(const BenchResults& r) {
  for (const RunEnvironment& s : r.sources) {
    if (s.jobs != 1) {
      return "problems were planned " + std::to_string(s.jobs) +
             " at a time (--jobs), so they competed for the CPU";
    }
  }
  return "the shards ran on different machines or builds";
}

std::string columnName(const GroupSummary& g) {
  return g.mode == Mode::SH ? "SH (newest map)" : upper(modeName(g.mode));
}

void writeBlock(std::ostream& os, const std::string& title,
                const std::vector<const GroupSummary*>& cols) {
  os << "## " << title << "\n\n| Average |";
  for (const auto* g : cols) os << " " << columnName(*g) << " |";
  os << "\n|---|";
  for (std::size_t i = 0; i < cols.size(); ++i) os << "---:|";
  os << "\n";
  auto row = [&](const char* name, auto cell) {
    os << "| " << name << " |";
    for (const auto* g : cols) os << " " << cell(*g) << " |";
    os << "\n";
  };
  row("Planning time (s)", [](const GroupSummary& g) { return meanCi(g.planningTime, 3); });
  row("Path duration (s)", [](const GroupSummary& g) { return meanCi(g.pathDuration, 2); });
  row("Solved", [](const GroupSummary& g) {
    if (g.runs == 0) return std::string("0/0");
    const double pct = 100.0 * static_cast<double>(g.solved) / static_cast<double>(g.runs);
    return std::to_string(g.solved) + "/" + std::to_string(g.runs) + " (" + fixed(pct, 1) + "%)";
  });
  row("Time-limit hits", [](const GroupSummary& g) { return std::to_string(g.timeLimitHits); });
  row("Errors", [](const GroupSummary& g) { return std::to_string(g.errors); });
  row("Expansions", [](const GroupSummary& g) { return meanCi(g.expansions, 0); });
  row("Reroutes", [](const GroupSummary& g) { return meanCi(g.reroutes, 1); });
  os << "\n";
}

}  // namespace

std::string benchCsv(const BenchResults& r) {
  std::ostringstream os;
  os << "# " << kBenchFormat << " " << kBenchFormatVersion << ": " << settingsLine(r) << "\n";
  for (std::size_t i = 0; i < r.sources.size(); ++i) {
    os << "# source " << i + 1 << ": " << sourceLine(r.sources[i]) << "\n";
    os << "# command " << i + 1 << ": " << r.sources[i].command << "\n";
  }
  os << "# timings comparable: " << (r.timingComparable() ? "yes" : "NO, " + notComparableReason(r))
     << "\n";
  os << "problem_index,problem,name,mode,hypotheses,status,solved,time_limit_hit,planning_time,"
        "time_to_first_solution,path_duration,search_cost,epsilon,expansions,reroute_expansions,"
        "generated,reroutes,failed_reroutes,revisions,iterations,error\n";
  for (const RunRecord& x : r.runs) {
    os << x.problemIndex << "," << csvField(x.problem) << "," << csvField(x.name) << ","
       << modeName(x.mode) << "," << x.hypotheses << "," << x.status << "," << (x.solved ? 1 : 0)
       << "," << (x.timeLimitHit ? 1 : 0) << "," << roundTrip(x.planningTime) << ","
       << (x.timeToFirstSolution >= 0 ? roundTrip(x.timeToFirstSolution) : "") << ","
       << (x.solved ? roundTrip(x.pathDuration) : "") << ","
       << (x.solved ? roundTrip(x.searchCost) : "") << "," << (x.solved ? roundTrip(x.epsilon) : "")
       << "," << x.expansions << "," << x.rerouteExpansions << "," << x.generated << ","
       << x.reroutes << "," << x.failedReroutes << "," << x.revisions << "," << x.iterations << ","
       << csvField(x.error) << "\n";
  }
  return os.str();
}

std::string benchMarkdown(const BenchResults& r) {
  std::ostringstream os;
  os << "# Benchmark: " << mdCell(r.datasetName.empty() ? r.datasetPath : r.datasetName) << "\n\n";
  os << "- Settings: " << mdCell(settingsLine(r)) << "\n";
  for (std::size_t i = 0; i < r.sources.size(); ++i) {
    os << "- Run " << i + 1 << ": " << mdCell(sourceLine(r.sources[i])) << "\n";
    os << "  - Command: `" << mdCell(r.sources[i].command) << "`\n";
  }
  os << "\n";
  if (!r.timingComparable()) {
    os << "**Timings are not for comparison**: " << notComparableReason(r) << ".\n\n";
  }
  os << "Mean ± half-width of the 95% confidence interval of the mean (Student's t). Planning "
        "time, "
        "expansions and reroutes are over every run that planned (time-limit hits included, at "
        "about "
        "the limit); path duration is over solved runs only. SH plans on the newest map alone, so "
        "its "
        "column is the same run in every block.\n\n";

  const auto groups = summarizeRuns(r.runs, r.settings);
  const GroupSummary* sh = nullptr;
  for (const auto& g : groups) {
    if (g.mode == Mode::SH) sh = &g;
  }
  bool any = false;
  for (int h : r.settings.hypotheses) {
    std::vector<const GroupSummary*> cols;
    if (sh) cols.push_back(sh);
    for (const auto& g : groups) {
      if (g.mode != Mode::SH && g.hypotheses == h) cols.push_back(&g);
    }
    if (cols.size() == (sh ? 1u : 0u)) continue;  // no multi-hypothesis mode was run
    writeBlock(os, std::to_string(h) + (h == 1 ? " hypothesis" : " hypotheses"), cols);
    any = true;
  }
  if (!any && sh) writeBlock(os, "SH only", {sh});

  std::size_t failed = 0;
  for (const RunRecord& x : r.runs) failed += x.solved ? 0 : 1;
  if (failed > 0) {
    os << "## Runs without a solution (" << failed
       << ")\n\n| problem | mode | maps | status | why |\n|---|---|---:|---|---|\n";
    for (const RunRecord& x : r.runs) {
      if (x.solved) continue;
      os << "| " << mdCell(x.problem) << " | " << modeName(x.mode) << " | " << x.hypotheses << " | "
         << x.status << " | " << mdCell(x.error) << " |\n";
    }
    os << "\n";
  }
  return os.str();
}

Result<void> writeBenchOutputs(const BenchResults& results, const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
    return makeError(ErrorKind::Io,
                     dir.string() + ": cannot create the output folder (" + ec.message() + ")");
  const std::pair<const char*, std::string> files[] = {
      {kBenchJsonFile, benchJson(results)},
      {kBenchCsvFile, benchCsv(results)},
      {kBenchMarkdownFile, benchMarkdown(results)},
      {kBenchPathDurationSvg, benchBoxPlotSvg(results, BoxPlotMetric::PathDuration)},
      {kBenchPlanningTimeSvg, benchBoxPlotSvg(results, BoxPlotMetric::PlanningTime)},
  };
  for (const auto& [name, text] : files) {
    if (auto w = jsonio::writeText(text, dir / name); !w.ok()) return w.error();
  }
  return {};
}

}  // namespace hyposcope
