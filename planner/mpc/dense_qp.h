#pragma once
// A small dense convex QP, min 1/2 x^T H x + g^T x s.t. A x <= b (H positive definite), by a primal-dual
// interior-point method with Mehrotra's predictor-corrector (Nocedal & Wright, Numerical Optimization, 2nd ed.,
// Sec. 16.6, Algorithm 16.4). Sized for the SQP subproblems: ~10 variables, ~100 rows.
#include <Eigen/Core>

namespace stride {

struct DenseQp {
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
};

struct DenseQpResult {
  bool converged = false;
  Eigen::VectorXd x;       ///< primal solution
  Eigen::VectorXd lambda;  ///< multipliers of A x <= b (>= 0)
  int iterations = 0;
};

/// Converged when the dual and primal residuals are below tol (relative to 1 + the data's size) and the mean
/// complementarity s^T lambda / m is below tol; a solve that stalls in round-off first is accepted at 100 tol.
DenseQpResult solveDenseQp(const DenseQp& qp, int max_iterations = 60, double tol = 1e-10);

}  // namespace stride
