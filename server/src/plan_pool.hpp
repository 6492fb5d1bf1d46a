// Plans on a bounded pool: `workers` plans run at once, `queue` more wait, and a request beyond
// both is refused (429). A worker starts the entry's DebugSession::plan, then keeps taking what
// the planner produced into the session (refresh() under the entry's lock, every few ms) until
// the plan ends, so a page polling the trace sees it grow. shutdown() cancels everything and
// waits for the running plans to end, so their trace files are finished and stay readable.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "trace_store.hpp"

namespace hyposcope::server {

class PlanPool {
 public:
  using ObserverFactory = std::function<std::shared_ptr<TraceSink>(const std::string& traceId)>;
  // `observer` (may be empty) gives each plan an extra sink (ServerOptions::planObserver).
  PlanPool(TraceStore& store, int workers, int queueCapacity, ObserverFactory observer = {});
  ~PlanPool();
  PlanPool(const PlanPool&) = delete;
  PlanPool& operator=(const PlanPool&) = delete;

  // Queues a plan entry (phase Queued, plan set); 429 when every worker and queue slot is taken,
  // 503 once shutting down.
  [[nodiscard]] Checked<std::size_t> submit(std::shared_ptr<TraceEntry> entry);
  // Asks a queued or running plan to stop. The caller must not hold entry.mutex.
  void cancel(TraceEntry& entry);
  // Refuses new plans, cancels the queued ones and asks the running ones to stop; returns at once.
  void stopAccepting();
  // stopAccepting(), then waits for the running plans to end. Idempotent.
  void shutdown();

  [[nodiscard]] std::size_t running() const;
  [[nodiscard]] std::size_t queued() const;
  [[nodiscard]] std::size_t capacity() const { return workers_ + capacity_; }
  // 1-based position of a queued entry, 0 when it is not waiting.
  [[nodiscard]] std::size_t positionOf(const TraceEntry& entry) const;

 private:
  void work();
  void runPlan(TraceEntry& entry);

  TraceStore& store_;
  ObserverFactory observer_;
  std::size_t workers_;
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::shared_ptr<TraceEntry>> queue_;
  std::size_t running_ = 0;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace hyposcope::server
