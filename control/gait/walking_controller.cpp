#include "control/gait/walking_controller.h"

#include "control/gait/support_polygon.h"
#include "planner/geometry/polygon.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace stride::control {
namespace {

// The 8 arm motors of Psi_3, in the order of arm_target_.
constexpr int kArmMotors[8] = {digit::kLeftShoulderRoll,  digit::kLeftShoulderPitch,  digit::kLeftShoulderYaw,
                               digit::kLeftElbow,         digit::kRightShoulderRoll, digit::kRightShoulderPitch,
                               digit::kRightShoulderYaw, digit::kRightElbow};

double yawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

double wrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

Eigen::Matrix3d siteRotation(const mjData* d, int site) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * site);
}

Eigen::Vector3d sitePosition(const mjData* d, int site) { return Eigen::Vector3d(d->site_xpos + 3 * site); }

/// Rotation vector e with exp([e]x) R = R_des, world frame.
Eigen::Vector3d rotationError(const Eigen::Matrix3d& R_des, const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R_des * R.transpose());
  return aa.axis() * aa.angle();
}

OscTask makeTask(const char* name, const Eigen::MatrixXd& J, const Eigen::VectorXd& drift,
                 const Eigen::VectorXd& a_des, double weight) {
  OscTask t;
  t.name = name;
  t.J = J;
  t.drift = drift;
  t.a_des = a_des;
  t.weight = Eigen::VectorXd::Constant(J.rows(), weight);
  return t;
}

}  // namespace

const char* toString(GaitPhase p) {
  switch (p) {
    case GaitPhase::Stand: return "stand";
    case GaitPhase::Shift: return "shift";
    case GaitPhase::Single: return "single";
    case GaitPhase::Settle: return "settle";
  }
  return "?";
}

WalkingController::WalkingController(const mjModel* m, const DigitIndex& index, WalkingParams params)
    : m_(m), idx_(index), p_(params), wb_(m) {
  validate(p_.lip);
  if (!(p_.swing_duration > 0 && p_.earliest_touchdown > 0 && p_.earliest_touchdown < p_.latest_touchdown))
    throw std::invalid_argument("walking parameters: need swing_duration > 0 and 0 < earliest_touchdown < "
                                "latest_touchdown");
  // The sole corners: the four lowest corners of each foot box in the standing pose, in the foot body frame.
  mjData* d = mj_makeData(m);
  setStandingPose(*m, idx_, d);
  for (int s = 0; s < 2; ++s) {
    const int g = idx_.foot_geom[s], b = idx_.foot_body[s];
    const Eigen::Vector3d half(m->geom_size + 3 * g);
    Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> Rg(d->geom_xmat + 9 * g);
    Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> Rb(d->xmat + 9 * b);
    const Eigen::Vector3d pg(d->geom_xpos + 3 * g), pb(d->xpos + 3 * b);
    std::vector<Eigen::Vector3d> world;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d sgn((k & 1) ? 1 : -1, (k & 2) ? 1 : -1, (k & 4) ? 1 : -1);
      world.push_back(pg + Rg * sgn.cwiseProduct(half));
    }
    std::sort(world.begin(), world.end(), [](const auto& a, const auto& b) { return a.z() < b.z(); });
    corners_[s].clear();
    for (int k = 0; k < 4; ++k) corners_[s].push_back(Rb.transpose() * (world[k] - pb));
  }
  arm_target_.resize(8);
  for (int k = 0; k < 8; ++k) arm_target_(k) = idx_.stand_qpos[idx_.motor_joint[kArmMotors[k]].qpos];
  mj_deleteData(d);
  S_T_ = Eigen::MatrixXd::Zero(m->nv, m->nu);
  tau_max_.resize(m->nu);
  for (int a = 0; a < m->nu; ++a) {
    S_T_(idx_.motor_joint[a].dof, a) = 1;
    tau_max_(a) = idx_.torque_limit[a];
  }
}

WalkingController::~WalkingController() = default;

void WalkingController::startWalking(Foot first_stance) {
  if (phase_ != GaitPhase::Stand) return;
  started_ = true;
  stance_ = first_stance;
  stop_requested_ = false;
}

