#pragma once
// The video of a Digit run (`stride run --video`, stride.run_digit(video=...)): a frame every 1 / fps s of simulated time, with the corridor in
// force (the scene model holds the corridor's polytopes, so it is rebuilt when a re-plan replaces the corridor), the
// active polytope, the MPC's prediction and the robot's safety disc.
//
// Rendering runs beside the simulation, as MuJoCo's `simulate` keeps physics apart from drawing: the simulation
// thread only takes the frame's snapshot (render/digit_snapshot.h) and queues it; one render thread, which owns the
// OSMesa context, the scene model and the encoder, draws and encodes the snapshots in order. The queue is bounded
// (kQueuedFrames), so a simulation faster than the renderer waits for it and memory stays bounded. The frames are
// the same whatever the threads' timing.
#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "control/digit/digit_model.h"
#include "control/sim/digit_simulation.h"
#include "planner/corridor/corridor.h"
#include "planner/mpc/replanning.h"
#include "planner/scene/scene.h"
#include "render/snapshot.h"
#include "render/view.h"

namespace stride::render {

class RunVideo {
 public:
  /// Snapshots waiting for the render thread at most (each ~100 kB on a long walk).
  static constexpr size_t kQueuedFrames = 16;

  /// Opens the encoder for `path` (empty: no video, every call does nothing) and starts the render thread.
  RunVideo(const Scene& scene, const Corridor& corridor, const control::DigitModel& model, const std::string& path,
           int width, int height, int fps, const render::ViewOptions& view);
  /// Without finish() (the run ended with an exception, e.g. a Ctrl-C from Python): drops the queued frames and
  /// writes no file.
  ~RunVideo();
  RunVideo(const RunVideo&) = delete;
  RunVideo& operator=(const RunVideo&) = delete;

  /// The run's observer: queues a frame when its time has come (waits while the queue is full).
  void add(const control::DigitSimulation& sim, const ReplanningMpc& mpc);
  /// Renders what is queued and closes the file; rethrows the render thread's error.
  void finish();
  /// Wall s the simulation thread spent on the video (taking snapshots, waiting for room, finishing).
  double seconds() const { return seconds_; }

 private:
  struct Job {
    render::FrameSnapshot snap;
    std::shared_ptr<const Corridor> corridor;  ///< non-null: the scene model is rebuilt with it first
  };
  void renderLoop(int width, int height, int fps, std::string path);
  void push(Job job);

  const Scene& scene_;
  const control::DigitModel& model_;
  render::ViewOptions view_;
  bool enabled_ = false;
  size_t shown_replans_ = 0;
  double next_frame_ = 0, seconds_ = 0, fps_ = 30;
  std::shared_ptr<const Corridor> first_corridor_;

  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  bool closed_ = false, started_ = false, aborted_ = false;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace stride::render
