#include "render/run_video.h"

#include <chrono>

#include "render/digit_snapshot.h"
#include "render/offscreen_context.h"
#include "render/scene_model.h"
#include "render/video_encoder.h"

namespace stride::render {
namespace {

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

RunVideo::RunVideo(const Scene& scene, const Corridor& corridor, const control::DigitModel& model,
                   const std::string& path, int width, int height, int fps, const render::ViewOptions& view)
    : scene_(scene), model_(model), view_(view), enabled_(!path.empty()), fps_(fps) {
  if (!enabled_) return;
  first_corridor_ = std::make_shared<const Corridor>(corridor);
  thread_ = std::thread(&RunVideo::renderLoop, this, width, height, fps, path);
  std::unique_lock<std::mutex> lock(mutex_);  // the encoder opened (or failed) before the run starts
  changed_.wait(lock, [&] { return started_ || error_; });
  if (error_) {
    lock.unlock();
    thread_.join();
    std::rethrow_exception(error_);
  }
}

RunVideo::~RunVideo() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = aborted_ = true;  // not finished: the run ended with an exception
    queue_.clear();
  }
  changed_.notify_all();
  thread_.join();
}

void RunVideo::renderLoop(int width, int height, int fps, std::string path) {
  try {
    render::OffscreenContext gl(width, height);  // current on this thread only
    render::VideoOptions vopt;
    vopt.fps = fps;
    render::VideoEncoder encoder(path, width, height, vopt);
    render::SceneModelOptions mopt;
    mopt.offscreen_width = width, mopt.offscreen_height = height;
    std::unique_ptr<render::SceneModel> scene_model;
    std::unique_ptr<render::FrameRenderer> renderer;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      started_ = true;
    }
    changed_.notify_all();
    bool aborted = false;
    for (;;) {
      Job job;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait(lock, [&] { return closed_ || !queue_.empty(); });
        if (queue_.empty()) {  // closed and drained
          aborted = aborted_;
          break;
        }
        job = std::move(queue_.front());
        queue_.pop_front();
      }
      changed_.notify_all();  // room in the queue
      if (job.corridor) {
        renderer.reset();
        scene_model = std::make_unique<render::SceneModel>(scene_, job.corridor.get(), mopt);
        renderer = std::make_unique<render::FrameRenderer>(*scene_model, width, height);
        renderer->setRobotModel(model_.model());
      }
      encoder.addFrame(renderer->render(job.snap, view_));
    }
    if (!aborted) encoder.finish();  // else the encoder's destructor removes its temporary file
  } catch (...) {
    std::lock_guard<std::mutex> lock(mutex_);
    error_ = std::current_exception();
    queue_.clear();
  }
  changed_.notify_all();
}

void RunVideo::push(Job job) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < kQueuedFrames || error_; });
  if (error_) std::rethrow_exception(error_);
  queue_.push_back(std::move(job));
  lock.unlock();
  changed_.notify_all();
}

void RunVideo::add(const control::DigitSimulation& sim, const ReplanningMpc& mpc) {
  if (!enabled_ || sim.time() < next_frame_) return;
  const auto t0 = std::chrono::steady_clock::now();
  Job job;
  if (first_corridor_) {
    job.corridor = std::move(first_corridor_);
  } else if (mpc.events().size() != shown_replans_) {
    job.corridor = std::make_shared<const Corridor>(mpc.corridor());
  }
  shown_replans_ = mpc.events().size();
  job.snap = render::digitSnapshot(sim, scene_.name);
  job.snap.active_polytope = mpc.index();
  job.snap.predicted_path = mpc.prediction();
  render::OverlayDisc disc;  // the robot's safety disc around the COM
  disc.center = job.snap.com, disc.radius = scene_.robot_radius, disc.flat = true, disc.z = 0.015;
  disc.rgba = {0.1f, 0.3f, 0.9f, 0.25f};
  disc.tag = "robot-disc";
  job.snap.discs.push_back(disc);
  push(std::move(job));
  next_frame_ += 1.0 / fps_;
  seconds_ += since(t0);
}

void RunVideo::finish() {
  if (!thread_.joinable()) return;
  const auto t0 = std::chrono::steady_clock::now();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }
  changed_.notify_all();
  thread_.join();
  seconds_ += since(t0);
  if (error_) std::rethrow_exception(error_);
}

}  // namespace stride::render