void WalkingController::setSwingTarget(const Eigen::Vector3d& xy_yaw) {
  swing_target_ = xy_yaw;
  if (phase_ != GaitPhase::Single) return;
  const Eigen::Vector3d p1(xy_yaw.x(), xy_yaw.y(), -p_.landing_depth);
  const Eigen::Quaterniond q1(Eigen::AngleAxisd(xy_yaw.z(), Eigen::Vector3d::UnitZ()));
  swing_.setTarget(p1, q1);
}

bool WalkingController::takeStepStarted() {
  const bool s = step_started_;
  step_started_ = false;
  return s;
}

Eigen::Vector3d WalkingController::footPose(Foot f) const { return foot_pose_[side(f)]; }

Eigen::Vector3d WalkingController::lateralUnit() const {
  const double yaw = 0.5 * (foot_pose_[0].z() + foot_pose_[1].z());
  return Eigen::Vector3d(-std::sin(yaw), std::cos(yaw), 0);
}

LipState WalkingController::measuredLipState() const {
  LipState x;
  x << com_.x(), com_vel_.x(), com_.y(), com_vel_.y(), foot_pose_[side(stance_)].z();
  return x;
}

LipState WalkingController::predictState(double t, double t_end) const {
  const double w = p_.lip.omega();
  if (phase_ == GaitPhase::Single) {
    const Eigen::Vector2d pivot = foot_pose_[side(stance_)].head<2>();
    const LipReference r(w, t, com_.head<2>(), com_vel_.head<2>(), pivot, p_.lip.H);
    const ComSample s = r.at(t_end);
    LipState x;
    x << s.position.x(), s.velocity.x(), s.position.y(), s.velocity.y(), foot_pose_[side(stance_)].z();
    return x;
  }
  const ComSample s = ds_path_.at(ds_path_.endTime());
  LipState x;
  x << s.position.x(), s.velocity.x(), s.position.y(), s.velocity.y(), foot_pose_[side(stance_)].z();
  return x;
}

double WalkingController::earliestStepEnd(double t) const {
  return std::min(std::max(step_start_ + p_.shortest_step * p_.lip.T, t + p_.least_swing_remaining),
                  step_start_ + p_.lip.T);
}

void WalkingController::setStepEnd(double t_end) {
  if (phase_ != GaitPhase::Single) return;
  const double end = std::clamp(t_end, earliestStepEnd(t_), step_start_ + p_.lip.T);
  if (std::abs(end - stepEnd()) < 1e-6) return;
  step_duration_ = end - step_start_;
  swing_.retime(t_ - step_start_, p_.swing_duration * step_duration_);
}

void WalkingController::beginSingle(double t, Foot stance) {
  phase_ = GaitPhase::Single;
  stance_ = stance;
  step_start_ = phase_start_ = t;
  step_duration_ = p_.lip.T;
  step_started_ = true;
  hint_.clear();
  const int sw = side(other(stance));
  const mjData* d = wb_.data();
  const Eigen::Vector3d p0 = sitePosition(d, idx_.foot_site[sw]);
  const Eigen::Quaterniond q0(siteRotation(d, idx_.foot_site[sw]));
  // Until the MPC answers: the swing foot lands beside the stance foot at the nominal width.
  const Eigen::Vector3d st = foot_pose_[side(stance)];
  const double width = (foot_pose_[0].head<2>() - foot_pose_[1].head<2>()).norm();
  const double sign = stance == Foot::Left ? -1 : 1;
  swing_target_ << st.x() - sign * std::sin(st.z()) * width, st.y() + sign * std::cos(st.z()) * width, st.z();
  const Eigen::Vector3d p1(swing_target_.x(), swing_target_.y(), -p_.landing_depth);
  const Eigen::Quaterniond q1(Eigen::AngleAxisd(swing_target_.z(), Eigen::Vector3d::UnitZ()));
  swing_ = SwingTrajectory(p0, q0, p1, q1, p_.swing_duration * p_.lip.T, p_.swing_height);
  lip_ref_ = LipReference(p_.lip.omega(), t, com_.head<2>(), com_vel_.head<2>(), st.head<2>(), p_.lip.H);
}

