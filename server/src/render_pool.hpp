// A fixed pool of render workers, each a thread with its own OffscreenRenderer (its own EGL
// context, made current on that thread only). A job is a scene (a copy: its polyline geometry is
// shared copy-on-write with the session's scene) and a size; the worker draws it and encodes the
// PNG. The queue is bounded: beyond it a request gets 503 rather than waiting without end.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <future>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "hyposcope/base/result.hpp"
#include "hyposcope/scene/scene.hpp"

namespace hyposcope::server {

struct RenderTiming {
  double queueMs = 0.0;   // waiting for a worker
  double renderMs = 0.0;  // drawing and reading back
  double encodeMs = 0.0;  // PNG encoding
};

struct RenderedPng {
  std::vector<std::uint8_t> bytes;
  RenderTiming timing;
};

class RenderPool {
 public:
  RenderPool(int workers, std::size_t maxQueued = 64);
  ~RenderPool();
  RenderPool(const RenderPool&) = delete;
  RenderPool& operator=(const RenderPool&) = delete;

  // Waits until every worker has made its context (or failed to).
  void waitReady();
  // Whether PNG rendering works here; description() says what the workers run on, or why not.
  [[nodiscard]] bool available() const;
  [[nodiscard]] std::string description() const;
  [[nodiscard]] int workers() const { return static_cast<int>(threads_.size()); }

  // ErrorKind::Unsupported without EGL, TooLarge when the queue is full, or the renderer's error.
  [[nodiscard]] std::future<Result<RenderedPng>> submit(Scene scene, int width, int height);
  void shutdown();  // finishes the queued jobs, then stops the workers

 private:
  struct Job {
    Scene scene;
    int width = 0;
    int height = 0;
    std::chrono::steady_clock::time_point queued;
    std::promise<Result<RenderedPng>> promise;
  };
  void work(std::size_t index);

  std::size_t maxQueued_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable ready_;
  std::deque<Job> queue_;
  bool stopping_ = false;
  std::size_t started_ = 0;        // workers that tried to make a context
  std::size_t working_ = 0;        // of those, the ones that have one
  std::string description_;
  std::string failure_;
  std::vector<std::thread> threads_;
};

}  // namespace hyposcope::server
