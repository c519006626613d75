#pragma once
// The swing foot's desired motion during one step (paper Sec. IV-B-1): position from lift-off to the MPC's foot
// placement u_k along a quintic (zero velocity and acceleration at both ends) with a vertical bump of a given
// apex height, and orientation by spherical linear interpolation (slerp) between the lift-off and the landing
// orientation. The landing point may change while the foot swings (a new MPC solution): the curve keeps its
// start and bends to the new end.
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
  double duration() const { return T_; }

  /// The sample at time t, clamped to [0, duration].
  SwingSample at(double t) const;

 private:
  Eigen::Vector3d p0_ = Eigen::Vector3d::Zero(), p1_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q0_ = Eigen::Quaterniond::Identity(), q1_ = Eigen::Quaterniond::Identity();
  double T_ = 1, h_ = 0;
};

}  // namespace stride::control
