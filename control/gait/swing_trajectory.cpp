#include "control/gait/swing_trajectory.h"

#include <algorithm>
#include <cmath>

namespace stride::control {

SwingTrajectory::SwingTrajectory(const Eigen::Vector3d& p0, const Eigen::Quaterniond& q0, const Eigen::Vector3d& p1,
                                 const Eigen::Quaterniond& q1, double duration, double height)
    : p0_(p0), p1_(p1), q0_(q0.normalized()), q1_(q1.normalized()), T_(std::max(duration, 1e-3)), h_(height),
      rate_(1 / T_) {}

void SwingTrajectory::retime(double t, double duration) {
  const double s = std::clamp(s0_ + (t - t0_) * rate_, 0.0, 1.0);
  if (!(duration > t) || s >= 1) return;
  s0_ = s;
  t0_ = t;
  T_ = duration;
  rate_ = (1 - s) / (duration - t);
}

SwingSample SwingTrajectory::at(double t) const {
  const double s = std::clamp(s0_ + (t - t0_) * rate_, 0.0, 1.0);
  const double r = s > 0 && s < 1 ? rate_ : 0;  // ds/dt
  // Quintic blend with zero first and second derivatives at both ends: b(s) = 10 s^3 - 15 s^4 + 6 s^5.
  const double b = s * s * s * (10 + s * (-15 + 6 * s));
  const double db = 30 * s * s * (1 - s) * (1 - s) * r;
  const double ddb = 60 * s * (1 - s) * (1 - 2 * s) * r * r;
  // Bump 64 s^3 (1 - s)^3: height 1 at s = 1/2, zero value, slope and curvature at both ends.
  const double u = s * (1 - s);
  const double bump = 64 * u * u * u;
  const double dbump = 192 * u * u * (1 - 2 * s) * r;
  const double ddbump = 192 * (2 * u * (1 - 2 * s) * (1 - 2 * s) - 2 * u * u) * r * r;

  SwingSample out;
  const Eigen::Vector3d d = p1_ - p0_;
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ() * h_;
  out.position = p0_ + b * d + bump * up;
  out.velocity = db * d + dbump * up;
  out.acceleration = ddb * d + ddbump * up;

  // slerp(q0, q1, b): rotation about a fixed world axis w by the angle b * angle.
  Eigen::Quaterniond q1 = q1_;
  if (q0_.dot(q1) < 0) q1.coeffs() *= -1;  // the short way round
  const Eigen::AngleAxisd delta(q1 * q0_.inverse());
  const Eigen::Vector3d w = delta.axis() * delta.angle();
  out.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(b * delta.angle(), delta.axis())) * q0_;
  out.angular_velocity = db * w;
  out.angular_acceleration = ddb * w;
  return out;
}

}  // namespace stride::control
