// The safest step (loop/safest_step.h), against a brute-force search over the reachability rectangle: on
// random polytopes and states (including states rushing out of H_i, where MPC(i) is infeasible), the LP's foot is
// reachable and no foot of a fine grid puts C x_1 and its capture point deeper inside.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "loop/safest_step.h"
#include "planner/geometry/hpolytope.h"

using namespace stride;
using namespace stride::loop;

namespace {

/// min over faces of h_j(C x_1) and h_j(xi_1) for the foot offset u (world frame), as the LP defines it.
double depthOf(const LipState& x0, const Eigen::Vector2d& u, const HPolytope& H, const LipDiscrete& lip) {
  const LipState x1 = lip.A * x0 + lip.B * LipInput(u.x(), u.y(), 0);
  const Vec2 y(x1(0), x1(2)), xi(x1(0) + x1(1) / lip.omega, x1(2) + x1(3) / lip.omega);
  return std::min(H.margin(y), H.margin(xi));
}

/// A random convex polygon around the origin: `faces` tangent lines of a circle of radius 0.3-1.5 m.
HPolytope randomPolytope(std::mt19937& rng, int faces) {
  std::uniform_real_distribution<double> rad(0.3, 1.5), jitter(-0.3, 0.3);
  HPolytope H;
  for (int j = 0; j < faces; ++j) {
    const double a = 2 * M_PI * (j + 0.5 + jitter(rng)) / faces;
    H.addFace(Vec2(std::cos(a), std::sin(a)), rad(rng));
  }
  return H;
}

}  // namespace

TEST(SafestStep, NoReachableFootIsSaferOnRandomInstances) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> pos(-0.3, 0.3), vel(-1.5, 1.5), ang(-M_PI, M_PI);
  const LipDiscrete lip = discretize(LipParams{});
  MpcParams params;
  int outside = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const HPolytope H = randomPolytope(rng, 4 + trial % 5);
    LipState x0;
    x0 << pos(rng), vel(rng), pos(rng), vel(rng), ang(rng);
    const Foot foot = trial % 2 ? Foot::Left : Foot::Right;
    const auto s = safestStep(x0, foot, H, lip, params);
    ASSERT_TRUE(s) << "trial " << trial;
    // The foot is reachable (5) in the heading frame.
    const double c = std::cos(x0(4)), sn = std::sin(x0(4));
    const double rx = c * s->u(0) + sn * s->u(1), ry = -sn * s->u(0) + c * s->u(1);
    const double lo = foot == Foot::Left ? params.reach_y_inner : -params.reach_y_outer;
    const double hi = foot == Foot::Left ? params.reach_y_outer : -params.reach_y_inner;
    EXPECT_GE(rx, params.reach_x_min - 1e-9);
    EXPECT_LE(rx, params.reach_x_max + 1e-9);
    EXPECT_GE(ry, lo - 1e-9);
    EXPECT_LE(ry, hi + 1e-9);
    EXPECT_EQ(s->u(2), 0);
    // Its depth is what it claims, and no grid foot does better.
    EXPECT_NEAR(depthOf(x0, s->u.head<2>(), H, lip), s->depth, 1e-9) << "trial " << trial;
    double best = -1e9;
    for (int i = 0; i <= 60; ++i)
      for (int k = 0; k <= 60; ++k) {
        const double fx = params.reach_x_min + (params.reach_x_max - params.reach_x_min) * i / 60.0;
        const double fy = lo + (hi - lo) * k / 60.0;
        const Eigen::Vector2d u(c * fx - sn * fy, sn * fx + c * fy);
        best = std::max(best, depthOf(x0, u, H, lip));
      }
    EXPECT_GE(s->depth, best - 1e-9) << "trial " << trial;
    outside += s->depth < 0;
  }
  // Some states are beyond saving (the safest step is still outside): the test covers both kinds.
  EXPECT_GT(outside, 10);
  EXPECT_LT(outside, 290);
}

TEST(SafestStep, TowardSafetyMovesACaptureStepJustEnough) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> pos(-0.3, 0.3), vel(-1.5, 1.5), ang(-M_PI, M_PI), off(-0.6, 0.6);
  const LipDiscrete lip = discretize(LipParams{});
  const MpcParams params;
  int moved = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const HPolytope H = randomPolytope(rng, 4 + trial % 4);
    LipState x0;
    x0 << pos(rng), vel(rng), pos(rng), vel(rng), ang(rng);
    const auto safe = safestStep(x0, trial % 2 ? Foot::Left : Foot::Right, H, lip, params);
    ASSERT_TRUE(safe);
    const Eigen::Vector2d preferred(off(rng), off(rng)), best = safe->u.head<2>();
    const double depth = 0.05, target = std::min(depth, safe->depth);
    const Eigen::Vector2d u = towardSafety(x0, preferred, *safe, depth, H, lip);
    EXPECT_GE(depthOf(x0, u, H, lip), target - 1e-9) << "trial " << trial;
    // On the segment from the preferred foot to the safest one ...
    const Eigen::Vector2d seg = best - preferred;
    const double lambda = seg.norm() > 0 ? (u - preferred).dot(seg) / seg.squaredNorm() : 0;
    EXPECT_NEAR((preferred + lambda * seg - u).norm(), 0, 1e-9);
    EXPECT_GE(lambda, -1e-12);
    EXPECT_LE(lambda, 1 + 1e-12);
    // ... and no closer point of it reaches the target.
    if (lambda > 1e-9) {
      ++moved;
      EXPECT_LT(depthOf(x0, preferred + (lambda - 1e-6) * seg, H, lip), target) << "trial " << trial;
    } else {
      EXPECT_GE(depthOf(x0, preferred, H, lip), target);
    }
  }
  EXPECT_GT(moved, 20);
}
