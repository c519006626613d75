#include "planner/lip/lip_model.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace stride {

double LipParams::omega() const { return std::sqrt(g / H); }

void validate(const LipParams& p) {
  auto check = [](double v, const char* name) {
    if (!std::isfinite(v) || v <= 0)
      throw std::invalid_argument(std::string("LIP parameter ") + name + " must be finite and > 0, got " +
                                  std::to_string(v));
  };
  check(p.H, "H");
  check(p.T, "T");
  check(p.g, "g");
}

namespace {
// (1): [x(t), xd(t)] = Ahat(t) [x(0), xd(0)] + Bhat(t) u.
void axisMatrices(double w, double t, Eigen::Matrix2d& Ahat, Eigen::Vector2d& Bhat) {
  double c = std::cosh(w * t), s = std::sinh(w * t);
  Ahat << 1, s / w, 0, c;
  Bhat << 1 - c, -w * s;
}
}  // namespace

LipDiscrete discretize(const LipParams& p) {
  validate(p);
  Eigen::Matrix2d Ahat;
  Eigen::Vector2d Bhat;
  axisMatrices(p.omega(), p.T, Ahat, Bhat);
  LipDiscrete d;
  // (3): A = diag{Â, Â, 1}, B = diag{B̂, B̂, 1}.
  d.A.setZero();
  d.B.setZero();
  d.A.block<2, 2>(0, 0) = Ahat;
  d.A.block<2, 2>(2, 2) = Ahat;
  d.A(4, 4) = 1;
  d.B.block<2, 1>(0, 0) = Bhat;
  d.B.block<2, 1>(2, 1) = Bhat;
  d.B(4, 2) = 1;
  d.omega = p.omega();
  d.T = p.T;
  return d;
}

LipState lipStateAt(const LipParams& p, const LipState& x0, const LipInput& u, double t) {
  Eigen::Matrix2d Ahat;
  Eigen::Vector2d Bhat;
  axisMatrices(p.omega(), t, Ahat, Bhat);
  LipState x;
  x.segment<2>(0) = Ahat * x0.segment<2>(0) + Bhat * u(0);
  x.segment<2>(2) = Ahat * x0.segment<2>(2) + Bhat * u(1);
  x(4) = x0(4) + u(2);  // (2)
  return x;
}

Eigen::Matrix<double, 2, 5> outputMatrix() {
  Eigen::Matrix<double, 2, 5> C = Eigen::Matrix<double, 2, 5>::Zero();
  C(0, 0) = 1;  // (4)
  C(1, 2) = 1;
  return C;
}

Eigen::Matrix<double, 5, 5> selectionMatrix() {
  Eigen::Matrix<double, 5, 5> S = Eigen::Matrix<double, 5, 5>::Zero();
  S(0, 0) = 1;  // (12): [x, y, theta, xd, yd]
  S(1, 2) = 1;
  S(2, 4) = 1;
  S(3, 1) = 1;
  S(4, 3) = 1;
  return S;
}

double captureStepTravel(const LipState& x0, const LipDiscrete& lip) {
  return std::hypot(x0(1), x0(3)) * (1 - std::exp(-lip.omega * lip.T)) / lip.omega;
}

}  // namespace stride
