// 3-D LIP (paper Sec. II): the discretization (3) against the closed-form pendulum solution (1).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "planner/lip/lip_model.h"

using namespace stride;

namespace {
// The LIP over a fixed stance foot p: x(t) = p + (x0 - p) cosh(w t) + xd0 / w sinh(w t), written independently
// of (1); the input is u = p - x0.
double closedFormPosition(double x0, double xd0, double p, double w, double t) {
  return p + (x0 - p) * std::cosh(w * t) + xd0 / w * std::sinh(w * t);
}
double closedFormVelocity(double x0, double xd0, double p, double w, double t) {
  return (x0 - p) * w * std::sinh(w * t) + xd0 * std::cosh(w * t);
}
}  // namespace

TEST(Lip, DiscretizationMatchesClosedFormAtRandomStates) {
  LipParams p;
  LipDiscrete d = discretize(p);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-2, 2);
  const double w = p.omega();
  for (int trial = 0; trial < 1000; ++trial) {
    LipState x;
    x << U(rng) * 10, U(rng), U(rng) * 10, U(rng), U(rng) * 3;
    LipInput u(U(rng) * 0.3, U(rng) * 0.3, U(rng) * 0.2);
    LipState next = d.A * x + d.B * u;
    EXPECT_NEAR(next(0), closedFormPosition(x(0), x(1), x(0) + u(0), w, p.T), 1e-12);
    EXPECT_NEAR(next(1), closedFormVelocity(x(0), x(1), x(0) + u(0), w, p.T), 1e-12);
    EXPECT_NEAR(next(2), closedFormPosition(x(2), x(3), x(2) + u(1), w, p.T), 1e-12);
    EXPECT_NEAR(next(3), closedFormVelocity(x(2), x(3), x(2) + u(1), w, p.T), 1e-12);
    EXPECT_NEAR(next(4), x(4) + u(2), 1e-15);  // (2)
    EXPECT_LT((lipStateAt(p, x, u, p.T) - next).norm(), 1e-12);
  }
}

TEST(Lip, ContinuousStateSatisfiesTheDynamicsWithinAStep) {
  LipParams p;
  LipState x;
  x << 1, 0.3, -2, -0.2, 0.4;
  LipInput u(0.05, 0.2, 0.1);
  const double g_over_h = p.g / p.H, h = 1e-4;
  for (double t = h; t < p.T - h; t += p.T / 17) {
    LipState a = lipStateAt(p, x, u, t - h), b = lipStateAt(p, x, u, t), c = lipStateAt(p, x, u, t + h);
    EXPECT_NEAR((c(0) - a(0)) / (2 * h), b(1), 1e-6);  // velocity is the derivative of position
    // xdd = (g/H) (x - foot), foot = x0 + u^x: at t = 0 this is the paper's xdd = -(g/H) u^x
    EXPECT_NEAR((c(1) - a(1)) / (2 * h), g_over_h * (b(0) - (x(0) + u(0))), 1e-5);
    EXPECT_NEAR((c(3) - a(3)) / (2 * h), g_over_h * (b(2) - (x(2) + u(1))), 1e-5);
  }
  EXPECT_LT((lipStateAt(p, x, u, 0).head<4>() - x.head<4>()).norm(), 1e-15);
}

TEST(Lip, OutputAndSelection) {
  LipState x;
  x << 1, 2, 3, 4, 5;
  EXPECT_EQ(outputMatrix() * x, Eigen::Vector2d(1, 3));
  Eigen::Matrix<double, 5, 1> sx;
  sx << 1, 3, 5, 2, 4;
  EXPECT_EQ(selectionMatrix() * x, sx);
}

TEST(Lip, BadParametersAreRejected) {
  LipParams p;
  p.H = 0;
  EXPECT_THROW(discretize(p), std::invalid_argument);
  p = LipParams{};
  p.T = -1;
  EXPECT_THROW(validate(p), std::invalid_argument);
}
