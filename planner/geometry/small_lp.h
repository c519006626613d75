#pragma once
// A dense linear-program solver for the tiny LPs of corridor construction (three variables, tens of
// constraints): maximize c.z subject to A z <= b, z free. It runs the two-phase tableau simplex with Bland's rule
// on the dual, min b.lambda s.t. A^T lambda = c, lambda >= 0, whose basis is only 3 x 3, and recovers z from the
// optimal basis (A_B z = b_B). Bland's rule makes it terminate on degenerate problems.
#include <Eigen/Core>

namespace stride {

enum class LpStatus { Optimal, Infeasible, Unbounded, IterationLimit };

struct LpResult {
  LpStatus status = LpStatus::IterationLimit;
  Eigen::Vector3d z = Eigen::Vector3d::Zero();
  double value = 0;  ///< c.z at the optimum
  int iterations = 0;
};

/// maximize c.z s.t. A z <= b (A: m x 3). `max_iterations` bounds the pivots of both phases together.
LpResult solveLp3(const Eigen::Vector3d& c, const Eigen::Matrix<double, Eigen::Dynamic, 3>& A,
                  const Eigen::VectorXd& b, int max_iterations = 500);

}  // namespace stride
