// hyposcope drive SCENARIO: a closed-loop drive, replanning every cycle over the map history;
// every cycle's search recorded, the drive's index and plan-consistency metrics in drive.json.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "args.hpp"
#include "commands.hpp"
#include "drive_args.hpp"
#include "hyposcope/base/text.hpp"
#include "hyposcope/drive/drive_figure.hpp"
#include "hyposcope/drive/drive_scenario.hpp"
#include "hyposcope/scene/svg_writer.hpp"
#include "hyposcope/scene/trace_scene.hpp"
#include "hyposcope/trace/trace_file.hpp"
#include "hyposcope/trace/trace_metadata.hpp"
#include "hyposcope/world/map_io.hpp"

namespace hyposcope::cli {

namespace {

constexpr const char* kHelp = R"(Usage: hyposcope drive SCENARIO [options]

Drives a simulated vehicle from the scenario's start to its goal through the ground truth: each
cycle the perception model gives the newest map, the planner plans over the newest N maps
(primary = newest) and the vehicle follows the plan for one cycle. Prints one line per cycle and
the drive's metrics (docs/drives.md); with --out, writes every cycle's maps and search trace, the
ground truth (truth.yaml) and DIR/drive.json (the drive's index: cycles, their traces, maps and
plans, the driven path and the metrics). Step through it with 'hyposcope view DIR', or serve it
with 'hyposcope serve --drives DIR'.

Options:
  --mode M          sh | veh | peh | geh | gegrh (default sh)
  --hypotheses N    newest maps per plan (default 3)
  --cycle-hz F      plans per second of driving (default: the scenario's, 2)
  --expansions N    expansion budget per plan (default: the scenario's, 30000; 0 = none)
  --time-cap S      seconds of driving before the drive stops (default: the scenario's, 300)
  --index I         which seeded drive of the scenario (default 0)
  --out DIR         write maps/, traces/, truth.yaml and drive.json into DIR
  --figure FILE     an SVG of the successive plans at --figure-cycles over their maps, one
                    panel for this drive and one for each of --figure-modes driven the same way
  --figure-cycles L comma-separated cycles, at most three (default 0,1,2)
  --figure-modes L  further modes to drive for the figure, e.g. gegrh (default none)
  --quiet           no line per cycle
  --help            this text
)";

// Writes each cycle's newest map and records its search into DIR.
class DriveRecorder final : public DriveObserver {
 public:
  explicit DriveRecorder(std::filesystem::path dir) : dir_(std::move(dir)) {}

  TraceSink* cycleSink(int cycle, const Problem& problem) override {
    close();
    // Every map as this cycle planned over it: an older map is held in the newest one's frame
    // (shifted by the drift since), so its file of an earlier cycle would not match the trace.
    mapFiles_.clear();
    for (std::size_t h = 0; h < problem.world.size(); ++h) {
      char name[48];
      if (h == 0) std::snprintf(name, sizeof name, "c%04d", cycle);
      else std::snprintf(name, sizeof name, "c%04d_h%zu", cycle, h);
      const std::string yaml = std::string("maps/") + name + ".yaml";
      if (auto w = writeRosMap(problem.world.at(h), dir_ / yaml, std::string(name) + ".png"); !w) {
        error_ = w.error().message;
        return nullptr;
      }
      mapFiles_.push_back(yaml);
    }
    char name[32];
    std::snprintf(name, sizeof name, "c%04d", cycle);
    Problem meta = problem;
    meta.mapPaths = mapFiles_;
    meta.mapDir = std::filesystem::absolute(dir_);
    traceFile_ = std::string("traces/") + name + ".hpstrace";
    // Compressed: a drive records a search per cycle (a GEGRH drive of the demo scenario wrote
    // 632 MB raw), and the drive loop, not a person, waits for the writer.
    TraceWriteOptions compressed;
    compressed.compress = true;
    auto sink = TraceFileSink::create(dir_ / traceFile_, traceMetadata(meta), compressed);
    if (!sink) {
      error_ = sink.error().message;
      return nullptr;
    }
    sink_ = std::move(sink).value();
    return sink_.get();
  }
  void cycleDone(const DriveCycleRecord& rec, const Problem&) override {
    close();
    cycles_.push_back({{"cycle", rec.cycle}, {"trace", traceFile_}, {"maps", mapFiles_}});
  }
  void close() {
    if (sink_) sink_->finish();
    sink_.reset();
  }
  [[nodiscard]] const std::string& error() const { return error_; }
  [[nodiscard]] const nlohmann::json& cycles() const { return cycles_; }

 private:
  std::filesystem::path dir_;
  std::vector<std::string> mapFiles_;  // this cycle's, newest first
  std::string traceFile_;
  std::unique_ptr<TraceFileSink> sink_;
  std::string error_;
  nlohmann::json cycles_ = nlohmann::json::array();
};

// Prints one line per cycle as the drive goes, and records it when asked.
class ProgressObserver final : public DriveObserver {
 public:
  ProgressObserver(DriveRecorder* recorder, bool quiet) : recorder_(recorder), quiet_(quiet) {}
  TraceSink* cycleSink(int cycle, const Problem& problem) override {
    return recorder_ ? recorder_->cycleSink(cycle, problem) : nullptr;
  }
  void cycleDone(const DriveCycleRecord& r, const Problem& problem) override {
    if (recorder_) recorder_->cycleDone(r, problem);
    if (quiet_) return;
    std::printf("cycle %4d  t %6.1f s  at (%7.2f, %7.2f) %4.2f m/s  %-24s %6.3f s %7llu exp", r.cycle, r.time, r.state.x,
                r.state.y, r.state.speed, std::string(solveStatusName(r.status)).c_str(), r.planningTime,
                static_cast<unsigned long long>(r.expansions));
    if (r.compared) std::printf("  dev %5.2f m  switches %d", r.vsPrevious.meanDeviation, r.vsPrevious.sideSwitches);
    std::printf("\n");
    std::fflush(stdout);
  }

 private:
  DriveRecorder* recorder_;
  bool quiet_;
};

nlohmann::json poseRows(const std::vector<TrajectoryPose>& poses) {
  nlohmann::json rows = nlohmann::json::array();
  for (const TrajectoryPose& p : poses) rows.push_back({p.x, p.y, p.heading, p.speed});
  return rows;
}

nlohmann::json resultJson(const DriveScenario& s, const DriveConfig& c, int index, const DriveWorld& world,
                          const DriveResult& r, const nlohmann::json& recorded) {
  nlohmann::json j;
  j["format"] = "hyposcope-drive";
  j["version"] = 1;
  j["scenario"] = s.name;
  j["index"] = index;
  j["mode"] = std::string(modeName(c.mode));
  j["hypotheses"] = c.hypotheses;
  j["cycle_hz"] = c.cycleHz;
  j["outcome"] = std::string(driveOutcomeName(r.outcome));
  j["message"] = r.message;
  j["truth_map"] = "truth.yaml";
  j["goal"] = {{"x", world.goal.x}, {"y", world.goal.y}, {"tolerance", world.goal.positionTolerance}};
  j["metrics"] = {{"time", r.time},
                  {"distance", r.distance},
                  {"collisions", r.collisions},
                  {"side_switches", r.sideSwitches},
                  {"switched_clusters", r.switchedClusters},
                  {"side_switches_per_100m", r.sideSwitchesPer100m()},
                  {"mean_deviation", r.meanDeviation},
                  {"max_deviation", r.maxDeviation},
                  {"planning_time_mean", r.planningTimeMean},
                  {"planning_time_max", r.planningTimeMax}};
  auto& cycles = j["cycles"] = nlohmann::json::array();
  for (std::size_t i = 0; i < r.cycles.size(); ++i) {
    const DriveCycleRecord& rec = r.cycles[i];
    nlohmann::json cj = {{"cycle", rec.cycle},
                         {"time", rec.time},
                         {"state", {rec.state.x, rec.state.y, rec.state.heading, rec.state.speed}},
                         {"status", std::string(solveStatusName(rec.status))},
                         {"followed", rec.followed},
                         {"planning_time", rec.planningTime},
                         {"expansions", rec.expansions},
                         {"plan", poseRows(rec.plan)}};
    if (rec.compared) {
      cj["vs_previous"] = {{"horizon", rec.vsPrevious.horizon},
                           {"mean_deviation", rec.vsPrevious.meanDeviation},
                           {"max_deviation", rec.vsPrevious.maxDeviation},
                           {"side_switches", rec.vsPrevious.sideSwitches}};
    }
    if (i < recorded.size()) cj.update(recorded[i]);
    cycles.push_back(std::move(cj));
  }
  j["executed"] = poseRows(r.executed);
  return j;
}

// The figure: this drive, and the same drive in each further mode (config keeps the cycles' maps).
Result<void> writeFigure(const Args& args, const DriveWorld& world, const DriveConfig& config, const DriveResult& first) {
  const std::vector<int>& cycles = config.keepMapsAt;
  std::vector<DriveResult> more;
  std::vector<Mode> modes;
  if (auto m = args.get("figure-modes")) {
    for (const std::string& name : splitItems(*m)) {
      auto mode = parseMode(name);
      if (!mode) return makeError(ErrorKind::Invalid, "--figure-modes: " + mode.error().message);
      modes.push_back(*mode);
    }
  }
  for (Mode m : modes) {
    DriveConfig c = config;
    c.mode = m;
    more.push_back(hyposcope::runDrive(world, c));
  }
  std::vector<DriveFigureRun> runs{{config.mode, &first}};
  for (std::size_t i = 0; i < modes.size(); ++i) runs.push_back({modes[i], &more[i]});
  const Scene scene = driveFigure(runs, cycles);
  const auto [w, h] = suggestedImageSize(scene, 640);
  return writeSvgFile(scene, SvgOptions{w, h}, *args.get("figure"));
}

Result<void> applyOptions(Args& args, DriveConfig& c) {
  if (auto m = args.get("mode")) {
    auto mode = parseMode(*m);
    if (!mode) return mode.error();
    c.mode = *mode;
  }
  const auto hyps = args.integer("hypotheses");
  const auto hz = args.number("cycle-hz");
  const auto exp = args.integer("expansions");
  const auto cap = args.number("time-cap");
  if (!args.ok()) return makeError(ErrorKind::Invalid, args.error());
  if (hyps) {
    if (*hyps < 1 || *hyps > 8) return makeError(ErrorKind::Invalid, "--hypotheses must be between 1 and 8");
    c.hypotheses = static_cast<int>(*hyps);
  }
  if (hz) {
    if (!(*hz >= 0.1 && *hz <= 50.0)) return makeError(ErrorKind::Invalid, "--cycle-hz must be in [0.1, 50]");
    c.cycleHz = *hz;
  }
  if (exp) {
    if (*exp < 0) return makeError(ErrorKind::Invalid, "--expansions must be >= 0");
    c.expansionsPerCycle = static_cast<std::uint64_t>(*exp);
  }
  if (cap) {
    if (!(*cap >= 1.0)) return makeError(ErrorKind::Invalid, "--time-cap must be >= 1 s");
    c.timeCap = *cap;
  }
  return {};
}

}  // namespace

int runDrive(const Argv& argv) {
  Args args(argv, {"mode", "hypotheses", "cycle-hz", "expansions", "time-cap", "index", "out", "figure", "figure-cycles",
                   "figure-modes"},
            {"quiet"});
  if (args.help()) {
    std::cout << kHelp;
    return 0;
  }
  if (!args.ok()) return usageError("drive", args.error());
  if (args.positional().size() != 1) return usageError("drive", "expected exactly one SCENARIO file");
  auto scenario = readDriveScenario(args.positional()[0]);
  if (!scenario) {
    std::cerr << "hyposcope drive: " << scenario.error().message << "\n";
    return 1;
  }
  DriveConfig config = scenario->config;
  if (auto r = applyOptions(args, config); !r) return usageError("drive", r.error().message);
  const auto index = args.integer("index");
  if (!args.ok() || (index && *index < 0)) return usageError("drive", args.ok() ? "--index must be >= 0" : args.error());
  auto world = makeDriveWorld(*scenario, index ? static_cast<int>(*index) : 0);
  if (!world) {
    std::cerr << "hyposcope drive: " << world.error().message << "\n";
    return 1;
  }
  std::unique_ptr<DriveRecorder> recorder;
  std::filesystem::path out;
  if (auto o = args.get("out")) {
    out = *o;
    std::error_code ec;
    std::filesystem::create_directories(out / "maps", ec);
    std::filesystem::create_directories(out / "traces", ec);
    if (ec) {
      std::cerr << "hyposcope drive: cannot create " << out.string() << ": " << ec.message() << "\n";
      return 1;
    }
    recorder = std::make_unique<DriveRecorder>(out);
  }
  if (args.has("figure")) {
    auto cycles = parseFigureCycles(args.get("figure-cycles").value_or("0,1,2"));
    if (!cycles) return usageError("drive", cycles.error().message);
    config.keepMapsAt = *cycles;
  }
  ProgressObserver progress(recorder.get(), args.has("quiet"));
  const DriveResult r = hyposcope::runDrive(*world, config, &progress);
  if (recorder) {
    recorder->close();
    if (!recorder->error().empty()) {
      std::cerr << "hyposcope drive: recording: " << recorder->error() << "\n";
      return 1;
    }
    // The ground truth, so that the drive plays back over it (docs/drives.md).
    if (auto w = writeRosMap(world->truth, out / "truth.yaml", "truth.png"); !w) {
      std::cerr << "hyposcope drive: " << w.error().message << "\n";
      return 1;
    }
    std::ofstream f(out / "drive.json");
    f << resultJson(*scenario, config, index.value_or(0), *world, r, recorder->cycles()).dump(1) << "\n";
    if (!f) {
      std::cerr << "hyposcope drive: cannot write " << (out / "drive.json").string() << "\n";
      return 1;
    }
  }
  std::printf("outcome     %s (%s)\ntime        %.1f s, %.1f m\ncollisions  %d\n"
              "plans       %zu cycles, planning %.3f s mean, %.3f s max\n"
              "consistency mean deviation %.2f m, max %.2f m, %d side switches (%.2f per 100 m)\n",
              std::string(driveOutcomeName(r.outcome)).c_str(), r.message.c_str(), r.time, r.distance, r.collisions,
              r.cycles.size(), r.planningTimeMean, r.planningTimeMax, r.meanDeviation, r.maxDeviation, r.sideSwitches,
              r.sideSwitchesPer100m());
  if (recorder) std::printf("written     %s\n", (out / "drive.json").string().c_str());
  if (args.has("figure")) {
    if (auto f = writeFigure(args, *world, config, r); !f) {
      std::cerr << "hyposcope drive: figure: " << f.error().message << "\n";
      return 1;
    }
    std::printf("figure      %s\n", args.get("figure")->c_str());
  }
  return r.outcome == DriveOutcome::Reached ? 0 : 3;
}

}  // namespace hyposcope::cli
