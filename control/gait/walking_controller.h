#pragma once
// Digit's walking controller (paper Sec. IV-B): a gait state machine that turns the 3-D LIP plan into the tasks of
// the weighted OSC-QP and solves it once per control tick (400 Hz by default).
//
//   Stand ──startWalking──► Shift (double support: the COM moves onto the LIP orbit of the first step)
//        ──► Single (single support on one foot; the other swings to the MPC's foot placement u_k)
//        ──touchdown──► Single on the other foot ... ──requestStop + touchdown──► Settle (double support: the COM to
//        rest at its capture point, then to the feet's midpoint) ──► Stand.
//
// Tasks (Psi_1..Psi_4 of Sec. IV-B): the COM on the LIP reference (1) about the stance foot, the torso upright
// with the yaw (phi_st + phi_sw) / 2, the swing foot on a quintic to u_k with slerped orientation, centroidal
// angular momentum damping, arm posture, torque effort. Constraints: the dynamics (16) with the stance foot,
// the six loop closures and rigid leaf springs as holonomic rows, friction pyramids at the foot corners, torque
// limits (osc_qp.h). The controller never reads or writes the simulation's mjData.
#include <mujoco/mujoco.h>

#include <array>
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "control/digit/digit_index.h"
#include "control/gait/lip_reference.h"
#include "control/gait/swing_trajectory.h"
#include "control/osc/osc_qp.h"
#include "control/osc/whole_body.h"
#include "control/qp/active_set_qp.h"
#include "planner/lip/lip_model.h"

namespace stride::control {

struct TaskGains {
  double kp = 0;  ///< 1/s^2
  double kd = 0;  ///< 1/s
};

/// Gains and weights. Our tuning (the paper gives no values); each PD pair is critically damped or close to it
/// (kd ~ 2 sqrt(kp)), and the weights follow the paper's priorities: LIP following (COM, torso, swing foot) >>
/// arms > angular momentum > effort.
struct WalkingParams {
  LipParams lip;                    ///< H: COM height while walking; T: single-support duration
  double swing_height = 0.08;       ///< m, apex of the swing foot above the straight line
  /// Fraction of T at which the swing curve reaches the landing point. The foot touches the floor before its curve
  /// ends (at 0.9 of it: the sole is 4 mm above the floor there and the tracking lags), so with 1.0 Digit's steps
  /// lasted 0.313 s against the MPC's T = 0.35 s: the MPC planned from an x_init 37 ms later than the touchdown
  /// (its lateral velocity 25 % larger than the measured one), and pushed runs fell into a growing lateral sway.
  /// With 1.15 the steps last 0.345 s (median on scenes/fig7.json; docs/control.md).
  double swing_duration = 1.15;
  double shift_duration = 0.8;      ///< s, double-support weight shift before the first step
  double settle_duration = 1.0;     ///< s, each of the stop's two legs (settle_at_capture_point)
  /// The stop (Settle, beyond the paper): from the last touchdown the COM first comes to rest at the LIP's capture
  /// point c + cdot / omega (where a LIP on a fixed COP comes to rest), kept `settle_margin` inside the support
  /// polygon (the feet's sole corners), then moves to the feet's midpoint, each leg in settle_duration. Off: one
  /// leg straight to the midpoint, which a COM arriving at walking speed overshoots by ~5 cm and is brought back
  /// with the COP near the toe, leaving little of the support polygon for a push (docs/control.md).
  bool settle_at_capture_point = true;
  double settle_margin = 0.04;      ///< m, our choice: a third of the sole's half-length
  double earliest_touchdown = 0.7;  ///< fraction of the step's duration after which swing-foot contact ends it
  double latest_touchdown = 1.15;   ///< fraction of the step's duration after which it ends without contact
  /// Step-timing adaptation (setStepEnd): the shortest step, as a fraction of T, and the least time (s) the swing
  /// foot is given from the moment the end is moved. Our choice, not tuned.
  double shortest_step = 0.6;
  double least_swing_remaining = 0.1;
  double landing_depth = 0;         ///< m, the swing target ends this far below the floor (5 mm fell after 14 s)
  double friction = 0.6;            ///< pyramid coefficient; the model's foot/floor friction is 0.7
  double min_corner_force = 2;      ///< N per foot corner in contact
  TaskGains com{100, 20}, torso{200, 28}, swing{200, 28}, swing_rotation{100, 20}, arm{100, 20};
  double angular_momentum_gain = 5;  ///< K_G of Psi_2, 1/s
  double contact_damping = 20;       ///< 1/s, stance-foot velocity damping in the holonomic rows
  double loop_kp = 400, loop_kd = 40;  ///< Baumgarte terms of the loop-closure rows
  double spring_kd = 20;             ///< 1/s, the rigid-spring rows damp the spring velocity
  double w_com = 100, w_torso = 30, w_swing = 100, w_swing_rotation = 10, w_angular_momentum = 0.3, w_arm = 3;
  OscWeights effort;
};

enum class GaitPhase { Stand, Shift, Single, Settle };
const char* toString(GaitPhase p);

/// What one control tick produced.
struct ControlTick {
  Eigen::VectorXd ctrl;  ///< nu motor commands, tau / gear, within ctrlrange
  Eigen::VectorXd tau;   ///< nu joint torques
  qp::QpStatus status = qp::QpStatus::InvalidInput;
  int iterations = 0;
  double solve_us = 0;   ///< wall time of building the reduced QP and solving it
  int saturated = 0;     ///< motors within 0.5 % of their torque limit
  ComSample com_reference;
  Eigen::Vector3d com = Eigen::Vector3d::Zero(), com_velocity = Eigen::Vector3d::Zero();
};

class WalkingController {
 public:
  /// `m` and `index` must outlive the controller. Starts in Stand: from the first update on, the COM moves over the
  /// midpoint of the sole centres (a settle path of settle_duration) at the height it had then.
  WalkingController(const mjModel* m, const DigitIndex& index, WalkingParams params = {});
  ~WalkingController();

