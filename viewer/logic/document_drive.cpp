// The cycle axis of the viewer's document: a recorded drive opened as its cycles' searches, one
// at a time, the event carried across a change of cycle, and the drive played cycle by cycle.
#include "document.hpp"

namespace hyposcope::viewer {

bool ViewerDocument::openDrive(const std::filesystem::path& path) {
  auto d = DriveSession::open(path);
  if (!d) {
    inform(Message::Level::Error, "cannot open drive " + path.string() + ": " + d.error().message);
    return false;
  }
  auto first = d->openCycle(0);
  if (!first) {
    inform(Message::Level::Error, "cannot open drive " + path.string() + ": " + first.error().describe());
    return false;
  }
  drive_ = std::make_unique<DriveSession>(std::move(*d));
  cycle_ = 0;
  drivePlaying = false;
  recent.add(path);
  adopt(std::move(*first), cycleLabel(0), std::nullopt);
  const DriveRecord& r = drive_->record();
  inform(Message::Level::Info, "opened drive " + path.string() + ": " + r.scenario + ", " + std::string(modeName(r.mode)) +
                                   ", " + std::to_string(r.cycles.size()) + " cycles, " + r.outcome);
  return true;
}

std::string ViewerDocument::cycleLabel(std::size_t i) const {
  return "cycle " + std::to_string(i) + " of " + std::to_string(drive_ ? drive_->cycleCount() : 0);
}

bool ViewerDocument::selectCycle(std::size_t i) {
  if (!drive_) {
    status = "no drive is open";
    return false;
  }
  if (i >= drive_->cycleCount()) {
    status = "the drive has cycles 0.." + std::to_string(drive_->cycleCount() - 1);
    return false;
  }
  if (cycle_ && *cycle_ == i) return true;
  auto s = drive_->openCycle(i);
  if (!s) {
    inform(Message::Level::Error, cycleLabel(i) + ": " + s.error().describe());
    return false;
  }
  const std::uint64_t event = current();
  adopt(std::move(*s), cycleLabel(i), std::nullopt, true);
  cycle_ = i;
  moveTo(DriveSession::carryEvent(event, session_->size()));
  return true;
}

void ViewerDocument::stepCycle(int by) {
  if (!drive_ || !cycle_) {
    status = "no drive is open: the cycle keys step through a recorded drive";
    return;
  }
  const auto next = static_cast<long long>(*cycle_) + by;
  if (next < 0 || next >= static_cast<long long>(drive_->cycleCount())) {
    status = by > 0 ? "the drive's last cycle" : "the drive's first cycle";
    return;
  }
  selectCycle(static_cast<std::size_t>(next));
}

void ViewerDocument::leaveDrive() {
  drive_.reset();
  cycle_.reset();
  drivePlaying = false;
}

void ViewerDocument::tickDrive(double seconds) {
  if (!drive_ || !drivePlaying || !cycle_) return;
  driveClock_ += seconds;
  const double period = 1.0 / std::max(0.1, drive_->record().cycleHz);
  while (driveClock_ >= period && drivePlaying) {
    driveClock_ -= period;
    if (*cycle_ + 1 >= drive_->cycleCount() || !selectCycle(*cycle_ + 1)) drivePlaying = false;
  }
}

void ViewerDocument::toggleDrivePlaying() {
  drivePlaying = drive_ && !drivePlaying;
  driveClock_ = 0.0;
}

}  // namespace hyposcope::viewer
