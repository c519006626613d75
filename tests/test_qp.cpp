// The dense QP solver (control/qp/active_set_qp.h) against known optima, hand-checkable cases and the Ipopt
// reference (tests/reference/ipopt_qp.h) on random OSC-sized problems (n = 110, 80 equality rows of which 3
// redundant, 90 inequality rows, 15 active at the optimum).
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>

#include "control/qp/active_set_qp.h"
#include "control/qp/qp_kkt.h"
#include "control/qp/random_qp.h"
#include "tests/reference/ipopt_qp.h"

namespace stride::control::qp {
namespace {

double relDiff(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).lpNorm<Eigen::Infinity>() / std::max(1.0, b.lpNorm<Eigen::Infinity>());
}
double relDiff(double a, double b) { return std::abs(a - b) / std::max(1.0, std::abs(b)); }

std::vector<int> sorted(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  return v;
}

// KKT residuals relative to the size of the data.
void expectKkt(const DenseQpProblem& p, const QpSolution& s, double tol = 1e-8) {
  const KktResiduals r = kktResiduals(p, s);
  const double scale = std::max({1.0, p.g.lpNorm<Eigen::Infinity>(), p.H.lpNorm<Eigen::Infinity>(),
                                 p.b_eq.size() ? p.b_eq.lpNorm<Eigen::Infinity>() : 0.0,
                                 p.b_in.size() ? p.b_in.lpNorm<Eigen::Infinity>() : 0.0});
  EXPECT_LE(r.stationarity, tol * scale);
  EXPECT_LE(r.equality, tol * scale);
  EXPECT_LE(r.inequality, tol * scale);
  EXPECT_EQ(r.dual, 0.0) << "an inequality multiplier is negative";
  EXPECT_LE(r.complementarity, tol * scale);
}

TEST(ActiveSetQp, BoxConstrainedHandCheck) {
  // min 1/2 (x - t)^T H (x - t), H = diag(1, 2, 4), t = (2, -3, 0.5), -1 <= x <= 1: x = (1, -1, 0.5).
  DenseQpProblem p;
  p.H = Eigen::Vector3d(1, 2, 4).asDiagonal();
  const Eigen::Vector3d t(2, -3, 0.5);
  p.g = -p.H * t;
  p.A_eq.resize(0, 3), p.b_eq.resize(0);
  p.A_in.resize(6, 3);
  p.A_in << Eigen::Matrix3d::Identity(), -Eigen::Matrix3d::Identity();
  p.b_in = Eigen::VectorXd::Ones(6);
  ActiveSetQpSolver solver;
  const QpSolution s = solver.solve(p);
  ASSERT_EQ(s.status, QpStatus::Optimal);
  EXPECT_LT((s.x - Eigen::Vector3d(1, -1, 0.5)).norm(), 1e-12);
  // Active: x0 <= 1 (multiplier H00 (t0 - 1) = 1) and -x1 <= 1 (multiplier H11 (-1 - t1) = 4).
  EXPECT_EQ(sorted(s.active_set), (std::vector<int>{0, 4}));
  EXPECT_NEAR(s.lambda_in(0), 1.0, 1e-12);
  EXPECT_NEAR(s.lambda_in(4), 4.0, 1e-12);
  EXPECT_NEAR(s.objective, p.objective(Eigen::Vector3d(1, -1, 0.5)), 1e-12);
  expectKkt(p, s, 1e-12);
}

TEST(ActiveSetQp, EqualityHandCheck) {
  // min 1/2 |x|^2  s.t. x0 + x1 + x2 = 3 (given twice: one redundant row), x2 <= 0.5.
  DenseQpProblem p;
  p.H = Eigen::Matrix3d::Identity();
  p.g = Eigen::Vector3d::Zero();
  p.A_eq.resize(2, 3);
  p.A_eq << 1, 1, 1, 2, 2, 2;
  p.b_eq = Eigen::Vector2d(3, 6);
  p.A_in.resize(1, 3);
  p.A_in << 0, 0, 1;
  p.b_in = Eigen::VectorXd::Constant(1, 0.5);
  const QpSolution s = ActiveSetQpSolver().solve(p);
  ASSERT_EQ(s.status, QpStatus::Optimal);
  EXPECT_EQ(s.equality_rank, 1);
  EXPECT_LT((s.x - Eigen::Vector3d(1.25, 1.25, 0.5)).norm(), 1e-12);
  // x + A_eq^T l + e2 mu = 0: 1.25 + (l0 + 2 l1) = 0, 0.5 + (l0 + 2 l1) + mu = 0  ->  mu = 0.75.
  EXPECT_NEAR(s.lambda_in(0), 0.75, 1e-12);
  EXPECT_NEAR(s.lambda_eq(0) + 2 * s.lambda_eq(1), -1.25, 1e-12);
  expectKkt(p, s, 1e-12);
}

TEST(ActiveSetQp, UnconstrainedAndFullyDetermined) {
  DenseQpProblem p;
  p.H = Eigen::Matrix2d::Identity() * 2;
  p.g = Eigen::Vector2d(-2, 4);
  p.A_eq.resize(0, 2), p.b_eq.resize(0), p.A_in.resize(0, 2), p.b_in.resize(0);
  QpSolution s = ActiveSetQpSolver().solve(p);
  ASSERT_EQ(s.status, QpStatus::Optimal);
  EXPECT_LT((s.x - Eigen::Vector2d(1, -2)).norm(), 1e-14);
  // Equalities fix x; an inequality that x violates is infeasible, one it satisfies is fine. (fuzz_qp found the
  // solver doing undefined behaviour here, zero-column Eigen blocks; the sanitizer build of this test catches it.)
  p.A_eq = Eigen::Matrix2d::Identity(), p.b_eq = Eigen::Vector2d(3, 4);
  p.A_in.resize(1, 2);
  p.A_in << 1, 0;
  p.b_in = Eigen::VectorXd::Constant(1, 5);
  s = ActiveSetQpSolver().solve(p);
  ASSERT_EQ(s.status, QpStatus::Optimal);
  EXPECT_LT((s.x - Eigen::Vector2d(3, 4)).norm(), 1e-14);
  p.b_in(0) = 2;
  s = ActiveSetQpSolver().solve(p);
  EXPECT_EQ(s.status, QpStatus::Infeasible);
  EXPECT_EQ(s.infeasible_constraint, 0);
}

TEST(ActiveSetQp, MatchesIpoptOnOscSizedProblems) {
  std::mt19937_64 rng(7);
  ActiveSetQpSolver solver;
  QpSolution s;
  for (int trial = 0; trial < 8; ++trial) {
    const RandomQp qp = randomQp(RandomQpSpec{}, rng);
    const DenseQpProblem& p = qp.problem;
    solver.solve(p, s);
    ASSERT_EQ(s.status, QpStatus::Optimal) << "trial " << trial;
    EXPECT_EQ(s.equality_rank, 77);
    EXPECT_EQ(sorted(s.active_set), qp.active);
    EXPECT_LT(relDiff(s.x, qp.x_star), 1e-9);
    expectKkt(p, s);
    const auto ref = reference::ipoptQp(p);
    ASSERT_TRUE(ref.has_value()) << "Ipopt failed on trial " << trial;
    EXPECT_LT(relDiff(s.x, ref->x), 1e-6) << "trial " << trial;
    EXPECT_LT(relDiff(s.objective, ref->objective), 1e-6) << "trial " << trial;
    EXPECT_LT(relDiff(s.lambda_in, ref->lambda_in), 1e-5) << "trial " << trial;
    // Multipliers of redundant rows are not unique; A_eq^T lambda_eq is.
    EXPECT_LT(relDiff(p.A_eq.transpose() * s.lambda_eq, p.A_eq.transpose() * ref->lambda_eq), 1e-5);
  }
}

TEST(ActiveSetQp, ManyRandomSizesMatchKnownOptimum) {
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> size(1, 60);
  ActiveSetQpSolver solver;
  QpSolution s;
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    RandomQpSpec spec;
    spec.n = size(rng) + 5;
    spec.n_eq = std::uniform_int_distribution<int>(0, spec.n - 2)(rng);
    spec.redundant = std::uniform_int_distribution<int>(0, 3)(rng);
    spec.n_in = std::uniform_int_distribution<int>(0, 2 * spec.n)(rng);
    const int indep = spec.n_eq - std::min(spec.redundant, spec.n_eq / 3);
    spec.active = std::uniform_int_distribution<int>(0, std::min(spec.n_in, spec.n - indep))(rng);
    const RandomQp qp = randomQp(spec, rng);
    solver.solve(qp.problem, s);
    ASSERT_EQ(s.status, QpStatus::Optimal) << "trial " << trial;
    EXPECT_EQ(sorted(s.active_set), qp.active) << "trial " << trial;
    EXPECT_LT(relDiff(s.x, qp.x_star), 1e-7) << "trial " << trial;
    expectKkt(qp.problem, s);
    ++checked;
  }
  EXPECT_EQ(checked, 300);
}

