#pragma once
// The LIP run of the GUI: plans it (runSequentialMpc) on a worker thread, so the window stays live, and plays it
// back on a clock the UI controls (play, pause, single step, reset, speed). The UI only reads snapshots of the
// finished plan (lipSnapshot), as MuJoCo's `simulate` separates physics from drawing.
#include <future>
#include <memory>
#include <optional>
#include <string>

#include "planner/mpc/sequential_mpc.h"
#include "render/snapshot.h"

namespace stride::gui {

class LipPlayer {
 public:
  ~LipPlayer();
  /// Starts planning the run of `scene` through `corridor` (copied) on a worker thread; forgets any earlier run.
  void start(const Scene& scene, const Corridor& corridor, const SequentialMpcOptions& options);
  void clear();

  /// True while the worker plans.
  bool planning() const { return future_.valid(); }
  /// Collects the worker's result when it is done (call once per frame). A planning exception becomes error().
  void poll();
  /// Blocks until the worker is done (scripts).
  void wait();
  bool ready() const { return plan_ != nullptr; }
  const std::string& error() const { return error_; }
  const PlanResult& plan() const { return *plan_; }

  bool playing() const { return playing_; }
  void play() { playing_ = ready(); }
  void pause() { playing_ = false; }
  void reset() { t_ = 0; }
  /// Advances the clock by one LIP step (T).
  void step();
  /// Advances the clock by wall time dt x speed when playing; stops at the end.
  void tick(double dt);
  /// Moves the clock by `dt` s of run time, clamped to [0, duration()].
  void advance(double dt);
  double time() const { return t_; }
  double duration() const;
  double speed = 1.0;  ///< run seconds per wall second

  /// The frame at the clock's time (requires ready()).
  FrameSnapshot snapshot() const;
  const Corridor& corridor() const { return corridor_; }
  const SequentialMpcOptions& options() const { return options_; }

 private:
  Scene scene_;
  Corridor corridor_;
  SequentialMpcOptions options_;
  std::future<PlanResult> future_;
  std::unique_ptr<PlanResult> plan_;
  std::string error_;
  bool playing_ = false;
  double t_ = 0;
};

}  // namespace stride::gui
