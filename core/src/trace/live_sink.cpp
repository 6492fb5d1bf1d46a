#include "hyposcope/trace/live_sink.hpp"

#include <iterator>

namespace hyposcope {

void LiveTraceBuffer::record(const Event& event) {
  pending_.push_back(event);
  if (pending_.size() >= kBatch) publish();
}

void LiveTraceBuffer::publish() {
  const std::lock_guard lock(mutex_);
  if (published_.empty()) {
    published_.swap(pending_);
  } else {
    published_.insert(published_.end(), std::make_move_iterator(pending_.begin()),
                      std::make_move_iterator(pending_.end()));
  }
  pending_.clear();
  pending_.reserve(kBatch);
}

void LiveTraceBuffer::finish() {
  publish();
  const std::lock_guard lock(mutex_);
  finished_ = true;
}

bool LiveTraceBuffer::drain(std::vector<Event>& out) {
  std::vector<Event> taken;
  bool done = false;
  {
    const std::lock_guard lock(mutex_);
    taken.swap(published_);
    done = finished_;
  }
  if (out.empty()) {
    out.swap(taken);
  } else {
    out.insert(out.end(), std::make_move_iterator(taken.begin()), std::make_move_iterator(taken.end()));
  }
  return done;
}

}  // namespace hyposcope
