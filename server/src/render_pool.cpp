#include "render_pool.hpp"

#include <optional>

#include "hyposcope/render/offscreen.hpp"
#include "hyposcope/world/png_codec.hpp"

namespace hyposcope::server {

namespace {
double msSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}
}  // namespace

RenderPool::RenderPool(int workers, std::size_t maxQueued) : maxQueued_(maxQueued) {
  for (int i = 0; i < std::max(1, workers); ++i) {
    threads_.emplace_back([this, i] { work(static_cast<std::size_t>(i)); });
  }
}

RenderPool::~RenderPool() { shutdown(); }

void RenderPool::waitReady() {
  std::unique_lock lock(mutex_);
  ready_.wait(lock, [&] { return started_ == threads_.size(); });
}

bool RenderPool::available() const {
  const std::lock_guard lock(mutex_);
  return working_ > 0;
}

std::string RenderPool::description() const {
  const std::lock_guard lock(mutex_);
  if (working_ > 0) return std::to_string(working_) + " render worker(s): " + description_;
  return "no PNG rendering: " + failure_;
}

std::future<Result<RenderedPng>> RenderPool::submit(Scene scene, int width, int height) {
  std::promise<Result<RenderedPng>> promise;
  auto future = promise.get_future();
  const std::lock_guard lock(mutex_);
  if (stopping_) {
    promise.set_value(makeError(ErrorKind::Unsupported, "the server is shutting down"));
  } else if (started_ == threads_.size() && working_ == 0) {
    promise.set_value(makeError(ErrorKind::Unsupported, "PNG snapshots are unavailable here (" + failure_ +
                                                            "); ask for snapshot.svg instead"));
  } else if (queue_.size() >= maxQueued_) {
    promise.set_value(makeError(ErrorKind::TooLarge, "the render queue is full (" + std::to_string(maxQueued_) +
                                                         " snapshots waiting); retry shortly"));
  } else {
    queue_.push_back(Job{std::move(scene), width, height, std::chrono::steady_clock::now(), std::move(promise)});
    wake_.notify_one();
  }
  return future;
}

void RenderPool::shutdown() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
    wake_.notify_all();
  }
  for (auto& t : threads_) {
    if (t.joinable()) t.join();
  }
}

void RenderPool::work(std::size_t index) {
  // The renderer lives and dies on this thread: its EGL context is current here only.
  std::optional<render::OffscreenRenderer> renderer;
  {
    auto r = render::OffscreenRenderer::create();
    const std::lock_guard lock(mutex_);
    if (r) {
      renderer.emplace(std::move(*r));
      ++working_;
      if (index == 0) description_ = renderer->context().description() + "; " + renderer->glInfo().renderer;
    } else {
      failure_ = r.error().message;
    }
    ++started_;
    ready_.notify_all();
  }
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;
      job = std::move(queue_.front());
      queue_.pop_front();
    }
    if (!renderer) {
      job.promise.set_value(makeError(ErrorKind::Unsupported, "this render worker has no EGL context: " + failure_));
      continue;
    }
    RenderedPng out;
    out.timing.queueMs = msSince(job.queued);
    const auto t0 = std::chrono::steady_clock::now();
    auto image = renderer->render(job.scene, job.width, job.height);
    out.timing.renderMs = msSince(t0);
    if (!image) {
      job.promise.set_value(image.error());
      continue;
    }
    const auto t1 = std::chrono::steady_clock::now();
    auto png = encodePng(*image, PngEffort::Fast);
    out.timing.encodeMs = msSince(t1);
    if (!png) {
      job.promise.set_value(png.error());
      continue;
    }
    out.bytes = std::move(*png);
    job.promise.set_value(std::move(out));
  }
}

}  // namespace hyposcope::server
