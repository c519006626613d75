#pragma once
// Video frames drawn on N render threads and delivered in order. Each thread makes its own offscreen context
// (render/offscreen_context.h), its own SceneModel and FrameRenderer (MuJoCo's rendering state belongs to one
// context), and rebuilds them when a frame's corridor is not the one its model holds. The frames reach one sink
// (the encoder), one call at a time, in the order they were submitted, through a reorder buffer. Memory is
// bounded: submit() waits while window(threads) frames are submitted and not yet delivered. A frame depends only
// on its job, so the sink receives the same images for any number of threads.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "planner/corridor/corridor.h"
#include "planner/scene/scene.h"
#include "render/image.h"
#include "render/scene_model.h"
#include "render/snapshot.h"
#include "render/view.h"

namespace stride::render {

struct RenderJob {
  FrameSnapshot snapshot;
  std::shared_ptr<const Corridor> corridor;  ///< the scene model's corridor (null: none)
  int repeat = 1;                            ///< times the sink receives the frame (a held frame)
};

struct RenderPoolOptions {
  int width = 1280, height = 720;
  int threads = 1;
  SceneModelOptions model;          ///< its offscreen size is set to width x height
  ViewOptions view;
  const mjModel* robot = nullptr;   ///< drawn posed by FrameSnapshot::robot_qpos (FrameRenderer::setRobotModel)
};

class RenderPool {
 public:
  using Sink = std::function<void(const Image&)>;
  /// Frames submitted and not yet delivered, at most.
  static size_t window(int threads) { return std::max<size_t>(16, 4 * static_cast<size_t>(threads)); }

  /// Starts the threads; returns once each has made its context, or throws the first error. `scene` and the
  /// robot model must outlive the pool.
  RenderPool(const Scene& scene, const RenderPoolOptions& options, Sink sink);
  /// Stops the threads; frames not yet delivered are dropped.
  ~RenderPool();
  RenderPool(const RenderPool&) = delete;
  RenderPool& operator=(const RenderPool&) = delete;

  /// Queues a frame (waits for room); rethrows a render thread's or the sink's error.
  void submit(RenderJob job);
  /// Waits until every submitted frame is delivered and stops the threads; rethrows an error.
  void finish();
  /// Per submitted frame, in order: ms its thread took to draw it and read it back (after finish()).
  const std::vector<double>& renderMilliseconds() const { return render_ms_; }

 private:
  struct Done {
    Image image;
    int repeat = 1;
  };
  void work();
  void deliver(size_t frame, Done done);
  void fail(std::exception_ptr e);
  void stop();

  const Scene& scene_;
  RenderPoolOptions options_;
  Sink sink_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::pair<size_t, RenderJob>> queue_;
  std::map<size_t, Done> done_;  // the reorder buffer
  size_t submitted_ = 0, delivered_ = 0;
  int started_ = 0;
  bool closed_ = false, abandoned_ = false, delivering_ = false;
  std::exception_ptr error_;
  std::vector<double> render_ms_;
  std::vector<std::thread> threads_;
};

}  // namespace stride::render