  /// One tick at time t from the robot's qpos / qvel and whether each foot (digit::Side) touches the floor.
  ControlTick update(double t, const double* qpos, const double* qvel, const std::array<bool, 2>& contact);

  /// From Stand: weight shift, then the first step on `first_stance` (the other foot swings first).
  void startWalking(Foot first_stance = Foot::Left);
  /// At the next touchdown, settle to Stand instead of starting another step.
  void requestStop() { stop_requested_ = true; }
  /// The landing pose (world x, y, yaw) of the current swing foot: the MPC's C x_init + (u^x, u^y), theta + u^theta.
  void setSwingTarget(const Eigen::Vector3d& xy_yaw);
  /// Re-anchor the LIP reference on the robot's measured COM at the next tick (a new MPC solution arrived).
  void reanchor() { reanchor_ = true; }
  /// Step-timing adaptation (beyond the paper's fixed T): the current single-support phase is planned to end at
  /// `t_end` instead, clamped to [earliestStepEnd(), step start + T]; the swing curve is re-timed to match
  /// (its duration swing_duration x the step's) and the touchdown window scales with the step. No-op outside Single.
  void setStepEnd(double t_end);
  /// s: the earliest end setStepEnd accepts at time t: step start + shortest_step T, and t + least_swing_remaining
  /// (at most step start + T).
  double earliestStepEnd(double t) const;
  /// s: the planned end of the current single-support phase (step start + T unless setStepEnd moved it).
  double stepEnd() const { return step_start_ + step_duration_; }

  GaitPhase phase() const { return phase_; }
  Foot stance() const { return stance_; }
  Foot swing() const { return other(stance_); }
  int steps() const { return steps_; }              ///< touchdowns so far
  double stepStart() const { return step_start_; }  ///< s, start of the current single-support phase
  /// True once per new single-support phase: the first tick of the step (the MPC should plan its landing).
  bool takeStepStarted();

  /// The measured LIP state [x, xd, y, yd, theta] (COM and stance heading) at the last update.
  LipState measuredLipState() const;
  /// x_init: the LIP state at the planned end of the current step (stepEnd()) predicted by (1) from the measured
  /// state about the stance foot (in Shift: the state the shift ends in).
  LipState predictStepEnd(double t) const { return predictState(t, stepEnd()); }
  /// The LIP state at time t_end predicted by (1) from the state measured at t about the stance foot (in Shift:
  /// the state the shift ends in, whatever t_end).
  LipState predictState(double t, double t_end) const;
  /// World (x, y, yaw) of a foot's sole centre at the last update.
  Eigen::Vector3d footPose(Foot f) const;
  const Eigen::Vector3d& swingTarget() const { return swing_target_; }
  const WalkingParams& params() const { return p_; }
  /// The last QP solve, of the reduced OSC-QP: x = [tau; f; lambda] (osc_qp.h), for diagnostics and tests.
  const qp::QpSolution& lastSolution() const { return solution_; }
  /// The last solve's x = [vdot; tau; f; lambda] (the full form's layout, osc_qp.h); empty unless it was optimal.
  Eigen::VectorXd lastFullSolution() const {
    return solution_.status == qp::QpStatus::Optimal ? osc_.full(solution_.x) : Eigen::VectorXd();
  }

 private:
  int side(Foot f) const { return f == Foot::Left ? digit::kLeft : digit::kRight; }
  void beginSingle(double t, Foot stance);
  /// Settle to the feet's midpoint, or first to the capture point (`capture`, settle_at_capture_point).
  void beginSettle(double t, bool capture);
  Eigen::Vector2d supportCentre() const;
  void buildTasks(double t, OscQpInput& in, ComSample& com_ref);
  void addContact(Foot f, OscQpInput& in) const;
  void addHolonomicRows(OscQpInput& in) const;
  Eigen::Vector3d lateralUnit() const;

  const mjModel* m_;
  const DigitIndex& idx_;
  WalkingParams p_;
  WholeBody wb_;
  qp::ActiveSetQpSolver solver_;
  ReducedOscQp osc_;  // kept between ticks: its matrices are reused
  qp::QpSolution solution_;
  std::vector<int> hint_;
  std::array<std::vector<Eigen::Vector3d>, 2> corners_;  // foot-box sole corners, foot body frame
  Eigen::VectorXd arm_target_;                            // standing-pose angles of the 8 arm motors
  Eigen::MatrixXd S_T_;                                   // nv x nu actuator selection (constant)
  Eigen::VectorXd tau_max_;                               // nu joint-side torque limits
  double stand_com_height_ = 0.95;

  GaitPhase phase_ = GaitPhase::Stand;
  Foot stance_ = Foot::Left;
  bool centre_after_settle_ = false;  // the settle's second leg (to the midpoint) is still to come
  bool started_ = false, stop_requested_ = false, reanchor_ = false, step_started_ = false, initialized_ = false;
  double t_ = 0, phase_start_ = 0, step_start_ = 0, step_duration_ = 0;
  int steps_ = 0;
  QuinticComPath ds_path_;
  LipReference lip_ref_;
  SwingTrajectory swing_;
  Eigen::Vector3d swing_target_ = Eigen::Vector3d::Zero();
  // Measured at the last update.
  Eigen::Vector3d com_ = Eigen::Vector3d::Zero(), com_vel_ = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, 2> foot_pose_{};  // x, y, yaw of the sole centres
};

}  // namespace stride::control
