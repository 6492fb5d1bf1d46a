#include "drive_catalog.hpp"

#include <cstdio>

#include "trace_store.hpp"

namespace hyposcope::server {
namespace {

using nlohmann::json;

// A folder that is a drive, or holds drives one level down.
std::vector<std::filesystem::path> driveFolders(const std::filesystem::path& dir) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(dir / kDriveRecordFile, ec)) return {dir};
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    if (e.is_directory(ec) && std::filesystem::is_regular_file(e.path() / kDriveRecordFile, ec)) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string idOf(const std::filesystem::path& dir) {
  std::string id = dir.filename().string();
  for (char& c : id) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  }
  if (id.empty()) id = "drive";
  return id.substr(0, 64);
}

json pose(const StartState& s) { return {s.x, s.y, s.heading, s.speed}; }

}  // namespace

std::string DriveCatalog::cycleTraceId(const std::string& drive, std::size_t i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, ".c%04zu", i);
  return drive + buf;
}

Result<std::unique_ptr<DriveCatalog>> DriveCatalog::open(const std::vector<std::filesystem::path>& dirs, TraceStore& store) {
  auto catalog = std::make_unique<DriveCatalog>();
  for (const auto& dir : dirs) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) {
      return makeError(ErrorKind::Io, "--drives " + dir.string() + ": not a folder");
    }
    const auto folders = driveFolders(dir);
    if (folders.empty()) {
      return makeError(ErrorKind::Invalid, "--drives " + dir.string() + ": no drive.json in it or in its sub-folders "
                                                                          "(record one with 'hyposcope drive SCENARIO --out DIR')");
    }
    for (const auto& f : folders) {
      auto s = DriveSession::open(f);
      if (!s) return makeError(s.error().kind, "--drives: " + s.error().message);
      std::string id = idOf(f);
      for (int k = 2; catalog->drive(id).ok(); ++k) id = idOf(f) + "-" + std::to_string(k);
      auto entry = std::make_unique<DriveEntry>(id, std::move(s).value());
      for (std::size_t i = 0; i < entry->session.cycleCount(); ++i) {
        const auto& trace = entry->session.record().cycles[i].trace;
        if (!trace.empty()) store.addExternal(cycleTraceId(id, i), trace);
      }
      catalog->drives_.push_back(std::move(entry));
    }
  }
  return catalog;
}

Checked<DriveEntry*> DriveCatalog::drive(const std::string& id) const {
  for (const auto& d : drives_) {
    if (d->id == id) return d.get();
  }
  return notFound("drive", "no drive '" + id.substr(0, 100) + "' (GET /api/v1/drives lists them)");
}

json DriveCatalog::summaryJson(const DriveEntry& d) {
  const DriveRecord& r = d.session.record();
  return {{"id", d.id},
          {"scenario", r.scenario},
          {"index", r.index},
          {"mode", std::string(modeName(r.mode))},
          {"hypotheses", r.hypotheses},
          {"cycle_hz", r.cycleHz},
          {"outcome", r.outcome},
          {"message", r.message},
          {"cycles", r.cycles.size()},
          {"time", r.time},
          {"distance", r.distance},
          {"collisions", r.collisions},
          {"side_switches", r.sideSwitches}};
}

json DriveCatalog::indexJson(const DriveEntry& d) {
  json j = summaryJson(d);
  auto& cycles = j["cycle_list"] = json::array();
  const DriveRecord& r = d.session.record();
  for (std::size_t i = 0; i < r.cycles.size(); ++i) {
    const RecordedCycle& c = r.cycles[i];
    json cj = {{"cycle", c.cycle},
               {"time", c.time},
               {"state", pose(c.state)},
               {"status", c.status},
               {"followed", c.followed},
               {"planning_time", c.planningTime},
               {"expansions", c.expansions},
               {"trace", c.trace.empty() ? json(nullptr) : json(cycleTraceId(d.id, i))}};
    if (c.compared) cj["vs_previous"] = {{"mean_deviation", c.meanDeviation}, {"side_switches", c.sideSwitches}};
    cycles.push_back(std::move(cj));
  }
  return j;
}

}  // namespace hyposcope::server
