// DriveSession: the cycle axis of the debugging session. A recorded drive (drive_record.hpp) is a
// sequence of searches, one per cycle; this says which trace is cycle i and opens it as a
// DebugSession, carries the event position across a change of cycle ("cycle 17, event 40 233"),
// and draws the drive's playback (truth, newest map, driven path, plan, vehicle), reading each map
// once. Front ends hold one next to the DebugSession of the cycle they show (docs/session.md).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>

#include "hyposcope/base/result.hpp"
#include "hyposcope/drive/drive_record.hpp"
#include "hyposcope/session/debug_session.hpp"

namespace hyposcope {

class DriveSession {
 public:
  // drive.json or the folder holding it.
  [[nodiscard]] static Result<DriveSession> open(const std::filesystem::path& path);

  [[nodiscard]] const DriveRecord& record() const { return record_; }
  [[nodiscard]] std::size_t cycleCount() const { return record_.cycles.size(); }
  // The cycle whose trace is `trace` (the same file), if any.
  [[nodiscard]] std::optional<std::size_t> cycleOfTrace(const std::filesystem::path& trace) const;
  // Cycle i's search, from its trace file (its problem found from the trace's metadata).
  [[nodiscard]] Result<DebugSession> openCycle(std::size_t i) const;
  // Where `event` lands in a cycle's trace of `size` events: the same index, clamped to the last.
  [[nodiscard]] static std::uint64_t carryEvent(std::uint64_t event, std::uint64_t size);
  // The playback picture of cycle i (drivePlaybackScene); a map that cannot be read is left out
  // and named in `missing` when given.
  [[nodiscard]] Result<Scene> playbackScene(std::size_t i, std::string* missing = nullptr);

 private:
  explicit DriveSession(DriveRecord record) : record_(std::move(record)) {}
  std::shared_ptr<const CostMap> map(const std::filesystem::path& file, std::string* missing);

  DriveRecord record_;
  std::map<std::filesystem::path, std::shared_ptr<const CostMap>> maps_;  // recent newest maps (null: unreadable)
  std::shared_ptr<const CostMap> truth_;
  bool truthRead_ = false;
};

}  // namespace hyposcope
