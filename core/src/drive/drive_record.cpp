// Reads drive.json (drive_record.hpp) and draws a cycle of the drive's playback.
#include "hyposcope/drive/drive_record.hpp"

#include <algorithm>
#include <cmath>

#include "base/json_io.hpp"

namespace hyposcope {
namespace {

using nlohmann::json;

// Typed access that reports "file: field: expected ..." instead of throwing.
class Fields {
 public:
  explicit Fields(std::string source) : source_(std::move(source)) {}
  [[nodiscard]] bool ok() const { return !error_; }
  [[nodiscard]] const Error& error() const { return *error_; }

  double number(const json& j, const char* key, const std::string& where, std::optional<double> fallback = {}) {
    const auto it = j.find(key);
    if (it == j.end() && fallback) return *fallback;
    if (it == j.end() || !it->is_number() || !std::isfinite(it->get<double>())) {
      fail(where + key, it == j.end() ? "missing" : "expected a number, got " + it->dump());
      return 0.0;
    }
    return it->get<double>();
  }
  std::string text(const json& j, const char* key, const std::string& where, std::optional<std::string> fallback = {}) {
    const auto it = j.find(key);
    if (it == j.end() && fallback) return *fallback;
    if (it == j.end() || !it->is_string()) {
      fail(where + key, it == j.end() ? "missing" : "expected a string, got " + it->dump());
      return {};
    }
    return it->get<std::string>();
  }
  // One [x, y, heading, speed] (required).
  std::optional<TrajectoryPose> pose(const json& j, const char* key, const std::string& where) {
    const auto it = j.find(key);
    if (it == j.end() || !it->is_array() || it->size() != 4 ||
        !std::all_of(it->begin(), it->end(), [](const json& v) { return v.is_number(); })) {
      fail(where + key, it == j.end() ? "missing" : "expected [x, y, heading, speed], got " + it->dump());
      return std::nullopt;
    }
    return TrajectoryPose{(*it)[0].get<float>(), (*it)[1].get<float>(), (*it)[2].get<float>(), (*it)[3].get<float>()};
  }
  // [x, y, heading, speed] rows.
  std::vector<TrajectoryPose> poses(const json& j, const char* key, const std::string& where) {
    std::vector<TrajectoryPose> out;
    const auto it = j.find(key);
    if (it == j.end()) return out;
    if (!it->is_array()) {
      fail(where + key, "expected an array of [x, y, heading, speed]");
      return out;
    }
    for (const json& p : *it) {
      if (!p.is_array() || p.size() != 4 || !std::all_of(p.begin(), p.end(), [](const json& v) { return v.is_number(); })) {
        fail(where + key, "expected [x, y, heading, speed], got " + p.dump());
        return {};
      }
      out.push_back({p[0].get<float>(), p[1].get<float>(), p[2].get<float>(), p[3].get<float>()});
    }
    return out;
  }
  void fail(const std::string& field, const std::string& what) {
    if (!error_) error_ = jsonio::fieldError(ErrorKind::Parse, source_, field, what);
  }

