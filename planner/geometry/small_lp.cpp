#include "planner/geometry/small_lp.h"

#include <Eigen/Dense>
#include <cmath>
#include <vector>

namespace stride {
namespace {

constexpr double kPivotTol = 1e-11;
constexpr double kCostTol = 1e-11;

// Tableau for min f.x s.t. E x = g, x >= 0 with E: 3 x n. T is 4 x (n + 1): rows 0..2 constraints, row 3 the
// reduced costs; column n the right-hand side (row 3: minus the objective value).
struct Tableau {
  Eigen::MatrixXd T;
  std::vector<int> basis;  // basic column of each constraint row, -1 for a row dropped as redundant
  int n;

  void pivot(int row, int col) {
    T.row(row) /= T(row, col);
    for (int r = 0; r < T.rows(); ++r)
      if (r != row && T(r, col) != 0) T.row(r) -= T(r, col) * T.row(row);
    basis[row] = col;
  }

  // Simplex on columns [0, allowed) with Bland's rule. Returns false if unbounded.
  LpStatus run(int allowed, int& iterations, int max_iterations) {
    while (true) {
      int enter = -1;
      for (int j = 0; j < allowed; ++j)
        if (T(3, j) < -kCostTol) {
          enter = j;
          break;
        }
      if (enter < 0) return LpStatus::Optimal;
      if (iterations >= max_iterations) return LpStatus::IterationLimit;
      int leave = -1;
      double best = 0;
      for (int r = 0; r < 3; ++r) {
        if (basis[r] < 0 || T(r, enter) <= kPivotTol) continue;
        double ratio = T(r, n) / T(r, enter);
        if (leave < 0 || ratio < best - 1e-14 || (std::abs(ratio - best) <= 1e-14 && basis[r] < basis[leave]))
          leave = r, best = ratio;
      }
      if (leave < 0) return LpStatus::Unbounded;
      pivot(leave, enter);
      ++iterations;
    }
  }
};

}  // namespace

LpResult solveLp3(const Eigen::Vector3d& c, const Eigen::Matrix<double, Eigen::Dynamic, 3>& A,
                  const Eigen::VectorXd& b, int max_iterations) {
  LpResult res;
  const int m = static_cast<int>(A.rows());
  // Dual in standard form: columns 0..m-1 are lambda, m..m+2 the phase-1 artificials.
  Tableau tab;
  tab.n = m + 3;
  tab.T = Eigen::MatrixXd::Zero(4, tab.n + 1);
  tab.basis = {m, m + 1, m + 2};
  for (int k = 0; k < 3; ++k) {
    double sign = c(k) < 0 ? -1.0 : 1.0;
    tab.T.block(k, 0, 1, m) = sign * A.col(k).transpose();
    tab.T(k, m + k) = 1.0;
    tab.T(k, tab.n) = sign * c(k);
  }
  // Phase 1: minimize the sum of artificials; reduced costs = -(sum of rows) on the lambda columns.
  tab.T.row(3).setZero();
  for (int k = 0; k < 3; ++k) {
    tab.T.block(3, 0, 1, m) -= tab.T.block(k, 0, 1, m);
    tab.T(3, tab.n) -= tab.T(k, tab.n);
  }
  LpStatus s = tab.run(m, res.iterations, max_iterations);
  if (s == LpStatus::IterationLimit) return res;
  if (-tab.T(3, tab.n) > 1e-9 * (1.0 + c.norm())) {
    // The dual is infeasible: the primal is unbounded or infeasible. With every polytope bounded by the workspace
    // the primal is never infeasible in stride's use (r can always decrease), so report Unbounded.
    res.status = LpStatus::Unbounded;
    return res;
  }
  // Drive artificials out of the basis; a row that cannot be pivoted is redundant.
  for (int r = 0; r < 3; ++r) {
    if (tab.basis[r] < m) continue;
    int col = -1;
    for (int j = 0; j < m && col < 0; ++j)
      if (std::abs(tab.T(r, j)) > 1e-9) col = j;
    if (col >= 0)
      tab.pivot(r, col);
    else
      tab.basis[r] = -1;
  }
  // Phase 2: costs b on lambda.
  tab.T.row(3).setZero();
  tab.T.block(3, 0, 1, m) = b.transpose();
  for (int r = 0; r < 3; ++r) {
    int j = tab.basis[r];
    if (j < 0) continue;
    double cj = tab.T(3, j);
    if (cj != 0) tab.T.row(3) -= cj * tab.T.row(r);
  }
  s = tab.run(m, res.iterations, max_iterations);
  if (s == LpStatus::Unbounded) {
    res.status = LpStatus::Infeasible;  // dual unbounded below: primal infeasible
    return res;
  }
  if (s == LpStatus::IterationLimit) return res;
  // Primal solution: the basic constraints are tight.
  Eigen::Matrix3d AB;
  Eigen::Vector3d bB;
  int rows = 0;
  for (int r = 0; r < 3; ++r)
    if (tab.basis[r] >= 0) {
      AB.row(rows) = A.row(tab.basis[r]);
      bB(rows) = b(tab.basis[r]);
      ++rows;
    }
  if (rows < 3) {
    res.status = LpStatus::Unbounded;  // rank-deficient constraints: the optimum is not a vertex
    return res;
  }
  res.z = AB.fullPivLu().solve(bB);
  res.value = c.dot(res.z);
  res.status = LpStatus::Optimal;
  return res;
}

}  // namespace stride
