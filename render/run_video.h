#pragma once
// The video of a Digit run (`stride run --video`, `stride.run_digit(video=...)`): a frame every 1 / fps s of
// simulated time, with the corridor in force (the scene model holds the corridor's polytopes, so it is rebuilt when
// a re-plan replaces the corridor), the active polytope, the MPC's prediction and the robot's safety disc.
//
// Rendering runs beside the simulation, as MuJoCo's `simulate` keeps physics apart from drawing: the simulation
// thread only takes the frame's snapshot (render/digit_snapshot.h) and submits it to a pool of render threads
// (render/render_pool.h: each with its own context and scene model; the frames encoded in order; at most
// RenderPool::window frames in flight, so a simulation faster than the renderers waits and memory stays bounded).
// The frames are the same whatever the threads' number and timing.
#include <memory>
#include <optional>
#include <string>

#include "control/digit/digit_model.h"
#include "control/sim/digit_simulation.h"
#include "planner/corridor/corridor.h"
#include "planner/mpc/replanning.h"
#include "planner/scene/scene.h"
#include "render/render_pool.h"
#include "render/video_encoder.h"
#include "render/view.h"

namespace stride::render {

class RunVideo {
 public:
  /// Opens the encoder for `path` (empty: no video, every call does nothing) and starts `threads` render threads.
  RunVideo(const Scene& scene, const Corridor& corridor, const control::DigitModel& model, const std::string& path,
           int width, int height, int fps, const render::ViewOptions& view, int threads);
  /// Without finish() (the run ended with an exception, e.g. a Ctrl-C from Python): the pool stops, the queued
  /// frames are dropped and no file is written (the encoder's destructor removes its temporary file).
  ~RunVideo() = default;
  RunVideo(const RunVideo&) = delete;
  RunVideo& operator=(const RunVideo&) = delete;

  /// The run's observer: submits a frame when its time has come (waits while the pool is full).
  void add(const control::DigitSimulation& sim, const ReplanningMpc& mpc);
  /// Renders what is queued and closes the file; rethrows a render thread's error.
  void finish();
  /// Wall s the simulation thread spent on the video (taking snapshots, waiting for room, finishing).
  double seconds() const { return seconds_; }

 private:
  const Scene& scene_;
  size_t shown_replans_ = 0;
  double next_frame_ = 0, seconds_ = 0, fps_ = 30;
  std::shared_ptr<const Corridor> corridor_;  ///< in force: the frames' scene model is built with it
  std::optional<render::VideoEncoder> encoder_;
  std::optional<render::RenderPool> pool_;     // after the encoder: stopped before it is destroyed
};

}  // namespace stride::render
