#pragma once
// The Digit run of `stride gui`: the model (loaded at the first run), the DigitPlayer that simulates it on a worker
// thread, the frame the window draws (copied once per window frame), the run's options (loop::runCorridor's, as
// `stride run` has them, with the panel's solver and safety margin) and its part of the run panel. Messages go to
// the window's status line. The window decides what an edit does to a run (run_edit.h); this class carries out a
// re-plan.
#include <memory>
#include <optional>
#include <string>

#include "app/gui/digit_player.h"
#include "planner/corridor/pipeline.h"

namespace stride::app::gui {

class DigitRunController {
 public:
  /// `status` (the window's status line) must outlive the controller.
  explicit DigitRunController(std::string& status) : status_(status) {}

  /// Starts the run of `scene` through `corridor`, built with `pipeline` (whose options re-plans reuse), playing or
  /// paused after its first physics step. False when the model cannot be loaded (the message in the status line).
  bool start(const Scene& scene, const Corridor& corridor, const CorridorPipelineOptions& pipeline, SolverKind solver,
             bool paused);
  void stop() { player_.stop(); }
  /// A run was started and not stopped (it may have ended).
  bool active() const { return player_.active(); }
  /// Copies the worker's latest frame (call once per window frame): its re-plans and the run's outcome go to the
  /// status line as they arrive.
  void poll();
  /// Copies the worker's frame now (after a pause: the exact frame of the pause).
  void refresh() { frame_ = player_.frame(); }
  /// An edit of the obstacles or the goal mid-run (`what`: the edit's status): the run re-plans on `scene` from
  /// Digit's COM (DigitPlayer::edit); the view shows the new corridor with the worker's next frame.
  void replan(const Scene& scene, const std::string& what);
  /// An edit was sent to the run and its re-plan is not in the frames yet (the run goes on).
  bool replanPending() const;
  /// Pushes the torso (as MuJoCo's `simulate` perturbs bodies): `force` (N, world frame) for `duration` s from the
  /// next physics step; drawn as an arrow while it acts, recorded in the run's result and report.
  void push(const Eigen::Vector3d& force, double duration);
  /// The push of a Ctrl + drag in the view (as MuJoCo's `simulate` perturbs a body with Ctrl + drag): horizontal,
  /// the drag's ground vector at kPushNewtonsPerMetre N per m (the arrow drawn is then the drag itself), at most
  /// kMaxDragForce N; it lasts the panel's push duration.
  static Eigen::Vector3d dragForce(const Vec2& drag);
  void pushByDrag(const Vec2& drag) { push(dragForce(drag), push_duration_); }
  /// A run that can take a push now: active and not ended.
  bool pushable() const { return player_.active() && !player_.outcome(); }
  static constexpr double kPushNewtonsPerMetre = 1 / 0.03;  ///< the inverse of the arrows' 0.03 m per N
  static constexpr double kMaxDragForce = 300;              ///< N: a push Digit cannot take is still a choice
  /// Writes the ended run's report (sc-run-report/1, as `stride run -o`; `scene_path` names the scene) atomically
  /// to `path`; false with the reason in the status line when the run has not ended or the file cannot be written.
  bool saveReport(const std::string& path, const std::string& scene_path);
  /// The run in one line: time, steps, MPC(i), tracking error, real-time factor, and how it ended.
  std::string line() const;
  /// The view's frame: the latest one with the robot's disc (of `scene`'s radius) around the COM and an arrow for
  /// each push acting at the frame's time (0.03 m per N, above the torso), and `drag`'s push being drawn (a Ctrl +
  /// drag in progress).
  render::FrameSnapshot snapshot(const Scene& scene, const std::optional<Vec2>& drag = std::nullopt) const;
  /// The run panel's Digit part: the safety margin; with a run, Play / Pause, Step, Reset, speed, its outcome and
  /// numbers, the push (force, duration, Push) and, once it has ended, Save report (to the file field; the report
  /// names `scene_path`). Returns true when Reset was pressed (the caller restarts the run, paused); `shown` becomes
  /// true when Play, Pause or Step was (the view should show the run).
  bool panel(bool& shown, const std::string& scene_path);

  /// m, the run's CorridorPipelineOptions::safety_margin (the panel's field, the `robot` action's).
  double safetyMargin() const { return safety_margin_; }
  void setSafetyMargin(double m) { safety_margin_ = m; }
  /// s, T of the run's LIP (a Step plays one).
  double stepDuration() const { return options_.walking.lip.T; }
  const DigitFrame& frame() const { return frame_; }
  /// Play, pause, runFor, speed: the scripts' access to the worker.
  DigitPlayer& player() { return player_; }
  const DigitPlayer& player() const { return player_; }
  /// The model the view draws while the run is active (nullptr otherwise).
  const mjModel* robotModel() const { return active() && model_ ? model_->model() : nullptr; }

 private:
  /// The status of the frame's newest re-plan.
  void replanned();

  std::string& status_;
  std::unique_ptr<control::DigitModel> model_;  ///< loaded at the first run (before player_: it outlives the run)
  DigitPlayer player_;
  DigitFrame frame_;                    ///< the worker's latest frame, copied once per window frame (poll)
  loop::CorridorRunOptions options_;    ///< the defaults of runCorridor; start() sets the MPC's
  double safety_margin_ = 0;
  Eigen::Vector3d push_force_{0, 40, 0};  ///< N, the panel's push
  double push_duration_ = 0.2;            ///< s
  std::string report_path_ = "digit_report.json";  ///< the panel's Save report file
  bool outcome_shown_ = false;          ///< the outcome went to the status line
  size_t replans_awaited_ = 0;          ///< the frames' re-plan count that an edit's re-plan will reach
  std::string replan_edit_;             ///< the status of the edit whose re-plan runs (its outcome is appended)
};

}  // namespace stride::app::gui
