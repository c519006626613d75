// Step-timing adaptation (loop/step_timing.h): the latest step end at which the LIP's DCM is still inside
// H_i, checked against the LIP propagated by lipStateAt (not the closed form the rule uses), and the swing curve's
// re-timing (control/gait/swing_trajectory.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "control/gait/swing_trajectory.h"
#include "loop/step_timing.h"
#include "planner/geometry/hpolytope.h"
#include "planner/lip/lip_model.h"

namespace stride::loop {
namespace {

/// A random convex polygon around the origin: faces at random angles and distances 0.3-1.5 m.
HPolytope randomPolytope(std::mt19937& rng) {
  std::uniform_real_distribution<double> ang(0, 2 * M_PI), dist(0.3, 1.5);
  std::uniform_int_distribution<int> faces(3, 8);
  HPolytope H;
  const int l = faces(rng);
  for (int j = 0; j < l; ++j) {
    const double a = 2 * M_PI * j / l + 0.5 * (ang(rng) - M_PI) / l;
    H.addFace(Vec2(std::cos(a), std::sin(a)), dist(rng));
  }
  return H;
}

struct Case {
  LipParams lip;
  HPolytope H;
  LipState x;   // at t_now = 0
  Vec2 pivot;
  double t_earliest = 0, t_nominal = 0, margin = 0;
  /// The LIP state at time t about the pivot, by (1): the input is the pivot minus the COM.
  LipState at(double t) const {
    return lipStateAt(lip, x, LipInput(pivot.x() - x(0), pivot.y() - x(2), 0), t);
  }
};

Case randomCase(std::mt19937& rng) {
  std::uniform_real_distribution<double> pos(-0.3, 0.3), vel(-0.6, 0.6), off(-0.15, 0.15), u01(0, 1);
  Case c;
  c.H = randomPolytope(rng);
  c.x << pos(rng), vel(rng), pos(rng), vel(rng), 0;
  c.pivot = Vec2(c.x(0) + off(rng), c.x(2) + off(rng));
  c.t_earliest = 0.1 * u01(rng);
  c.t_nominal = c.t_earliest + 0.35 * u01(rng);
  c.margin = 0.05 * u01(rng);
  return c;
}

TEST(StepTiming, TheEndIsTheLatestAtWhichTheDcmIsInside) {
  std::mt19937 rng(11);
  int early = 0, nominal = 0, forced = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Case c = randomCase(rng);
    const double omega = c.lip.omega();
    const double t_end = latestSafeStepEnd(c.x, c.pivot, omega, 0, c.t_earliest, c.t_nominal, c.H, c.margin);
    ASSERT_GE(t_end, c.t_earliest - 1e-12);
    ASSERT_LE(t_end, c.t_nominal + 1e-12);
    auto h = [&](int j, double t) { return c.H.b(j) - c.H.P.row(j).dot(dcmOf(c.at(t), omega)); };
    auto shrinks = [&](int j) { return h(j, 1e-3) < h(j, 0); };
    // Past t_end (when it is not the nominal end) a closing face is within the margin: no later end is safe.
    if (t_end < c.t_nominal - 1e-12) {
      double worst = 1e9;
      for (int j = 0; j < c.H.faces(); ++j)
        if (shrinks(j)) worst = std::min(worst, h(j, t_end + 1e-3) - c.margin);
      EXPECT_LT(worst, 0) << "trial " << trial;
    }
    if (t_end <= c.t_earliest + 1e-12 && c.t_earliest < c.t_nominal) {  // as early as allowed
      ++forced;
      continue;
    }
    // Up to t_end every closing face keeps the DCM at least the margin inside.
    for (int s = 0; s <= 50; ++s) {
      const double t = t_end * s / 50;
      for (int j = 0; j < c.H.faces(); ++j)
        if (shrinks(j)) {
          EXPECT_GE(h(j, t), c.margin - 1e-9) << "trial " << trial << " face " << j << " t " << t;
        }
    }
    if (t_end < c.t_nominal - 1e-12) {
      ++early;
    } else {
      ++nominal;
    }
  }
  std::printf("[ timing ] 3000 cases: %d ended early at the crossing, %d nominal, %d forced to the earliest\n", early,
              nominal, forced);
  EXPECT_GT(early, 100);  // the cases cover all three branches
  EXPECT_GT(nominal, 100);
  EXPECT_GT(forced, 100);
}

TEST(StepTiming, TheComStaysInsideUntilTheChosenEnd) {
  // The use of the rule: with the COM and the DCM inside H now, the COM path up to the chosen end stays inside H
  // (the hull argument of MpcParams::dcm_safety); up to the nominal end it often does not (counted, so that the
  // test can tell the difference).
  std::mt19937 rng(5);
  int checked = 0, left_at_nominal = 0;
  for (int trial = 0; trial < 20000 && checked < 2000; ++trial) {
    Case c = randomCase(rng);
    c.margin = 0;
    c.t_earliest = 0;
    c.t_nominal = 0.6;
    const double omega = c.lip.omega();
    if (!c.H.contains(outputOf(c.x)) || !c.H.contains(dcmOf(c.x, omega))) continue;
    ++checked;
    const double t_end = latestSafeStepEnd(c.x, c.pivot, omega, 0, 0, c.t_nominal, c.H, 0);
    bool left = false;
    for (int s = 0; s <= 60; ++s) {
      const double t = c.t_nominal * s / 60;
      const bool inside = c.H.contains(outputOf(c.at(t)), 1e-9);
      if (t <= t_end) {
        EXPECT_TRUE(inside) << "trial " << trial << " t " << t << " end " << t_end;
      }
      left |= !inside;
    }
    left_at_nominal += left;
  }
  EXPECT_EQ(checked, 2000);
  EXPECT_GT(left_at_nominal, 50);
}

TEST(StepTiming, SwingRetimeKeepsThePointAndEndsAtRest) {
  const Eigen::Vector3d p0(0.1, -0.12, 0.02), p1(0.35, -0.05, -0.01);
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  const Eigen::Quaterniond q1(Eigen::AngleAxisd(-0.4, Eigen::Vector3d::UnitZ()));
  control::SwingTrajectory s(p0, q0, p1, q1, 0.4, 0.08), original = s;
  const double t_cut = 0.15, T_new = 0.28;
  s.retime(t_cut, T_new);
  EXPECT_DOUBLE_EQ(s.duration(), T_new);
  // At the cut the position and orientation are continuous; the velocity scales by the ratio of the remaining times.
  EXPECT_LT((s.at(t_cut).position - original.at(t_cut).position).norm(), 1e-12);
  EXPECT_LT(s.at(t_cut).orientation.angularDistance(original.at(t_cut).orientation), 1e-9);
  const double ratio = (0.4 - t_cut) / (T_new - t_cut);
  EXPECT_LT((s.at(t_cut + 1e-9).velocity - ratio * original.at(t_cut).velocity).norm(), 1e-6);
  // It ends at the target, at rest, at the new duration; and the same curve is traced (the point at the new
  // time of a phase is the original's point at that phase).
  EXPECT_LT((s.at(T_new).position - p1).norm(), 1e-12);
  EXPECT_LT(s.at(T_new).velocity.norm(), 1e-12);
  EXPECT_LT(s.at(T_new).orientation.angularDistance(q1), 1e-9);
  for (double f : {0.25, 0.5, 0.75}) {
    const double t_new = t_cut + f * (T_new - t_cut), t_old = t_cut + f * (0.4 - t_cut);
    EXPECT_LT((s.at(t_new).position - original.at(t_old).position).norm(), 1e-12);
  }
  // Its velocity is the derivative of its position after the cut.
  const double h = 1e-6;
  for (double t : {0.17, 0.2, 0.25}) {
    const Eigen::Vector3d fd = (s.at(t + h).position - s.at(t - h).position) / (2 * h);
    EXPECT_LT((s.at(t).velocity - fd).norm(), 1e-6) << t;
  }
}

}  // namespace
}  // namespace stride::loop