Eigen::Vector2d WalkingController::supportCentre() const {
  return 0.5 * (foot_pose_[0].head<2>() + foot_pose_[1].head<2>());
}

void WalkingController::beginSettle(double t, bool capture) {
  phase_ = GaitPhase::Settle;
  phase_start_ = t;
  hint_.clear();
  ComSample from{com_, com_vel_, Eigen::Vector3d::Zero()};
  ComSample to;
  const Eigen::Vector2d centre = supportCentre();
  to.position << centre, stand_com_height_;
  to.velocity.setZero();
  to.acceleration.setZero();
  centre_after_settle_ = capture && p_.settle_at_capture_point;
  if (centre_after_settle_) {
    std::vector<Eigen::Vector2d> corners;
    for (int s = 0; s < 2; ++s) {
      const int body = idx_.foot_body[s];
      for (const Eigen::Vector3d& c : corners_[s])
        corners.push_back((wb_.rotation(body) * c + wb_.position(body)).head<2>());
    }
    const Eigen::Vector2d capture_point = com_.head<2>() + com_vel_.head<2>() / p_.lip.omega();
    to.position.head<2>() = keptInside(convexHull(corners), centre, capture_point, p_.settle_margin);
  }
  ds_path_ = QuinticComPath(t, p_.settle_duration, from, to);
}

void WalkingController::addContact(Foot f, OscQpInput& in) const {
  const int s = side(f);
  const int body = idx_.foot_body[s];
  const Eigen::Matrix3d Rb = wb_.rotation(body);
  const Eigen::Vector3d pb = wb_.position(body);
  const Eigen::Vector3d sole = sitePosition(wb_.data(), idx_.foot_site[s]);
  const Kinematics3 lin = wb_.point(body, Rb.transpose() * (sole - pb));
  const Kinematics3 ang = wb_.angular(body);
  OscContact c;
  c.J6.resize(6, wb_.nv());
  c.J6 << lin.J, ang.J;
  c.a6.resize(6);
  c.a6 << -lin.drift - p_.contact_damping * lin.rate, -ang.drift - p_.contact_damping * ang.rate;
  for (const Eigen::Vector3d& corner : corners_[s]) c.point_J.push_back(wb_.point(body, corner).J);
  c.mu = p_.friction;
  c.min_normal = p_.min_corner_force;
  in.contacts.push_back(std::move(c));
}

void WalkingController::addHolonomicRows(OscQpInput& in) const {
  const int nv = wb_.nv();
  const int nh = 3 * digit::kNumLoops + digit::kNumSprings;
  in.J_h.resize(nh, nv);
  in.a_h.resize(nh);
  for (int k = 0; k < digit::kNumLoops; ++k) {
    // <connect>: anchor 1 on body 1 and anchor 2 on body 2 (eq_data[0..2], [3..5]) coincide.
    const int e = idx_.loop[k];
    const Kinematics3 a = wb_.point(m_->eq_obj1id[e], Eigen::Vector3d(m_->eq_data + mjNEQDATA * e));
    const Kinematics3 b = wb_.point(m_->eq_obj2id[e], Eigen::Vector3d(m_->eq_data + mjNEQDATA * e + 3));
    in.J_h.middleRows(3 * k, 3) = a.J - b.J;
    in.a_h.segment(3 * k, 3) =
        -(a.drift - b.drift) - p_.loop_kp * (a.value - b.value) - p_.loop_kd * (a.rate - b.rate);
  }
  for (int k = 0; k < digit::kNumSprings; ++k) {
    const int row = 3 * digit::kNumLoops + k, dof = idx_.spring[k].dof;
    in.J_h.row(row).setZero();
    in.J_h(row, dof) = 1;
    in.a_h(row) = -p_.spring_kd * wb_.velocity()(dof);
  }
}

