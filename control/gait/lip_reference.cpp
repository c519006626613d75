#include "control/gait/lip_reference.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace stride::control {

LipReference::LipReference(double omega, double t0, const Eigen::Vector2d& c0, const Eigen::Vector2d& cd0,
                           const Eigen::Vector2d& pivot, double height)
    : w_(omega), t0_(t0), h_(height), c0_(c0), cd0_(cd0), p_(pivot) {}

ComSample LipReference::at(double t) const {
  // (1): c(tau) = p + (c0 - p) cosh(w tau) + cd0 / w sinh(w tau).
  const double tau = std::max(0.0, t - t0_);
  const double ch = std::cosh(w_ * tau), sh = std::sinh(w_ * tau);
  const Eigen::Vector2d e0 = c0_ - p_;
  const Eigen::Vector2d e = e0 * ch + cd0_ / w_ * sh;
  const Eigen::Vector2d ed = e0 * w_ * sh + cd0_ * ch;
  ComSample s;
  s.position << p_ + e, h_;
  s.velocity << ed, 0;
  s.acceleration << w_ * w_ * e, 0;
  return s;
}

QuinticComPath::QuinticComPath(double t0, double T, const ComSample& from, const ComSample& to)
    : t0_(t0), T_(std::max(T, 1e-3)) {
  // Solve for c3..c5 from the end conditions; c0..c2 are the start conditions.
  const double T2 = T_ * T_, T3 = T2 * T_, T4 = T3 * T_, T5 = T4 * T_;
  Eigen::Matrix3d M;
  M << T3, T4, T5, 3 * T2, 4 * T3, 5 * T4, 6 * T_, 12 * T2, 20 * T3;
  const Eigen::Matrix3d Minv = M.inverse();
  for (int k = 0; k < 3; ++k) {
    const double p0 = from.position(k), v0 = from.velocity(k), a0 = from.acceleration(k);
    const Eigen::Vector3d rhs(to.position(k) - (p0 + v0 * T_ + 0.5 * a0 * T2), to.velocity(k) - (v0 + a0 * T_),
                              to.acceleration(k) - a0);
    const Eigen::Vector3d hi = Minv * rhs;
    c_.row(k) << p0, v0, 0.5 * a0, hi(0), hi(1), hi(2);
  }
}

ComSample QuinticComPath::at(double t) const {
  const double s = std::clamp(t - t0_, 0.0, T_);
  ComSample out;
  for (int k = 0; k < 3; ++k) {
    const auto c = c_.row(k);
    out.position(k) = c(0) + s * (c(1) + s * (c(2) + s * (c(3) + s * (c(4) + s * c(5)))));
    out.velocity(k) = c(1) + s * (2 * c(2) + s * (3 * c(3) + s * (4 * c(4) + s * 5 * c(5))));
    out.acceleration(k) = 2 * c(2) + s * (6 * c(3) + s * (12 * c(4) + s * 20 * c(5)));
  }
  return out;
}

}  // namespace stride::control
