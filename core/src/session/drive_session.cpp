#include "hyposcope/session/drive_session.hpp"

#include <algorithm>

#include "hyposcope/world/map_io.hpp"

namespace hyposcope {

Result<DriveSession> DriveSession::open(const std::filesystem::path& path) {
  auto record = readDriveRecord(path);
  if (!record) return record.error();
  if (record->cycles.empty()) return makeError(ErrorKind::Invalid, path.string() + ": the drive has no cycles");
  return DriveSession(std::move(record).value());
}

std::optional<std::size_t> DriveSession::cycleOfTrace(const std::filesystem::path& trace) const {
  std::error_code ec;
  for (std::size_t i = 0; i < record_.cycles.size(); ++i) {
    const auto& t = record_.cycles[i].trace;
    if (!t.empty() && std::filesystem::equivalent(t, trace, ec)) return i;
  }
  return std::nullopt;
}

Result<DebugSession> DriveSession::openCycle(std::size_t i) const {
  if (i >= record_.cycles.size()) {
    return makeError(ErrorKind::Invalid, "cycle " + std::to_string(i) + " is past the drive's " +
                                             std::to_string(record_.cycles.size()) + " cycles");
  }
  const RecordedCycle& c = record_.cycles[i];
  if (c.trace.empty()) {
    return makeError(ErrorKind::Invalid, "cycle " + std::to_string(c.cycle) + " has no trace (drive recorded without --out?)");
  }
  return DebugSession::openFile(c.trace);
}

std::uint64_t DriveSession::carryEvent(std::uint64_t event, std::uint64_t size) {
  return size == 0 ? 0 : std::min(event, size - 1);
}

std::shared_ptr<const CostMap> DriveSession::map(const std::filesystem::path& file, std::string* missing) {
  auto it = maps_.find(file);
  if (it == maps_.end()) {
    auto read = readRosMap(file);
    std::shared_ptr<const CostMap> m;
    if (read) {
      m = std::make_shared<const CostMap>(std::move(read).value());
    } else if (missing) {
      *missing = read.error().message;
    }
    // Keep a window of recent maps: a long drive has hundreds.
    if (maps_.size() > 16) maps_.clear();
    it = maps_.emplace(file, std::move(m)).first;
  }
  if (!it->second && missing && missing->empty()) *missing = file.string() + ": could not be read";
  return it->second;
}

Result<Scene> DriveSession::playbackScene(std::size_t i, std::string* missing) {
  if (i >= record_.cycles.size()) {
    return makeError(ErrorKind::Invalid, "cycle " + std::to_string(i) + " is past the drive's " +
                                             std::to_string(record_.cycles.size()) + " cycles");
  }
  if (!truthRead_ && record_.truthMap) {
    auto read = readRosMap(*record_.truthMap);
    if (read) truth_ = std::make_shared<const CostMap>(std::move(read).value());
    else if (missing) *missing = read.error().message;
    truthRead_ = true;
  }
  const RecordedCycle& c = record_.cycles[i];
  std::shared_ptr<const CostMap> newest = c.maps.empty() ? nullptr : map(c.maps.front(), missing);
  return drivePlaybackScene(record_, i, truth_, std::move(newest));
}

}  // namespace hyposcope
