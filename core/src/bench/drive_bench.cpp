// Runs the drive benchmark and summarises it per scenario and mode (drive_bench.hpp).
#include <chrono>
#include <cmath>
#include <map>

#include "hyposcope/bench/drive_bench.hpp"
#include "hyposcope/drive/drive_figure.hpp"
#include "hyposcope/drive/drive_scenario.hpp"
#include "hyposcope/scene/svg_writer.hpp"
#include "hyposcope/scene/trace_scene.hpp"

namespace hyposcope {
namespace {

DriveRunRecord recordOf(const std::string& scenario, int drive, Mode mode, int hypotheses, const DriveResult& r) {
  DriveRunRecord x;
  x.scenario = scenario;
  x.drive = drive;
  x.mode = mode;
  x.hypotheses = mode == Mode::SH ? 1 : hypotheses;
  x.outcome = std::string(driveOutcomeName(r.outcome));
  x.message = r.message;
  x.time = r.time;
  x.distance = r.distance;
  x.collisions = r.collisions;
  x.sideSwitches = r.sideSwitches;
  x.switchedClusters = r.switchedClusters;
  x.meanDeviation = r.meanDeviation;
  x.maxDeviation = r.maxDeviation;
  x.planningTimeMean = r.planningTimeMean;
  x.planningTimeMax = r.planningTimeMax;
  x.cycles = static_cast<int>(r.cycles.size());
  for (const DriveCycleRecord& c : r.cycles) x.expansions += c.expansions;
  return x;
}

// The figure of one scenario: its figure drive in every mode, at the figure cycles.
Result<std::string> plansFigure(const std::vector<Mode>& modes, const std::vector<DriveResult>& results,
                                const std::vector<int>& cycles) {
  std::vector<DriveFigureRun> runs;
  for (std::size_t i = 0; i < modes.size(); ++i) runs.push_back({modes[i], &results[i]});
  const Scene scene = driveFigure(runs, cycles);
  const auto [w, h] = suggestedImageSize(scene, 480);
  return writeSvg(scene, SvgOptions{w, h});
}

std::string figureFileName(const std::string& scenario) {
  std::string s = "plans_" + scenario;
  for (char& c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  }
  return s + ".svg";
}

}  // namespace

Result<DriveBenchResults> runDriveBench(const std::vector<std::filesystem::path>& files,
                                        const DriveBenchSettings& settings, std::string command,
                                        const std::function<void(const DriveBenchProgress&)>& progress) {
  if (files.empty()) return makeError(ErrorKind::Invalid, "no scenario given");
  if (settings.modes.empty()) return makeError(ErrorKind::Invalid, "no mode given");
  if (settings.drives < 1) return makeError(ErrorKind::Invalid, "at least one drive per scenario");
  if (settings.figureCycles.size() > 3) return makeError(ErrorKind::Invalid, "at most three figure cycles");
  std::vector<DriveScenario> scenarios;
  DriveBenchResults out;
  out.settings = settings;
  for (const auto& f : files) {
    auto s = readDriveScenario(f);
    if (!s) return s.error();
    for (const DriveBenchScenario& seen : out.scenarios) {
      if (seen.name == s->name) return makeError(ErrorKind::Invalid, f.string() + ": a second scenario named '" + s->name + "'");
    }
    out.scenarios.push_back({s->name, f.string(), s->config.cycleHz, s->config.expansionsPerCycle, s->config.timeCap});
    scenarios.push_back(std::move(s).value());
  }
  out.source = currentEnvironment(std::move(command), Shard{}, 1);
  const auto start = std::chrono::steady_clock::now();
  DriveBenchProgress p;
  p.total = scenarios.size() * static_cast<std::size_t>(settings.drives) * settings.modes.size();
  for (const DriveScenario& scenario : scenarios) {
    std::vector<DriveResult> figureRuns;
    for (int d = 0; d < settings.drives; ++d) {
      auto world = makeDriveWorld(scenario, d);
      const bool figure = d == settings.figureDrive && world;
      for (Mode m : settings.modes) {
        DriveRunRecord rec;
        if (!world) {
          rec = {scenario.name, d, m, m == Mode::SH ? 1 : settings.hypotheses, "error", world.error().message};
        } else {
          DriveConfig c = scenario.config;
          c.mode = m;
          c.hypotheses = settings.hypotheses;
          if (figure) c.keepMapsAt = settings.figureCycles;
          DriveResult r = runDrive(*world, c);
          rec = recordOf(scenario.name, d, m, settings.hypotheses, r);
          if (figure) figureRuns.push_back(std::move(r));
        }
        out.runs.push_back(rec);
        ++p.done;
        p.scenario = scenario.name;
        p.drive = d;
        p.mode = m;
        p.outcome = rec.outcome;
        p.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (progress) progress(p);
      }
    }
    if (!figureRuns.empty()) {
      auto svg = plansFigure(settings.modes, figureRuns, settings.figureCycles);
      if (!svg) return svg.error();
      out.figures.emplace_back(figureFileName(scenario.name), std::move(svg).value());
    }
  }
  out.source.wallTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

std::vector<DriveGroupSummary> summarizeDrives(const DriveBenchResults& results) {
  std::vector<DriveGroupSummary> groups;
  for (const DriveBenchScenario& s : results.scenarios) {
    for (Mode m : results.settings.modes) {
      DriveGroupSummary g;
      g.scenario = s.name;
      g.mode = m;
      for (const DriveRunRecord& r : results.runs) {
        if (r.scenario != s.name || r.mode != m) continue;
        ++g.drives;
        if (r.outcome == "error") {
          ++g.errors;
          continue;
        }
        g.reached += r.reached();
        g.collisions += r.collisions;
        g.stuck += r.outcome == "stuck";
        g.timeCap += r.outcome == "time_cap";
        g.distance += r.distance;
        g.sideSwitches += r.sideSwitches;
        if (r.distance > 0) g.switchRates.push_back(r.sideSwitchesPer100m());
        g.deviations.push_back(r.meanDeviation);
        g.planningTimes.push_back(r.planningTimeMean);
        if (r.reached()) g.timesToGoal.push_back(r.time);
      }
      g.switchRate = summarize(g.switchRates);
      g.deviation = summarize(g.deviations);
      g.timeToGoal = summarize(g.timesToGoal);
      g.planningTime = summarize(g.planningTimes);
      groups.push_back(std::move(g));
    }
  }
  return groups;
}

std::vector<DriveRatioToSh> driveRatiosToSh(const DriveBenchResults& results) {
  std::vector<DriveRatioToSh> out;
  const auto groups = summarizeDrives(results);
  for (const DriveBenchScenario& s : results.scenarios) {
    const DriveGroupSummary* sh = nullptr;
    for (const auto& g : groups) {
      if (g.scenario == s.name && g.mode == Mode::SH) sh = &g;
    }
    if (!sh) continue;
    // Time to goal of each drive SH reached, by drive index.
    std::map<int, double> shTime;
    for (const DriveRunRecord& r : results.runs) {
      if (r.scenario == s.name && r.mode == Mode::SH && r.reached()) shTime[r.drive] = r.time;
    }
    for (const auto& g : groups) {
      if (g.scenario != s.name || g.mode == Mode::SH) continue;
      DriveRatioToSh x;
      x.scenario = s.name;
      x.mode = g.mode;
      x.sideSwitches = sh->sideSwitchesPer100m() > 0 ? g.sideSwitchesPer100m() / sh->sideSwitchesPer100m() : NAN;
      double sum = 0.0, shSum = 0.0;
      for (const DriveRunRecord& r : results.runs) {
        if (r.scenario != s.name || r.mode != g.mode || !r.reached()) continue;
        const auto it = shTime.find(r.drive);
        if (it == shTime.end()) continue;
        sum += r.time;
        shSum += it->second;
        ++x.paired;
      }
      x.timeToGoal = x.paired > 0 && shSum > 0 ? sum / shSum : NAN;
      x.collisions = g.collisions;
      x.shCollisions = sh->collisions;
      out.push_back(x);
    }
  }
  return out;
}

}  // namespace hyposcope