TEST(ActiveSetQp, WarmStartOnDriftedProblemSameAnswerFewerIterations) {
  std::mt19937_64 rng(3);
  ActiveSetQpSolver solver;
  QpSolution cold, warm, prev;
  long cold_iters = 0, warm_iters = 0;
  for (int seq = 0; seq < 5; ++seq) {
    RandomQp qp = randomQp(RandomQpSpec{}, rng);
    solver.solve(qp.problem, prev);
    ASSERT_EQ(prev.status, QpStatus::Optimal);
    for (int step = 0; step < 10; ++step) {
      drift(qp, 1e-3, rng);
      solver.solve(qp.problem, warm, prev.active_set);
      solver.solve(qp.problem, cold);
      ASSERT_EQ(warm.status, QpStatus::Optimal);
      ASSERT_EQ(cold.status, QpStatus::Optimal);
      EXPECT_LT(relDiff(warm.x, cold.x), 1e-9);
      EXPECT_LT(relDiff(warm.objective, cold.objective), 1e-12);
      EXPECT_EQ(sorted(warm.active_set), sorted(cold.active_set));
      EXPECT_LT(warm.iterations, cold.iterations);
      EXPECT_GT(warm.hint_added, 0);
      expectKkt(qp.problem, warm);
      cold_iters += cold.iterations, warm_iters += warm.iterations;
      prev = warm;
    }
    // The end of each sequence against Ipopt (x* is no longer the optimum after the drift).
    const auto ref = reference::ipoptQp(qp.problem);
    ASSERT_TRUE(ref.has_value());
    EXPECT_LT(relDiff(warm.x, ref->x), 1e-6);
    EXPECT_LT(relDiff(warm.objective, ref->objective), 1e-6);
  }
  EXPECT_LT(warm_iters * 3, cold_iters) << "warm " << warm_iters << " cold " << cold_iters;
}