void WalkingController::buildTasks(double t, OscQpInput& in, ComSample& ref) {
  const int nv = wb_.nv();
  const mjData* d = wb_.data();
  // Psi_1: the COM on its reference.
  switch (phase_) {
    case GaitPhase::Single: ref = lip_ref_.at(t); break;
    default: ref = ds_path_.at(t); break;
  }
  const Kinematics3 com = wb_.com(idx_.torso_body);
  const Eigen::Vector3d a_com = ref.acceleration + p_.com.kp * (ref.position - com.value) +
                                p_.com.kd * (ref.velocity - com.rate);
  in.tasks.push_back(makeTask("com", com.J, com.drift, a_com, p_.w_com));

  // Psi_1: torso upright, yaw between the feet.
  double yaw_des = 0.5 * (foot_pose_[0].z() + foot_pose_[1].z());
  const SwingSample sw = swing_.at(t - step_start_);
  if (phase_ == GaitPhase::Single) {

    const double st = foot_pose_[side(stance_)].z();
    yaw_des = st + 0.5 * wrapAngle(yawOf(sw.orientation.toRotationMatrix()) - st);
  }
  const Eigen::Matrix3d R_torso_des = Eigen::AngleAxisd(yaw_des, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Kinematics3 torso = wb_.angular(idx_.torso_body);
  const Eigen::Vector3d a_torso = p_.torso.kp * rotationError(R_torso_des, wb_.rotation(idx_.torso_body)) -
                                  p_.torso.kd * torso.rate;
  in.tasks.push_back(makeTask("torso", torso.J, torso.drift, a_torso, p_.w_torso));

  // Psi_1: the swing foot.
  if (phase_ == GaitPhase::Single) {
    const int s = side(swing()), body = idx_.foot_body[s];
    const Eigen::Vector3d sole = sitePosition(d, idx_.foot_site[s]);
    const Kinematics3 pos = wb_.point(body, wb_.rotation(body).transpose() * (sole - wb_.position(body)));
    const Eigen::Vector3d a_pos = sw.acceleration + p_.swing.kp * (sw.position - pos.value) +
                                  p_.swing.kd * (sw.velocity - pos.rate);
    in.tasks.push_back(makeTask("swing", pos.J, pos.drift, a_pos, p_.w_swing));
    const Kinematics3 rot = wb_.angular(body);
    const Eigen::Vector3d a_rot =
        sw.angular_acceleration +
        p_.swing_rotation.kp * rotationError(sw.orientation.toRotationMatrix(), siteRotation(d, idx_.foot_site[s])) +
        p_.swing_rotation.kd * (sw.angular_velocity - rot.rate);
    in.tasks.push_back(makeTask("swing-rotation", rot.J, rot.drift, a_rot, p_.w_swing_rotation));
  }

  // Psi_2: centroidal angular momentum, etadot_2 + K_G eta_2 = 0 with etadot_2 ~ A vdot.
  const Eigen::MatrixXd A = wb_.centroidalAngular(idx_.torso_body);
  in.tasks.push_back(makeTask("angular-momentum", A, Eigen::Vector3d::Zero(),
                              -p_.angular_momentum_gain * (A * wb_.velocity()), p_.w_angular_momentum));

  // Psi_3: arm posture.
  Eigen::MatrixXd Ja = Eigen::MatrixXd::Zero(8, nv);
  Eigen::VectorXd a_arm(8);
  for (int k = 0; k < 8; ++k) {
    const JointAddress& j = idx_.motor_joint[kArmMotors[k]];
    Ja(k, j.dof) = 1;
    a_arm(k) = p_.arm.kp * (arm_target_(k) - d->qpos[j.qpos]) - p_.arm.kd * d->qvel[j.dof];
  }
  in.tasks.push_back(makeTask("arms", Ja, Eigen::VectorXd::Zero(8), a_arm, p_.w_arm));
}

ControlTick WalkingController::update(double t, const double* qpos, const double* qvel,
                                      const std::array<bool, 2>& contact) {
  t_ = t;
  wb_.update(qpos, qvel);
  const mjData* d = wb_.data();
  for (int s = 0; s < 2; ++s) {
    const Eigen::Vector3d p = sitePosition(d, idx_.foot_site[s]);
    foot_pose_[s] << p.x(), p.y(), yawOf(siteRotation(d, idx_.foot_site[s]));
  }
  const Kinematics3 com = wb_.com(idx_.torso_body);
  com_ = com.value;
  com_vel_ = com.rate;

  if (!initialized_) {
    initialized_ = true;
    stand_com_height_ = com_.z();
    beginSettle(t, false);
    phase_ = GaitPhase::Stand;
  }
  // Phase transitions.
  if (phase_ == GaitPhase::Stand && started_) {
    started_ = false;
    phase_ = GaitPhase::Shift;
    phase_start_ = t;
    // The shift ends on the periodic lateral LIP orbit of a step on the stance foot: COM at the feet's midpoint,
    // moving toward the stance foot at a w tanh(w T / 2), a = half the stance width.
    const double w = p_.lip.omega();
    const Eigen::Vector3d mid3(0.5 * (foot_pose_[0].x() + foot_pose_[1].x()),
                               0.5 * (foot_pose_[0].y() + foot_pose_[1].y()), p_.lip.H);
    const Eigen::Vector3d st = foot_pose_[side(stance_)];
    const Eigen::Vector3d to_stance = Eigen::Vector3d(st.x(), st.y(), p_.lip.H) - mid3;
    const double a = to_stance.norm();
    ComSample from{com_, com_vel_, Eigen::Vector3d::Zero()}, to;
    to.position = mid3;
    to.velocity = to_stance.normalized() * a * w * std::tanh(0.5 * w * p_.lip.T);
    to.acceleration = -w * w * to_stance;
    ds_path_ = QuinticComPath(t, p_.shift_duration, from, to);
    hint_.clear();
  } else if (phase_ == GaitPhase::Shift && t >= ds_path_.endTime()) {
    beginSingle(t, stance_);
  } else if (phase_ == GaitPhase::Single) {
    const double tau = t - step_start_;
    const bool landed = contact[side(swing())] && tau >= p_.earliest_touchdown * step_duration_;
    if (landed || tau >= p_.latest_touchdown * step_duration_) {
      ++steps_;
      if (stop_requested_)
        beginSettle(t, true);
      else
        beginSingle(t, swing());
    }
  } else if (phase_ == GaitPhase::Settle && t >= ds_path_.endTime()) {
    if (centre_after_settle_) {  // at rest over the capture point: on to the feet's midpoint
      beginSettle(t, false);
    } else {
      phase_ = GaitPhase::Stand;
    }
  }
  if (reanchor_ && phase_ == GaitPhase::Single) {
    lip_ref_ = LipReference(p_.lip.omega(), t, com_.head<2>(), com_vel_.head<2>(), lip_ref_.pivot(), p_.lip.H);
  }
  reanchor_ = false;

  // The QP.
  OscQpInput in;
  in.D = wb_.inertia();
  in.c = wb_.bias();
  const int nu = m_->nu;
  in.S_T = S_T_;
  in.tau_max = tau_max_;
  in.weights = p_.effort;
  ControlTick out;
  buildTasks(t, in, out.com_reference);
  if (phase_ == GaitPhase::Single) {
    addContact(stance_, in);
  } else {
    addContact(Foot::Left, in);
    addContact(Foot::Right, in);
  }
  addHolonomicRows(in);
  const auto t0 = std::chrono::steady_clock::now();
  if (buildReducedOscQp(in, osc_)) {
    solver_.solve(osc_.qp, solution_, hint_);
  } else {  // the inertia is not positive definite: no torque this tick
    solution_ = qp::QpSolution{};
    solution_.status = qp::QpStatus::NonConvex;
  }
  out.solve_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  out.status = solution_.status;
  out.iterations = solution_.iterations;
  out.com = com_;
  out.com_velocity = com_vel_;
  out.tau = Eigen::VectorXd::Zero(nu);
  out.ctrl = Eigen::VectorXd::Zero(nu);
  if (solution_.status == qp::QpStatus::Optimal) {
    hint_ = solution_.active_set;
    out.tau = solution_.x.head(nu);
  } else {
    hint_.clear();
  }
  for (int a = 0; a < nu; ++a) {
    const double lim = idx_.torque_limit[a];
    out.tau(a) = std::clamp(out.tau(a), -lim, lim);
    if (std::abs(out.tau(a)) >= 0.995 * lim) ++out.saturated;
    out.ctrl(a) = out.tau(a) / idx_.gear[a];
  }
  return out;
}

}  // namespace stride::control
