// The reduced OSC-QP (vdot eliminated through the dynamics (16)) against the full form it replaces: on random
// OSC-shaped inputs, both solved by the same QP solver, the torques, forces and accelerations agree.
#include <gtest/gtest.h>

#include <Eigen/QR>
#include <random>

#include "control/osc/osc_qp.h"
#include "control/qp/active_set_qp.h"
#include "control/qp/random_qp.h"

namespace stride::control {
namespace {

Eigen::MatrixXd randomMatrix(int r, int c, std::mt19937_64& rng) { return control::qp::gaussian(r, c, rng); }

// A floating-base system: nv = 6 + joints, every joint actuated except `passive` of them, `feet` stance feet with
// 4 contact points each, nh loop rows, 3 tasks. Gravity-like bias so that the contacts must carry load.
OscQpInput randomInput(std::mt19937_64& rng, int joints, int passive, int feet, int nh) {
  const int nv = 6 + joints, nu = joints - passive;
  OscQpInput in;
  const Eigen::MatrixXd A = randomMatrix(nv, nv, rng);
  in.D = A * A.transpose() + nv * Eigen::MatrixXd::Identity(nv, nv);
  in.c = randomMatrix(nv, 1, rng);
  in.c(2) += 50;  // weight along the base's z
  in.S_T = Eigen::MatrixXd::Zero(nv, nu);
  for (int a = 0; a < nu; ++a) in.S_T(6 + a, a) = 1 + 0.1 * a;  // a gear per actuator
  in.tau_max = Eigen::VectorXd::Constant(nu, 40.0);
  for (int k = 0; k < 3; ++k) {
    OscTask t;
    t.name = "task" + std::to_string(k);
    const int rows = 3 + 2 * k;
    t.J = randomMatrix(rows, nv, rng);
    t.drift = randomMatrix(rows, 1, rng);
    t.a_des = 5 * randomMatrix(rows, 1, rng);
    t.weight = Eigen::VectorXd::Constant(rows, std::pow(10.0, k));
    in.tasks.push_back(t);
  }
  for (int f = 0; f < feet; ++f) {
    OscContact c;
    c.J6 = randomMatrix(6, nv, rng);
    c.a6 = randomMatrix(6, 1, rng);
    for (int p = 0; p < 4; ++p) {
      Eigen::MatrixXd Jp = randomMatrix(3, nv, rng);
      Jp.block(0, 0, 3, 3) += 3 * Eigen::Matrix3d::Identity();  // the base's translation moves the point
      c.point_J.push_back(Jp);
    }
    c.mu = 0.4;
    c.min_normal = 1;
    in.contacts.push_back(c);
  }
  in.J_h = randomMatrix(nh, nv, rng);
  in.a_h = randomMatrix(nh, 1, rng);
  return in;
}

TEST(ControlOscQp, ReducedFormHasTheFullFormsOptimum) {
  std::mt19937_64 rng(7);
  int compared = 0, with_active = 0;
  double worst_tau = 0, worst_vdot = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int feet = 1 + trial % 2;
    const OscQpInput in = randomInput(rng, 14, 2, feet, trial % 3 == 0 ? 0 : 3);
    control::qp::ActiveSetQpSolver solver;
    const control::qp::QpSolution full = solver.solve(buildOscQp(in));
    ReducedOscQp reduced;
    ASSERT_TRUE(buildReducedOscQp(in, reduced));
    EXPECT_EQ(reduced.qp.variables(), reduced.layout.size() - reduced.layout.nv);
    EXPECT_EQ(reduced.qp.equalities(), 6 * feet + reduced.layout.nh);
    const control::qp::QpSolution red = solver.solve(reduced.qp);
    // Both forms meet the same constraints, so they are feasible or not together.
    ASSERT_EQ(full.status == control::qp::QpStatus::Optimal, red.status == control::qp::QpStatus::Optimal)
        << "trial " << trial << ": " << control::qp::toString(full.status) << " vs "
        << control::qp::toString(red.status);
    if (full.status != control::qp::QpStatus::Optimal) continue;
    ++compared;
    if (!red.active_set.empty()) ++with_active;
    const Eigen::VectorXd x = reduced.full(red.x);
    const OscLayout& L = reduced.layout;
    const double scale = std::max(1.0, full.x.lpNorm<Eigen::Infinity>());
    const double d_tau = (x.segment(L.tau(), L.size() - L.nv) - full.x.tail(L.size() - L.nv)).lpNorm<Eigen::Infinity>();
    const double d_vdot = (x.head(L.nv) - full.x.head(L.nv)).lpNorm<Eigen::Infinity>();
    worst_tau = std::max(worst_tau, d_tau / scale);
    worst_vdot = std::max(worst_vdot, d_vdot / scale);
    EXPECT_LT(d_tau, 1e-6 * scale) << "trial " << trial;
    EXPECT_LT(d_vdot, 1e-6 * scale) << "trial " << trial;
    // The same inequalities are active (friction, normal force, torque limits: indices agree between the forms).
    std::vector<int> a = full.active_set, b = red.active_set;
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    EXPECT_EQ(a, b) << "trial " << trial;
  }
  std::printf("[ osc ] %d of 200 random OSC QPs optimal (%d with active inequalities); worst relative difference "
              "tau/f/lambda %.2g, vdot %.2g\n", compared, with_active, worst_tau, worst_vdot);
  EXPECT_GE(compared, 150);
  EXPECT_GE(with_active, 50);  // the comparison covers solutions on the constraints, not only interior ones
}

TEST(ControlOscQp, ReducedFormRefusesAnInertiaThatIsNotPositiveDefinite) {
  std::mt19937_64 rng(3);
  OscQpInput in = randomInput(rng, 8, 0, 1, 0);
  in.D(0, 0) = -1;
  ReducedOscQp reduced;
  EXPECT_FALSE(buildReducedOscQp(in, reduced));
}

}  // namespace
}  // namespace stride::control