 private:
  std::string source_;
  std::optional<Error> error_;
};

RecordedCycle readCycle(Fields& f, const json& c, const std::string& where, const std::filesystem::path& dir) {
  RecordedCycle rc;
  rc.cycle = static_cast<int>(f.number(c, "cycle", where));
  rc.time = f.number(c, "time", where);
  rc.status = f.text(c, "status", where);
  rc.followed = c.value("followed", false);
  rc.planningTime = f.number(c, "planning_time", where, 0.0);
  rc.expansions = static_cast<std::uint64_t>(std::max(0.0, f.number(c, "expansions", where, 0.0)));
  if (const auto p = f.pose(c, "state", where)) rc.state = {p->x, p->y, p->heading, p->speed};
  if (c.contains("trace")) rc.trace = dir / f.text(c, "trace", where);
  if (const auto m = c.find("maps"); m != c.end() && m->is_array()) {
    for (const json& name : *m) {
      if (!name.is_string()) {
        f.fail(where + "maps", "expected file names, got " + name.dump());
        break;
      }
      rc.maps.push_back(dir / name.get<std::string>());
    }
  }
  rc.plan = f.poses(c, "plan", where);
  if (const auto v = c.find("vs_previous"); v != c.end() && v->is_object()) {
    rc.compared = true;
    rc.meanDeviation = f.number(*v, "mean_deviation", where + "vs_previous.");
    rc.sideSwitches = static_cast<int>(f.number(*v, "side_switches", where + "vs_previous."));
  }
  return rc;
}

}  // namespace

Result<DriveRecord> readDriveRecord(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::path file = std::filesystem::is_directory(path, ec) ? path / kDriveRecordFile : path;
  auto text = jsonio::readText(file, "drive record");
  if (!text) return text.error();
  auto j = jsonio::parseJson(*text, file.string());
  if (!j) return j.error();
  if (auto h = jsonio::checkHeader(*j, kDriveRecordFormat, kDriveRecordVersion, file.string()); !h) return h.error();
  Fields f(file.string());
  DriveRecord r;
  r.dir = std::filesystem::absolute(file.parent_path(), ec);
  r.scenario = f.text(*j, "scenario", "", std::string());
  r.index = static_cast<int>(f.number(*j, "index", "", 0.0));
  const std::string mode = f.text(*j, "mode", "");
  if (auto m = parseMode(mode)) {
    r.mode = *m;
  } else if (f.ok()) {
    f.fail("mode", m.error().message);
  }
  r.hypotheses = static_cast<int>(f.number(*j, "hypotheses", "", 1.0));
  r.cycleHz = f.number(*j, "cycle_hz", "", 2.0);
  r.outcome = f.text(*j, "outcome", "");
  r.message = f.text(*j, "message", "", std::string());
  if (const auto m = j->find("metrics"); m != j->end() && m->is_object()) {
    r.time = f.number(*m, "time", "metrics.", 0.0);
    r.distance = f.number(*m, "distance", "metrics.", 0.0);
    r.collisions = static_cast<int>(f.number(*m, "collisions", "metrics.", 0.0));
    r.sideSwitches = static_cast<int>(f.number(*m, "side_switches", "metrics.", 0.0));
  }
  if (j->contains("truth_map")) r.truthMap = r.dir / f.text(*j, "truth_map", "");
  if (const auto g = j->find("goal"); g != j->end() && g->is_object()) {
    GoalRegion goal;
    goal.x = f.number(*g, "x", "goal.");
    goal.y = f.number(*g, "y", "goal.");
    goal.positionTolerance = f.number(*g, "tolerance", "goal.", goal.positionTolerance);
    r.goal = goal;
  }
  const auto cycles = j->find("cycles");
  if (cycles == j->end() || !cycles->is_array()) {
    f.fail("cycles", "missing or not an array");
  } else {
    for (std::size_t i = 0; i < cycles->size() && f.ok(); ++i) {
      const json& c = (*cycles)[i];
      const std::string where = "cycles[" + std::to_string(i) + "].";
      if (!c.is_object()) {
        f.fail(where, "expected an object");
        break;
      }
      r.cycles.push_back(readCycle(f, c, where, r.dir));
    }
  }
  r.executed = f.poses(*j, "executed", "");
  if (!f.ok()) return f.error();
  return r;
}

Scene drivePlaybackScene(const DriveRecord& record, std::size_t i, std::shared_ptr<const CostMap> truth,
                         std::shared_ptr<const CostMap> newest, const Palette& pal) {
  Scene scene;
  Panel panel;
  const RecordedCycle* c = i < record.cycles.size() ? &record.cycles[i] : nullptr;
  if (truth) {
    panel.region = truth->worldBounds();
  } else if (newest) {
    panel.region = newest->worldBounds();
  } else {
    panel.region = {0, 0, 1, 1};
  }
  char title[160];
  std::snprintf(title, sizeof title, "%s drive, cycle %d of %zu (t = %.1f s)", std::string(modeName(record.mode)).c_str(),
                c ? c->cycle : 0, record.cycles.size(), c ? c->time : 0.0);
  panel.title = title;
  if (truth) panel.layers.push_back({"drive/truth", true, ImageLayer{truth, ColorMap::grey(), 1.0f}, LayerRole::Map});
  if (newest) {
    panel.layers.push_back({"drive/newest_map", true, ImageLayer{newest, ColorMap::tinted(pal.hypothesisTint(0)), 0.55f},
                            LayerRole::Map});
  }
  // The path driven up to this cycle: the executed poses up to the cycle's position.
  PolylineLayer driven;
  driven.style = {pal.solution, 3.0f, std::nullopt};
  std::vector<Point2> pts;
  if (c) {
    for (const TrajectoryPose& p : record.executed) {
      pts.push_back({p.x, p.y});
      if (std::hypot(p.x - c->state.x, p.y - c->state.y) < 1e-3) break;
    }
  }
  if (pts.size() >= 2) driven.addPolyline(pts);
  panel.layers.push_back({"drive/driven", true, std::move(driven)});
  PolylineLayer plan;
  plan.style = {pal.multiHypothesis, 2.0f, std::nullopt};
  std::vector<Point2> planPts;
  if (c) {
    for (const TrajectoryPose& p : c->plan) planPts.push_back({p.x, p.y});
  }
  if (planPts.size() >= 2) plan.addPolyline(planPts);
  panel.layers.push_back({"drive/plan", true, std::move(plan)});
  PointLayer marks;
  if (record.goal) marks.markers.push_back({{record.goal->x, record.goal->y}, 6.0f, pal.goal, MarkerShape::Diamond});
  if (c) marks.markers.push_back({{c->state.x, c->state.y}, 6.0f, pal.start, MarkerShape::Square});
  panel.layers.push_back({"drive/vehicle", true, std::move(marks)});
  scene.panels.push_back(std::move(panel));
  if (newest) scene.legend.entries.push_back({pal.hypothesisTint(0), "newest map", LegendKind::Patch});
  if (truth) scene.legend.entries.push_back({Rgba{0, 0, 0, 255}, "ground truth", LegendKind::Patch});
  scene.legend.entries.push_back({pal.solution, "driven so far", LegendKind::Line});
  scene.legend.entries.push_back({pal.multiHypothesis, "plan at this cycle", LegendKind::Line});
  scene.legend.entries.push_back({pal.start, "vehicle", LegendKind::Marker});
  scene.legend.corner = LegendCorner::Auto;
  return scene;
}

}  // namespace hyposcope
