#pragma once
// The LIP run of the GUI: plans it (runSequentialMpc) on a worker thread, so the window stays live, and plays it
// back on a clock the UI controls (play, pause, single step, reset, speed). The UI only reads snapshots of the
// finished plan (lipSnapshot), as MuJoCo's `simulate` separates physics from drawing. An edit of the obstacles
// (static or moving) or of the goal mid-run re-plans the rest of the run on the worker (replan()): Algorithm 1 from
// the robot's position at the current step to the new scene's goal, then runSequentialMpcFrom on the new scene
// (its moving obstacles on the run's clock); the plan becomes the steps before it plus the new ones.
#include <future>
#include <memory>
#include <optional>
#include <string>

#include "planner/corridor/pipeline.h"
#include "planner/mpc/sequential_mpc.h"
#include "render/snapshot.h"

namespace stride::app::gui {

class LipPlayer {
 public:
  ~LipPlayer();
  /// Starts planning the run of `scene` through `corridor` (copied) on a worker thread; forgets any earlier run.
  void start(const Scene& scene, const Corridor& corridor, const SequentialMpcOptions& options);
  void clear();

  /// True while the worker plans (the run or a re-plan).
  bool planning() const { return future_.valid() || replan_future_.valid(); }
  /// True while the worker re-plans (replan()); the clock stands still meanwhile.
  bool replanning() const { return replan_future_.valid(); }
  /// Collects the worker's result when it is done (call once per frame). A planning exception becomes error(); a
  /// finished re-plan becomes takeReplan().
  void poll();
  /// Blocks until the worker is done (scripts, edits while a re-plan runs).
  void wait();
  bool ready() const { return plan_ != nullptr; }
  const std::string& error() const { return error_; }
  const PlanResult& plan() const { return *plan_; }

  /// True when the run is ready and its clock is past its start and before its end (where an edit re-plans).
  bool midRun() const { return ready() && t_ > 0 && t_ < duration(); }
  /// The plan's step at the clock's time (requires ready() and a plan with steps).
  int currentStep() const;
  /// Re-plans the rest of the run for `scene` (the scene after an edit of its obstacles or goal; the same start,
  /// robot radius and workspace) on the worker thread: from step k = currentStep() (its state x_k, its foot,
  /// t = k T), Algorithm 1 with `corridor_options`, start C x_k and the scene's goal, then runSequentialMpcFrom on
  /// `scene` (its moving obstacles at t >= k T) with the run's options. When it is done, poll() makes the plan the
  /// steps before k plus the new steps (their re-plan recorded in PlanResult::replans), the corridor the new one,
  /// and the scene `scene`; the clock keeps its time. A failed re-plan (no corridor from C x_k, e.g. it is inside
  /// an obstacle) leaves the run as it was, for the caller to stop. Requires midRun() and !planning(); returns k.
  int replan(const Scene& scene, const CorridorPipelineOptions& corridor_options);
  /// The outcome of the last finished re-plan (rebuilt or failed, "scene changed"), once; nullopt otherwise.
  std::optional<ReplanEvent> takeReplan();

  bool playing() const { return playing_; }
  void play() { playing_ = ready(); }
  void pause() { playing_ = false; }
  void reset() { t_ = 0; }
  /// Advances the clock by one LIP step (T).
  void step();
  /// Advances the clock by wall time dt x speed when playing; stops at the end.
  void tick(double dt);
  /// Moves the clock by `dt` s of run time, clamped to [0, duration()]; not while re-planning.
  void advance(double dt);
  double time() const { return t_; }
  double duration() const;
  double speed = 1.0;  ///< run seconds per wall second

  /// The frame at the clock's time (requires ready()).
  render::FrameSnapshot snapshot() const;
  /// The corridor in force: the plan's final corridor once ready (a re-plan's), else the one given to start().
  const Corridor& corridor() const { return plan_ ? plan_->final_corridor : corridor_; }
  /// The corridor given to start() (the run's first one).
  const Corridor& firstCorridor() const { return corridor_; }
  const SequentialMpcOptions& options() const { return options_; }
  /// Increases whenever the plan or its corridor changes (start, clear, a finished re-plan): views rebuild then.
  long revision() const { return revision_; }

 private:
  /// What the re-plan worker computes.
  struct Continuation {
    Scene scene;
    int k = 0;
    ReplanEvent event;
    PlanResult tail;  ///< steps k, k + 1, ... (empty when the re-plan failed)
  };
  void finishReplan(Continuation c);

  Scene scene_;
  Corridor corridor_;
  SequentialMpcOptions options_;
  std::future<PlanResult> future_;
  std::future<Continuation> replan_future_;
  std::unique_ptr<PlanResult> plan_;
  std::optional<ReplanEvent> replan_done_;
  std::string error_;
  bool playing_ = false;
  double t_ = 0;
  long revision_ = 0;
};

}  // namespace stride::app::gui
