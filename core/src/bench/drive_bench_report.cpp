// The drive benchmark's outputs: Markdown table, CSV (one row per drive), versioned JSON, box
// plots and the successive-plans figures (drive_bench.hpp; docs/drives.md).
#include <cmath>
#include <sstream>

#include "base/json_io.hpp"
#include "bench/json_fields.hpp"
#include "hyposcope/bench/box_plot.hpp"
#include "hyposcope/bench/drive_bench.hpp"
#include "report_cells.hpp"

namespace hyposcope {
namespace {

using benchjson::number;
using benchjson::ojson;
using benchjson::sampleJson;
using report::csvField;
using report::fixed;
using report::mdCell;
using report::meanCi;
using report::roundTrip;
using report::upper;

std::string modeList(const DriveBenchSettings& s) { return report::modeList(s.modes); }

std::string settingsLine(const DriveBenchResults& r) {
  return std::to_string(r.settings.drives) + " seeded drives per scenario and mode, modes " + modeList(r.settings) +
         ", " + std::to_string(r.settings.hypotheses) + " maps per plan (SH: the newest alone)";
}

std::string scenarioLine(const DriveBenchScenario& s) {
  return s.name + " (" + s.path + "): " + roundTrip(s.cycleHz) + " Hz, " + std::to_string(s.expansionsPerCycle) +
         " expansions per plan, time cap " + roundTrip(s.timeCap) + " s";
}

std::string ratio(double v) { return std::isfinite(v) ? fixed(v, 2) : "-"; }

void writeScenarioBlock(std::ostream& os, const DriveBenchScenario& s, const std::vector<DriveGroupSummary>& groups,
                        const std::vector<DriveRatioToSh>& ratios) {
  std::vector<const DriveGroupSummary*> cols;
  for (const auto& g : groups) {
    if (g.scenario == s.name) cols.push_back(&g);
  }
  os << "## " << mdCell(scenarioLine(s)) << "\n\n| |";
  for (const auto* g : cols) os << " " << upper(modeName(g->mode)) << " |";
  os << "\n|---|";
  for (std::size_t i = 0; i < cols.size(); ++i) os << "---:|";
  os << "\n";
  auto row = [&](const char* name, auto cell) {
    os << "| " << name << " |";
    for (const auto* g : cols) os << " " << cell(*g) << " |";
    os << "\n";
  };
  const auto count = [](int k, int n) {
    return std::to_string(k) + "/" + std::to_string(n) + (n > 0 ? " (" + fixed(100.0 * k / n, 1) + "%)" : "");
  };
  row("Reached the goal", [&](const DriveGroupSummary& g) { return count(g.reached, g.drives); });
  row("Collisions", [](const DriveGroupSummary& g) { return std::to_string(g.collisions); });
  row("Stuck", [](const DriveGroupSummary& g) { return std::to_string(g.stuck); });
  row("Time cap", [](const DriveGroupSummary& g) { return std::to_string(g.timeCap); });
  row("Errors", [](const DriveGroupSummary& g) { return std::to_string(g.errors); });
  row("Side switches per 100 m (pooled)", [](const DriveGroupSummary& g) { return fixed(g.sideSwitchesPer100m(), 2); });
  row("Side switches per 100 m (per drive)", [](const DriveGroupSummary& g) { return meanCi(g.switchRate, 2); });
  row("Consecutive-plan deviation (m)", [](const DriveGroupSummary& g) { return meanCi(g.deviation, 2); });
  row("Time to goal (s, drives reached)", [](const DriveGroupSummary& g) { return meanCi(g.timeToGoal, 1); });
  row("Planning time per cycle (s)", [](const DriveGroupSummary& g) { return meanCi(g.planningTime, 3); });
  row("Distance driven (m, all drives)", [](const DriveGroupSummary& g) { return fixed(g.distance, 0); });
  os << "\n";
  bool header = false;
  for (const DriveRatioToSh& x : ratios) {
    if (x.scenario != s.name) continue;
    if (!header) {
      os << "| against SH | side switches per m | time to goal (paired) | collisions (SH) |\n|---|---:|---:|---:|\n";
      header = true;
    }
    os << "| " << upper(modeName(x.mode)) << " / SH | " << ratio(x.sideSwitches) << " | " << ratio(x.timeToGoal)
       << " (" << x.paired << " drives) | " << x.collisions << " (" << x.shCollisions << ") |\n";
  }
  if (header) os << "\n";
}

ojson runJson(const DriveRunRecord& r) {
  return {{"scenario", r.scenario},
          {"drive", r.drive},
          {"mode", std::string(modeName(r.mode))},
          {"hypotheses", r.hypotheses},
          {"outcome", r.outcome},
          {"message", r.message},
          {"time", r.time},
          {"distance", r.distance},
          {"collisions", r.collisions},
          {"side_switches", r.sideSwitches},
          {"switched_clusters", r.switchedClusters},
          {"side_switches_per_100m", r.sideSwitchesPer100m()},
          {"mean_deviation", r.meanDeviation},
          {"max_deviation", r.maxDeviation},
          {"planning_time_mean", r.planningTimeMean},
          {"planning_time_max", r.planningTimeMax},
          {"cycles", r.cycles},
          {"expansions", r.expansions}};
}

ojson groupJson(const DriveGroupSummary& g) {
  return {{"scenario", g.scenario},
          {"mode", std::string(modeName(g.mode))},
          {"drives", g.drives},
          {"errors", g.errors},
          {"reached", g.reached},
          {"collisions", g.collisions},
          {"stuck", g.stuck},
          {"time_cap", g.timeCap},
          {"distance", g.distance},
          {"side_switches", g.sideSwitches},
          {"side_switches_per_100m", g.sideSwitchesPer100m()},
          {"side_switches_per_100m_per_drive", sampleJson(g.switchRate)},
          {"mean_deviation", sampleJson(g.deviation)},
          {"time_to_goal", sampleJson(g.timeToGoal)},
          {"planning_time", sampleJson(g.planningTime)}};
}

}  // namespace

std::string driveBenchMarkdown(const DriveBenchResults& r) {
  std::ostringstream os;
  os << "# Drive benchmark\n\n- Settings: " << mdCell(settingsLine(r)) << "\n";
  os << "- Run: " << mdCell(report::sourceLine(r.source)) << "\n  - Command: `" << mdCell(r.source.command) << "`\n";
  os << "- Side switches: pairs of consecutive plans that pass an obstacle cluster on different sides "
        "(docs/drives.md); pooled = all switches / all distance. Time to goal against SH is paired over the "
        "drives both reached.\n\n";
  const auto groups = summarizeDrives(r);
  const auto ratios = driveRatiosToSh(r);
  for (const DriveBenchScenario& s : r.scenarios) writeScenarioBlock(os, s, groups, ratios);
  std::size_t notReached = 0;
  for (const DriveRunRecord& x : r.runs) notReached += x.reached() ? 0 : 1;
  if (notReached > 0) {
    os << "## Drives that did not reach the goal (" << notReached
       << ")\n\n| scenario | drive | mode | outcome | time (s) | why |\n|---|---:|---|---|---:|---|\n";
    for (const DriveRunRecord& x : r.runs) {
      if (x.reached()) continue;
      os << "| " << mdCell(x.scenario) << " | " << x.drive << " | " << modeName(x.mode) << " | " << x.outcome << " | "
         << fixed(x.time, 1) << " | " << mdCell(x.message) << " |\n";
    }
    os << "\n";
  }
  return os.str();
}

std::string driveBenchCsv(const DriveBenchResults& r) {
  std::ostringstream os;
  os << "# " << kDriveBenchFormat << " " << kDriveBenchFormatVersion << ": " << settingsLine(r) << "\n";
  for (const DriveBenchScenario& s : r.scenarios) os << "# scenario " << scenarioLine(s) << "\n";
  os << "# source: " << report::sourceLine(r.source) << "\n# command: " << r.source.command << "\n";
  os << "scenario,drive,mode,hypotheses,outcome,time,distance,collisions,side_switches,switched_clusters,"
        "side_switches_per_100m,mean_deviation,max_deviation,planning_time_mean,planning_time_max,cycles,"
        "expansions,message\n";
  for (const DriveRunRecord& x : r.runs) {
    os << csvField(x.scenario) << "," << x.drive << "," << modeName(x.mode) << "," << x.hypotheses << "," << x.outcome
       << "," << roundTrip(x.time) << "," << roundTrip(x.distance) << "," << x.collisions << "," << x.sideSwitches << ","
       << x.switchedClusters << "," << roundTrip(x.sideSwitchesPer100m()) << "," << roundTrip(x.meanDeviation) << ","
       << roundTrip(x.maxDeviation) << "," << roundTrip(x.planningTimeMean) << "," << roundTrip(x.planningTimeMax)
       << "," << x.cycles << "," << x.expansions << "," << csvField(x.message) << "\n";
  }
  return os.str();
}

std::string driveBenchJson(const DriveBenchResults& r) {
  ojson j;
  j["format"] = kDriveBenchFormat;
  j["version"] = kDriveBenchFormatVersion;
  ojson modes = ojson::array();
  for (Mode m : r.settings.modes) modes.push_back(std::string(modeName(m)));
  j["settings"] = {{"modes", modes},
                   {"hypotheses", r.settings.hypotheses},
                   {"drives", r.settings.drives},
                   {"figure_drive", r.settings.figureDrive},
                   {"figure_cycles", r.settings.figureCycles}};
  auto& scenarios = j["scenarios"] = ojson::array();
  for (const DriveBenchScenario& s : r.scenarios) {
    scenarios.push_back({{"name", s.name},
                         {"path", s.path},
                         {"cycle_hz", s.cycleHz},
                         {"expansions_per_cycle", s.expansionsPerCycle},
                         {"time_cap", s.timeCap}});
  }
  j["source"] = benchjson::sourceJson(r.source);
  auto& runs = j["runs"] = ojson::array();
  for (const DriveRunRecord& x : r.runs) runs.push_back(runJson(x));
  auto& summary = j["summary"] = ojson::array();
  for (const DriveGroupSummary& g : summarizeDrives(r)) summary.push_back(groupJson(g));
  auto& ratios = j["against_sh"] = ojson::array();
  for (const DriveRatioToSh& x : driveRatiosToSh(r)) {
    ratios.push_back({{"scenario", x.scenario},
                      {"mode", std::string(modeName(x.mode))},
                      {"side_switches_per_m", number(x.sideSwitches)},
                      {"time_to_goal", number(x.timeToGoal)},
                      {"paired_drives", x.paired},
                      {"collisions", x.collisions},
                      {"sh_collisions", x.shCollisions}});
  }
  return j.dump(1) + "\n";
}

std::string driveBoxPlotSvg(const DriveBenchResults& r, DriveBoxMetric metric) {
  struct What {
    const char* name;
    const char* unit;
    const char* note;
  };
  const What what = metric == DriveBoxMetric::SideSwitchesPer100m ? What{"Side switches per 100 m", "", "drives that moved"}
                    : metric == DriveBoxMetric::MeanDeviation   ? What{"Consecutive-plan deviation", " (m)", "every drive"}
                    : metric == DriveBoxMetric::TimeToGoal      ? What{"Time to goal", " (s)", "drives that reached the goal"}
                                                                : What{"Planning time per cycle", " (s)", "every drive"};
  BoxPlotSpec spec;
  spec.title = std::string(what.name) + " per scenario and mode";
  spec.desc = std::string(kDriveBenchFormat) + " " + std::to_string(kDriveBenchFormatVersion) + "; " + r.source.date +
              " " + r.source.machine.cpu + ", hyposcope " + r.source.version + " " + r.source.gitRev + ": " +
              r.source.command;
  spec.heading = std::string(what.name) + " (" + std::to_string(r.settings.drives) + " drives per mode)";
  spec.yLabel = std::string(what.name) + what.unit;
  spec.fromZero = true;
  spec.footer = "hyposcope " + r.source.version + " " + r.source.gitRev + " · " + r.source.date + " · " + what.note;
  int group = 0;
  for (const DriveGroupSummary& g : summarizeDrives(r)) {
    if (!spec.columns.empty() && spec.columns.back().attributes.front().second != g.scenario) ++group;
    const std::vector<double>& samples = metric == DriveBoxMetric::SideSwitchesPer100m ? g.switchRates
                                         : metric == DriveBoxMetric::MeanDeviation     ? g.deviations
                                         : metric == DriveBoxMetric::TimeToGoal        ? g.timesToGoal
                                                                                       : g.planningTimes;
    spec.columns.push_back({upper(modeName(g.mode)),
                            g.scenario,
                            group,
                            samples,
                            {{"scenario", g.scenario}, {"mode", std::string(modeName(g.mode))}}});
  }
  return boxPlotSvg(spec);
}

Result<void> writeDriveBenchOutputs(const DriveBenchResults& r, const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return makeError(ErrorKind::Io, dir.string() + ": cannot create the output folder (" + ec.message() + ")");
  std::vector<std::pair<std::string, std::string>> files = {
      {kDriveBenchJsonFile, driveBenchJson(r)},
      {kDriveBenchCsvFile, driveBenchCsv(r)},
      {kDriveBenchMarkdownFile, driveBenchMarkdown(r)},
      {"box_side_switches.svg", driveBoxPlotSvg(r, DriveBoxMetric::SideSwitchesPer100m)},
      {"box_deviation.svg", driveBoxPlotSvg(r, DriveBoxMetric::MeanDeviation)},
      {"box_time_to_goal.svg", driveBoxPlotSvg(r, DriveBoxMetric::TimeToGoal)},
      {"box_planning_time.svg", driveBoxPlotSvg(r, DriveBoxMetric::PlanningTime)},
  };
  files.insert(files.end(), r.figures.begin(), r.figures.end());
  for (const auto& [name, text] : files) {
    if (auto w = jsonio::writeText(text, dir / name); !w.ok()) return w.error();
  }
  return {};
}

}  // namespace hyposcope
