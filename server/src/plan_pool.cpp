#include "plan_pool.hpp"

#include <algorithm>
#include <chrono>

namespace hyposcope::server {

namespace {
// How often a worker takes the planner's events into the session: often enough that a page
// polling at 4 Hz sees the search grow smoothly, rarely enough to cost nothing measurable.
constexpr auto kRefreshPeriod = std::chrono::milliseconds(25);
}  // namespace

PlanPool::PlanPool(TraceStore& store, int workers, int queueCapacity, ObserverFactory observer)
    : store_(store),
      observer_(std::move(observer)),
      workers_(static_cast<std::size_t>(std::max(1, workers))),
      capacity_(static_cast<std::size_t>(std::max(0, queueCapacity))) {
  for (std::size_t i = 0; i < workers_; ++i) threads_.emplace_back([this] { work(); });
}

PlanPool::~PlanPool() { shutdown(); }

Checked<std::size_t> PlanPool::submit(std::shared_ptr<TraceEntry> entry) {
  const std::lock_guard lock(mutex_);
  if (stopping_) return ApiError{503, "", "the server is shutting down"};
  if (running_ + queue_.size() >= workers_ + capacity_) {
    return ApiError{429, "", "too many plans: " + std::to_string(running_) + " running and " +
                                 std::to_string(queue_.size()) + " queued (at most " +
                                 std::to_string(workers_ + capacity_) + "); retry when one ends"};
  }
  queue_.push_back(std::move(entry));
  wake_.notify_one();
  return queue_.size();
}

void PlanPool::cancel(TraceEntry& entry) {
  entry.cancelRequested = true;
  bool wasQueued = false;
  {
    const std::lock_guard lock(mutex_);
    auto it = std::find_if(queue_.begin(), queue_.end(), [&](const auto& e) { return e.get() == &entry; });
    if (it != queue_.end()) {
      queue_.erase(it);
      wasQueued = true;
    }
  }
  const std::lock_guard lock(entry.mutex);
  if (wasQueued) entry.phase = PlanPhase::Cancelled;
  if (entry.session) entry.session->cancel();
}

void PlanPool::stopAccepting() {
  std::deque<std::shared_ptr<TraceEntry>> dropped;
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
    dropped.swap(queue_);
    wake_.notify_all();
  }
  // Running plans see stopping_ within one refresh period and cancel their sessions.
  for (auto& e : dropped) {
    e->cancelRequested = true;
    const std::lock_guard lock(e->mutex);
    e->phase = PlanPhase::Cancelled;
    e->failure = "cancelled before it started: the server shut down";
  }
}

void PlanPool::shutdown() {
  stopAccepting();
  for (auto& t : threads_) {
    if (t.joinable()) t.join();
  }
}

std::size_t PlanPool::running() const {
  const std::lock_guard lock(mutex_);
  return running_;
}

std::size_t PlanPool::queued() const {
  const std::lock_guard lock(mutex_);
  return queue_.size();
}

std::size_t PlanPool::positionOf(const TraceEntry& entry) const {
  const std::lock_guard lock(mutex_);
  for (std::size_t i = 0; i < queue_.size(); ++i) {
    if (queue_[i].get() == &entry) return i + 1;
  }
  return 0;
}

void PlanPool::work() {
  for (;;) {
    std::shared_ptr<TraceEntry> entry;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopping
      entry = std::move(queue_.front());
      queue_.pop_front();
      ++running_;
    }
    runPlan(*entry);
    const std::lock_guard lock(mutex_);
    --running_;
  }
}

void PlanPool::runPlan(TraceEntry& entry) {
  {
    const std::lock_guard lock(entry.mutex);
    if (entry.cancelRequested) {
      entry.phase = PlanPhase::Cancelled;
      return;
    }
    SessionPlanOptions options;
    options.traceFile = entry.file;
    options.timeLimit = entry.plan->timeLimit;
    if (observer_) options.observer = observer_(entry.id);
    auto session = DebugSession::plan(*entry.plan->prepared, options);
    if (!session) {
      entry.phase = PlanPhase::Failed;
      entry.failure = session.error().message;
      return;
    }
    entry.session.emplace(std::move(*session));
    entry.phase = PlanPhase::Planning;
    store_.noteOpened(entry);
  }
  for (;;) {
    std::this_thread::sleep_for(kRefreshPeriod);
    bool stop = false;
    {
      const std::lock_guard lock(mutex_);
      stop = stopping_;
    }
    const std::lock_guard lock(entry.mutex);
    if (stop || entry.cancelRequested) entry.session->cancel();
    entry.session->refresh();
    settlePlanPhase(entry);
    if (entry.phase == PlanPhase::Planning) continue;
    return;
  }
}

}  // namespace hyposcope::server
