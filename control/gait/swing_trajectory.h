#pragma once
// The swing foot's desired motion during one step (paper Sec. IV-B-1): position from lift-off to the MPC's foot
// placement u_k along a quintic (zero velocity and acceleration at both ends) with a vertical bump of a given
// apex height, and orientation by spherical linear interpolation (slerp) between the lift-off and the landing
// orientation. The landing point may change while the foot swings (a new MPC solution): the curve keeps its
// start and bends to the new end, and the time it gets there may change too (step-timing adaptation): the curve
// keeps the point it has reached and covers the rest of its path in the new remaining time.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace stride::control {

struct SwingSample {
  Eigen::Vector3d position, velocity, acceleration;
  Eigen::Quaterniond orientation;
  Eigen::Vector3d angular_velocity, angular_acceleration;  ///< world frame
};

class SwingTrajectory {
 public:
  SwingTrajectory() = default;
  /// From (p0, q0) at time 0 to (p1, q1) at `duration` (s), apex `height` (m) above the straight line.
  SwingTrajectory(const Eigen::Vector3d& p0, const Eigen::Quaterniond& q0, const Eigen::Vector3d& p1,
                  const Eigen::Quaterniond& q1, double duration, double height);

  void setTarget(const Eigen::Vector3d& p1, const Eigen::Quaterniond& q1) { p1_ = p1, q1_ = q1; }
  const Eigen::Vector3d& target() const { return p1_; }
  /// s: when the curve reaches its end.
  double duration() const { return T_; }
  /// From time `t` (in (0, duration)) on, the curve runs from where it is at t to its end at `duration` instead:
  /// its phase s(t) (the argument of the blend and of the bump) is continuous, its rate changes. Samples before t
  /// no longer follow the old timing (the controller samples forward in time only).
  void retime(double t, double duration);

  /// The sample at time t, clamped to [0, duration].
  SwingSample at(double t) const;

 private:
  Eigen::Vector3d p0_ = Eigen::Vector3d::Zero(), p1_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q0_ = Eigen::Quaterniond::Identity(), q1_ = Eigen::Quaterniond::Identity();
  double T_ = 1, h_ = 0;
  // The phase s = clamp(s0_ + (t - t0_) * rate_, 0, 1): s0_ = 0, t0_ = 0, rate_ = 1 / T_ until a retime.
  double s0_ = 0, t0_ = 0, rate_ = 1;
};

}  // namespace stride::control