TEST(ActiveSetQp, LongDriftSequenceColdAndWarmSatisfyKkt) {
  // The sequence of `stride bench qp --seed 1` up to its step 1265, where a sign slip in the Givens updates (a
  // rotation by pi skipped) once broke the factorization invariant J^T N = [R; 0] on a cold solve.
  std::mt19937_64 rng(1);
  ActiveSetQpSolver solver;
  QpSolution warm, cold, prev;
  RandomQp qp;
  for (int k = 0; k < 1300; ++k) {
    if (k % 100 == 0) {
      qp = randomQp(RandomQpSpec{}, rng);
      solver.solve(qp.problem, prev);
    } else {
      drift(qp, 1e-3, rng);
    }
    solver.solve(qp.problem, warm, prev.active_set);
    solver.solve(qp.problem, cold);
    ASSERT_EQ(warm.status, QpStatus::Optimal) << "step " << k;
    ASSERT_EQ(cold.status, QpStatus::Optimal) << "step " << k;
    ASSERT_LT(relDiff(warm.x, cold.x), 1e-9) << "step " << k;
    ASSERT_LT(kktResiduals(qp.problem, cold).max(), 1e-8 * std::max(1.0, qp.problem.g.lpNorm<Eigen::Infinity>()))
        << "step " << k;
    prev = warm;
  }
}

TEST(ActiveSetQp, WrongOrInvalidHintsStillOptimal) {
  std::mt19937_64 rng(5);
  const RandomQp qp = randomQp(RandomQpSpec{}, rng);
  ActiveSetQpSolver solver;
  std::vector<int> all(qp.problem.inequalities());
  std::iota(all.begin(), all.end(), 0);
  std::vector<int> junk{-3, 1000, 5, 5, 5, 0};
  for (const auto& hint : {all, junk}) {
    const QpSolution s = solver.solve(qp.problem, hint);
    ASSERT_EQ(s.status, QpStatus::Optimal);
    EXPECT_LT(relDiff(s.x, qp.x_star), 1e-9);
    EXPECT_EQ(sorted(s.active_set), qp.active);
    expectKkt(qp.problem, s);
  }
}

