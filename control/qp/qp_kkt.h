#pragma once
// The Karush-Kuhn-Tucker residuals of a candidate solution of a DenseQpProblem, for tests and benchmarks:
//   stationarity       |H x + g + A_eq^T lambda_eq + A_in^T lambda_in|_inf
//   equality           |A_eq x - b_eq|_inf
//   inequality         max(0, max_i (A_in x - b_in)_i)
//   dual               max(0, -min_i lambda_in_i)           (sign of the inequality multipliers)
//   complementarity    max_i |lambda_in_i (A_in x - b_in)_i|
#include <algorithm>

#include "control/qp/dense_qp_problem.h"
#include "control/qp/qp_solution.h"

namespace stride::control::qp {

struct KktResiduals {
  double stationarity = 0, equality = 0, inequality = 0, dual = 0, complementarity = 0;
  double max() const { return std::max({stationarity, equality, inequality, dual, complementarity}); }
};

KktResiduals kktResiduals(const DenseQpProblem& p, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda_eq,
                          const Eigen::VectorXd& lambda_in);

inline KktResiduals kktResiduals(const DenseQpProblem& p, const QpSolution& s) {
  return kktResiduals(p, s.x, s.lambda_eq, s.lambda_in);
}

}  // namespace stride::control::qp
