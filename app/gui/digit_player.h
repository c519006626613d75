#pragma once
// The Digit run of the GUI: Digit in MuJoCo walking the safe corridor, driven by the sequential MPC
// (loop::runCorridor, the run of `stride run --robot digit`), on a worker thread, as MuJoCo's `simulate` keeps
// physics apart from drawing. The run's observer, called after every physics step, copies a DigitFrame (what the
// view and the plot window show) under a mutex at the display rate, and paces the simulation: while paused it
// waits on a condition variable; unless the speed is "max" it keeps simulated time at speed x wall time. The UI
// only reads the latest frame. runCorridor has no cancel hook: stop() makes the observer throw a private exception,
// which the worker catches. Scene edits reach the run through a mailbox (edit()) that runCorridor polls; it
// re-plans the corridor from Digit's COM and the frame carries the corridor in force.
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "loop/corridor_run.h"
#include "render/snapshot.h"

namespace stride::app::gui {

/// One frame of a Digit run, copied from the simulation by the worker.
struct DigitFrame {
  /// digitSnapshot (render/digit_snapshot.h): the robot's qpos, the COM path, the feet and the swing target, the
  /// chart's last 10 s, the HUD; active_polytope is i of the running MPC(i).
  render::FrameSnapshot frame;
  double t = 0;               ///< s, simulated (the frame's time)
  int steps = 0;              ///< touchdowns so far
  int mpc_index = 0;          ///< i of MPC(i)
  std::string phase;          ///< the gait phase (stand, shift, single, settle)
  double tracking_error = 0;  ///< m, |COM - LIP reference| now
  /// |COM - LIP reference| of every 4th control tick (100 Hz) since walking began (s, m): the plot window's series.
  std::vector<float> error_t, error;
  std::vector<float> solve_ms;  ///< ms, every MPC solve so far (15 Hz during each step, one at each step start)
  /// Simulated s per wall s while not paused (the pacing's waits count: at speed 1 it is about 1).
  double real_time_factor = 0;
  /// The corridor in force: the run's first, then each re-plan's (the same object until the next re-plan).
  std::shared_ptr<const Corridor> corridor;
  /// The run's re-plans so far (edits and, with ReplanOptions::enabled, the COM leaving H_i).
  std::vector<ReplanEvent> replans;
  /// The pushes begun so far (scheduled, and given with push(), each starting at the physics step that took it).
  std::vector<loop::Push> pushes;
};

/// How a Digit run ended (loop::CorridorRunResult's outcome), or why it could not run.
struct DigitOutcome {
  bool failed = false;  ///< runCorridor threw (reason: its message); `outcome` is meaningless then
  loop::RunOutcome outcome = loop::RunOutcome::Timeout;
  std::string reason;
  double time = 0;  ///< s, simulated
  int steps = 0;
};

class DigitPlayer {
 public:
  ~DigitPlayer();
  /// Starts the run of `scene` through `corridor` (built with
  /// options.mpc.pipeline; both copied) on a worker thread, playing, or paused after its first physics step.
  /// `model` must outlive the run. Stops any earlier run.
  void start(const control::DigitModel& model, const Scene& scene, const Corridor& corridor,
             const loop::CorridorRunOptions& options, bool paused);
  /// Aborts the worker (wakes it if paused), joins it and forgets the run.
  void stop();
  /// The scene was edited: the run re-plans from Digit's COM on `scene` (its start is ignored) before its next
  /// physics step, or at once while paused; the frame then shows the new corridor and the ReplanEvent. An edit
  /// not yet taken is replaced by a newer one.
  void edit(const Scene& scene);
  /// Pushes the torso with `push.force` for `push.duration` s from the next physics step (its `t` is ignored; while
  /// paused, from the step the run resumes with); recorded in the frames and the result.
  void push(const loop::Push& push);

  /// A run was started and not stopped (it may have ended: outcome()).
  bool active() const { return worker_.joinable(); }
  /// The latest frame (a copy; empty frame before the first physics step).
  DigitFrame frame() const;
  /// How the run ended, once it has.
  std::optional<DigitOutcome> outcome() const;
  /// The ended run's result and options (the report's), once it has ended without an error; else nullptr.
  std::shared_ptr<const loop::CorridorRunResult> result() const;
  const loop::CorridorRunOptions& options() const { return options_; }
  /// True when the worker waits for the UI: paused (at a runFor() target or by pause()) or ended.
  bool settled() const;

  bool playing() const;
  void play();
  /// Pauses at the next physics step (its frame is then copied, exact).
  void pause();
  /// Plays `dt` s of simulated time, then pauses (Step: dt = T; scripts): from the target of the pause it is in (a
  /// run started paused is at 0), else from where the simulation is.
  void runFor(double dt);
  /// Simulated s per wall s when playing (0.1-10); `max`: as fast as the simulation goes.
  void setSpeed(double speed, bool max);
  double speed() const;
  bool maxSpeed() const;

 private:
  struct Aborted {};  ///< thrown by the observer on stop(), caught by the worker
  void work(const control::DigitModel& model, Scene scene, Corridor corridor, loop::CorridorRunOptions options);
  /// The run's observer: publishes frames, pauses, paces; throws Aborted on stop().
  void observe(const control::DigitSimulation& sim, const ReplanningMpc& mpc);
  /// runCorridor's SceneEdits: the pending edit, taken.
  std::optional<Scene> takeEdit();
  /// runCorridor's PushRequests: the pending pushes, taken, beginning at t.
  std::vector<loop::Push> takePushes(double t);
  /// Appends the samples of `trace` and the solve times not in the plot series yet.
  void extendSeries(const control::DigitTrace& trace, const std::vector<double>& mpc_ms);
  /// The frame of `sim` now, with the plot series extended.
  DigitFrame take(const control::DigitSimulation& sim, const ReplanningMpc& mpc);

  std::thread worker_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  // shared with the worker, under mutex_
  DigitFrame latest_;
  std::optional<DigitOutcome> outcome_;
  std::optional<Scene> edit_;  ///< posted by edit(), taken by the worker
  std::vector<loop::Push> pending_pushes_;  ///< posted by push(), taken by the worker
  std::shared_ptr<const loop::CorridorRunResult> result_;
  bool abort_ = false, paused_ = false, waiting_ = false, reanchor_ = false;
  std::optional<double> run_for_;   ///< s: set by runFor(), turned into pause_at_ by the worker
  std::optional<double> pause_at_;  ///< s, simulated: pause at the first physics step at or after it
  double speed_ = 1.0;
  bool max_ = false;
  // the worker's own
  std::chrono::steady_clock::time_point anchor_wall_, last_publish_, active_since_;
  double anchor_sim_ = 0, published_t_ = -1, previous_t_ = 0, active_wall_ = 0, active_sim_ = 0, active_sim_since_ = 0;
  size_t next_sample_ = 0, next_solve_ = 0, published_replans_ = 0;
  std::shared_ptr<const Corridor> corridor_;  ///< the corridor in force, as the frames carry it
  std::vector<loop::Push> pushes_;            ///< begun so far, as the frames carry them
  loop::CorridorRunOptions options_;          ///< of the run (set before the worker starts)
  std::vector<float> error_t_, error_, solve_ms_;
  std::string title_;
};

}  // namespace stride::app::gui
