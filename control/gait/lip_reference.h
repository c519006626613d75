#pragma once
// The desired trajectory of Digit's centre of mass during one step (paper Sec. IV-B-1): the 3-D LIP's
// continuous-time solution (1) from an anchor state measured on the robot, with the stance foot as the pivot
// (COP) and the constant height H. Re-anchoring it when a new MPC solution arrives incorporates "more recent
// information from Digit", as the paper does.
#include <Eigen/Core>

namespace stride::control {

struct ComSample {
  Eigen::Vector3d position, velocity, acceleration;
};

class LipReference {
 public:
  LipReference() = default;
  /// (1) on x and y from (c0, cd0) at time t0 about the pivot p (world x, y); z held at `height`.
  LipReference(double omega, double t0, const Eigen::Vector2d& c0, const Eigen::Vector2d& cd0,
               const Eigen::Vector2d& pivot, double height);

  ComSample at(double t) const;
  const Eigen::Vector2d& pivot() const { return p_; }
  double height() const { return h_; }

 private:
  double w_ = 1, t0_ = 0, h_ = 0;
  Eigen::Vector2d c0_ = Eigen::Vector2d::Zero(), cd0_ = Eigen::Vector2d::Zero(), p_ = Eigen::Vector2d::Zero();
};

/// A quintic polynomial on each axis from (p0, v0, a0) at t0 to (p1, v1, a1) at t0 + T; clamped to [t0, t0 + T].
/// Used for the double-support phases (weight shift before the first step, settling to stand).
class QuinticComPath {
 public:
  QuinticComPath() = default;
  QuinticComPath(double t0, double T, const ComSample& from, const ComSample& to);
  ComSample at(double t) const;
  double endTime() const { return t0_ + T_; }

 private:
  double t0_ = 0, T_ = 1;
  Eigen::Matrix<double, 3, 6> c_ = Eigen::Matrix<double, 3, 6>::Zero();  // coefficients of s^0..s^5, s = t - t0
};

}  // namespace stride::control