TEST(ActiveSetQp, DuplicateActiveInequalities) {
  // Every active row appears twice: degenerate (linearly dependent active constraints), same optimum.
  std::mt19937_64 rng(9);
  RandomQp qp = randomQp(RandomQpSpec{}, rng);
  DenseQpProblem& p = qp.problem;
  const int mi = p.inequalities(), k = static_cast<int>(qp.active.size());
  p.A_in.conservativeResize(mi + k, Eigen::NoChange);
  p.b_in.conservativeResize(mi + k);
  for (int j = 0; j < k; ++j)
    p.A_in.row(mi + j) = 2 * p.A_in.row(qp.active[j]), p.b_in(mi + j) = 2 * p.b_in(qp.active[j]);
  const QpSolution s = ActiveSetQpSolver().solve(p);
  ASSERT_EQ(s.status, QpStatus::Optimal);
  EXPECT_LT(relDiff(s.x, qp.x_star), 1e-9);
  expectKkt(p, s);
}

TEST(ActiveSetQp, InfeasibleInequalitiesReported) {
  std::mt19937_64 rng(13);
  ActiveSetQpSolver solver;
  for (int trial = 0; trial < 5; ++trial) {
    RandomQp qp = randomQp(RandomQpSpec{}, rng);
    DenseQpProblem& p = qp.problem;
    const int mi = p.inequalities();
    // a^T x <= 0 and -a^T x <= -1: contradictory.
    const Eigen::RowVectorXd a = Eigen::RowVectorXd::Random(p.variables());
    p.A_in.conservativeResize(mi + 2, Eigen::NoChange);
    p.b_in.conservativeResize(mi + 2);
    p.A_in.row(mi) = a, p.b_in(mi) = 0;
    p.A_in.row(mi + 1) = -a, p.b_in(mi + 1) = -1;
    const QpSolution s = solver.solve(p);
    EXPECT_EQ(s.status, QpStatus::Infeasible) << "trial " << trial;
    EXPECT_GE(s.infeasible_constraint, 0);
    // An inequality contradicting an equality row: a_eq^T x <= b_eq - 1.
    p.A_in.row(mi + 1) = p.A_eq.row(4), p.b_in(mi + 1) = p.b_eq(4) - 1;
    p.b_in(mi) = 1e6;
    const QpSolution s2 = solver.solve(p);
    EXPECT_EQ(s2.status, QpStatus::Infeasible) << "trial " << trial;
    EXPECT_EQ(s2.infeasible_constraint, mi + 1);
  }
}

TEST(ActiveSetQp, InconsistentEqualitiesReported) {
  std::mt19937_64 rng(17);
  RandomQp qp = randomQp(RandomQpSpec{}, rng);
  DenseQpProblem& p = qp.problem;
  const int r = qp.redundant_rows[0];
  p.b_eq(r) += 1e-3;  // a redundant row that no longer agrees with the rows it combines
  const QpSolution s = ActiveSetQpSolver().solve(p);
  EXPECT_EQ(s.status, QpStatus::InconsistentEqualities);
  EXPECT_GE(s.inconsistent_equality, 0);
  // Tiny roundoff-level disagreement is accepted as redundant.
  p.b_eq(r) -= 1e-3 - 1e-13;
  EXPECT_EQ(ActiveSetQpSolver().solve(p).status, QpStatus::Optimal);
}

TEST(ActiveSetQp, NonConvexReported) {
  DenseQpProblem p;
  p.H = Eigen::Vector2d(1, -1).asDiagonal();
  p.g = Eigen::Vector2d::Zero();
  p.A_eq.resize(0, 2), p.b_eq.resize(0), p.A_in.resize(0, 2), p.b_in.resize(0);
  EXPECT_EQ(ActiveSetQpSolver().solve(p).status, QpStatus::NonConvex);
  p.H = Eigen::Vector2d(1, 0).asDiagonal();  // singular
  EXPECT_EQ(ActiveSetQpSolver().solve(p).status, QpStatus::NonConvex);
  // Indefinite H that is positive definite on the null space of A_eq (x1 = 0): fine.
  p.H = Eigen::Vector2d(1, -1).asDiagonal();
  p.g = Eigen::Vector2d(-1, 0);
  p.A_eq.resize(1, 2);
  p.A_eq << 0, 1;
  p.b_eq = Eigen::VectorXd::Zero(1);
  const QpSolution s = ActiveSetQpSolver().solve(p);
  ASSERT_EQ(s.status, QpStatus::Optimal);
  EXPECT_LT((s.x - Eigen::Vector2d(1, 0)).norm(), 1e-14);
}

