#include "render/run_video.h"

#include <chrono>

#include "render/digit_snapshot.h"

namespace stride::render {
namespace {

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

RunVideo::RunVideo(const Scene& scene, const Corridor& corridor, const control::DigitModel& model,
                   const std::string& path, int width, int height, int fps, const render::ViewOptions& view,
                   int threads)
    : scene_(scene), fps_(fps) {
  if (path.empty()) return;
  corridor_ = std::make_shared<const Corridor>(corridor);
  render::VideoOptions vopt;
  vopt.fps = fps;
  encoder_.emplace(path, width, height, vopt);
  render::RenderPoolOptions popt;
  popt.width = width, popt.height = height, popt.threads = threads;
  popt.view = view;
  popt.robot = model.model();
  pool_.emplace(scene, popt, [this](const render::Image& frame) { encoder_->addFrame(frame); });
}

void RunVideo::add(const control::DigitSimulation& sim, const ReplanningMpc& mpc) {
  if (!pool_ || sim.time() < next_frame_) return;
  const auto t0 = std::chrono::steady_clock::now();
  if (mpc.events().size() != shown_replans_) corridor_ = std::make_shared<const Corridor>(mpc.corridor());
  shown_replans_ = mpc.events().size();
  render::RenderJob job;
  job.corridor = corridor_;
  job.snapshot = render::digitSnapshot(sim, scene_.name);
  job.snapshot.active_polytope = mpc.index();
  job.snapshot.predicted_path = mpc.prediction();
  render::OverlayDisc disc;  // the robot's safety disc around the COM
  disc.center = job.snapshot.com, disc.radius = scene_.robot_radius, disc.flat = true, disc.z = 0.015;
  disc.rgba = {0.1f, 0.3f, 0.9f, 0.25f};
  disc.tag = "robot-disc";
  job.snapshot.discs.push_back(disc);
  pool_->submit(std::move(job));
  next_frame_ += 1.0 / fps_;
  seconds_ += since(t0);
}

void RunVideo::finish() {
  if (!pool_) return;
  const auto t0 = std::chrono::steady_clock::now();
  pool_->finish();
  encoder_->finish();
  pool_.reset();
  seconds_ += since(t0);
}

}  // namespace stride::render
