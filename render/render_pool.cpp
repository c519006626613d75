#include "render/render_pool.h"

#include <chrono>
#include <mutex>

#include "render/offscreen_context.h"

namespace stride::render {

RenderPool::RenderPool(const Scene& scene, const RenderPoolOptions& options, Sink sink)
    : scene_(scene), options_(options), sink_(std::move(sink)) {
  options_.model.offscreen_width = options.width, options_.model.offscreen_height = options.height;
  const int n = std::max(1, options.threads);
  for (int i = 0; i < n; ++i) threads_.emplace_back(&RenderPool::work, this);
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return started_ == n || error_; });
  if (error_) {
    lock.unlock();
    stop();
    std::rethrow_exception(error_);
  }
}

RenderPool::~RenderPool() { stop(); }

void RenderPool::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    abandoned_ = true;
  }
  changed_.notify_all();
  for (auto& t : threads_)
    if (t.joinable()) t.join();
}

void RenderPool::fail(std::exception_ptr e) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!error_) error_ = e;  // from now on nothing is rendered or delivered
    queue_.clear();
  }
  changed_.notify_all();
}

void RenderPool::work() {
  try {
    OffscreenContext gl(options_.width, options_.height);  // current on this thread only
    std::shared_ptr<const Corridor> built;
    std::unique_ptr<SceneModel> model;
    std::unique_ptr<FrameRenderer> renderer;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++started_;
    }
    changed_.notify_all();
    for (;;) {
      std::pair<size_t, RenderJob> job;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait(lock, [&] { return closed_ || abandoned_ || error_ || !queue_.empty(); });
        if (abandoned_ || error_ || queue_.empty()) break;
        job = std::move(queue_.front());
        queue_.pop_front();
      }
      if (!renderer || job.second.corridor != built) {
        renderer.reset();
        built = job.second.corridor;
        model = std::make_unique<SceneModel>(scene_, built.get(), options_.model);
        renderer = std::make_unique<FrameRenderer>(*model, options_.width, options_.height);
        if (options_.robot) renderer->setRobotModel(options_.robot);
      }
      const auto t0 = std::chrono::steady_clock::now();
      Done done{renderer->render(job.second.snapshot, options_.view), job.second.repeat};
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      {
        std::lock_guard<std::mutex> lock(mutex_);
        render_ms_[job.first] = ms;
      }
      deliver(job.first, std::move(done));
    }
  } catch (...) {
    fail(std::current_exception());
  }
}

void RenderPool::deliver(size_t frame, Done done) {
  std::unique_lock<std::mutex> lock(mutex_);
  done_.emplace(frame, std::move(done));
  if (delivering_) return;  // the thread delivering will take it
  delivering_ = true;
  for (auto it = done_.find(delivered_); it != done_.end() && !error_; it = done_.find(delivered_)) {
    Done next = std::move(it->second);
    done_.erase(it);
    lock.unlock();
    for (int r = 0; r < next.repeat; ++r) sink_(next.image);  // an exception: fail() in work()
    lock.lock();
    ++delivered_;
    changed_.notify_all();
  }
  delivering_ = false;
}

void RenderPool::submit(RenderJob job) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return error_ || submitted_ - delivered_ < window(options_.threads); });
  if (error_) std::rethrow_exception(error_);
  render_ms_.push_back(0);
  queue_.emplace_back(submitted_++, std::move(job));
  lock.unlock();
  changed_.notify_all();
}

void RenderPool::finish() {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    closed_ = true;
    changed_.notify_all();
    changed_.wait(lock, [&] { return error_ || delivered_ == submitted_; });
  }
  stop();
  if (error_) std::rethrow_exception(error_);
}

}  // namespace stride::render