TEST(ActiveSetQp, MaxIterationsAndInvalidInputReported) {
  std::mt19937_64 rng(19);
  const RandomQp qp = randomQp(RandomQpSpec{}, rng);
  ActiveSetQpOptions opt;
  opt.max_iterations = 3;
  const QpSolution s = ActiveSetQpSolver(opt).solve(qp.problem);
  EXPECT_EQ(s.status, QpStatus::MaxIterations);
  EXPECT_EQ(s.iterations, 3);
  DenseQpProblem bad = qp.problem;
  bad.b_in.resize(3);
  EXPECT_EQ(ActiveSetQpSolver().solve(bad).status, QpStatus::InvalidInput);
  bad = qp.problem;
  bad.g(0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(ActiveSetQpSolver().solve(bad).status, QpStatus::InvalidInput);
}

TEST(ActiveSetQp, NonSymmetricHessianIsInvalidInput) {
  // Found by fuzz_qp: with H != H^T the solver used to return "optimal" answers that were not stationary.
  DenseQpProblem p;
  p.H = Eigen::Matrix2d::Identity();
  p.H(0, 1) = 0.5;  // H(1, 0) stays 0
  p.g = Eigen::Vector2d(1, 1);
  p.A_eq.resize(0, 2), p.b_eq.resize(0), p.A_in.resize(0, 2), p.b_in.resize(0);
  EXPECT_EQ(ActiveSetQpSolver().solve(p).status, QpStatus::InvalidInput);
  p.H(1, 0) = 0.5;
  EXPECT_EQ(ActiveSetQpSolver().solve(p).status, QpStatus::Optimal);
}

TEST(ActiveSetQp, NumericallyZeroHessianIsNotOptimal) {
  // Found by fuzz_qp: a "positive definite" subnormal H passed the Cholesky test and the solution overflowed to
  // inf / nan while the status said optimal. (With H = 1e-300 I the optimum -g / 1e-300 is finite and is optimal.)
  DenseQpProblem p;
  p.H = Eigen::Matrix2d::Identity() * 1e-310;
  p.g = Eigen::Vector2d(1, -1);
  p.A_eq.resize(0, 2), p.b_eq.resize(0), p.A_in.resize(0, 2), p.b_in.resize(0);
  const QpSolution s = ActiveSetQpSolver().solve(p);
  EXPECT_NE(s.status, QpStatus::Optimal);
  EXPECT_EQ(s.status, QpStatus::NonConvex);
}

TEST(ActiveSetQp, BadlyScaledDataIsANumericalFailureNotAnInfeasibleOptimum) {
  // Found by fuzz_qp: H = 1.8e-277 against g = 6.6e5 and a constraint x >= 0.23; the dual method lost every digit
  // and returned x = 0 as "optimal". The result is now verified against the constraints.
  DenseQpProblem p;
  p.H = Eigen::MatrixXd::Constant(1, 1, 1.84e-277);
  p.g = Eigen::VectorXd::Constant(1, 659456);
  p.A_eq.resize(0, 1), p.b_eq.resize(0);
  p.A_in = Eigen::MatrixXd::Constant(1, 1, -937088);
  p.b_in = Eigen::VectorXd::Constant(1, -213199);
  const QpSolution s = ActiveSetQpSolver().solve(p);
  if (s.status == QpStatus::Optimal) {
    EXPECT_GE(s.x(0), 213199.0 / 937088.0 * (1 - 1e-9));  // then it must hold
  }
  EXPECT_NE(s.status, QpStatus::Infeasible);  // x = 1 is feasible
}

TEST(ActiveSetQp, SolverReusedAcrossSizes) {
  std::mt19937_64 rng(23);
  ActiveSetQpSolver solver;
  QpSolution s;
  for (int n : {110, 20, 110, 7}) {
    RandomQpSpec spec;
    spec.n = n, spec.n_eq = n / 2, spec.n_in = n, spec.active = n / 5;
    const RandomQp qp = randomQp(spec, rng);
    solver.solve(qp.problem, s);
    ASSERT_EQ(s.status, QpStatus::Optimal);
    EXPECT_LT(relDiff(s.x, qp.x_star), 1e-9);
  }
}

}  // namespace
}  // namespace stride::control::qp
