// The recorded drives the server was started with (--drives DIR: DIR/drive.json, or every
// sub-folder holding one). Each drive's cycles are searches whose traces the trace store serves
// under "<drive>.c0017"; the catalog adds the cycle axis: the drive's index and the playback
// picture of a cycle (docs/drives.md).
#pragma once

#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hyposcope/session/drive_session.hpp"
#include "http_reply.hpp"

namespace hyposcope::server {

class TraceStore;

struct DriveEntry {
  std::string id;  // the folder's name (made unique with -2, -3 ...)
  std::mutex mutex;  // guards session (its map cache)
  DriveSession session;
  explicit DriveEntry(std::string id, DriveSession s) : id(std::move(id)), session(std::move(s)) {}
};

class DriveCatalog {
 public:
  // Reads every drive and registers its cycles' traces with `store`; fails naming the folder
  // that holds no readable drive.json.
  [[nodiscard]] static Result<std::unique_ptr<DriveCatalog>> open(const std::vector<std::filesystem::path>& dirs,
                                                                  TraceStore& store);

  [[nodiscard]] const std::vector<std::unique_ptr<DriveEntry>>& drives() const { return drives_; }
  [[nodiscard]] Checked<DriveEntry*> drive(const std::string& id) const;
  // The trace id of cycle i of a drive.
  [[nodiscard]] static std::string cycleTraceId(const std::string& drive, std::size_t i);

  [[nodiscard]] static nlohmann::json summaryJson(const DriveEntry& d);
  [[nodiscard]] static nlohmann::json indexJson(const DriveEntry& d);

 private:
  std::vector<std::unique_ptr<DriveEntry>> drives_;
};

}  // namespace hyposcope::server
