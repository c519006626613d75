#pragma once
// What a solve of a DenseQpProblem (dense_qp_problem.h) returns. Every solve ends with one of the statuses below;
// the solver never throws and never loops forever (iteration cap).
#include <Eigen/Core>
#include <vector>

namespace stride::control::qp {

enum class QpStatus {
  Optimal,                 ///< x, the multipliers and the active set are the (KKT) solution
  Infeasible,              ///< the inequalities (with the equalities) admit no point; see infeasible_constraint
  InconsistentEqualities,  ///< A_eq x = b_eq has no solution; see inconsistent_equality
  MaxIterations,           ///< the iteration cap was hit; x is the last iterate (dual feasible, maybe not primal)
  NonConvex,               ///< H is not (numerically) positive definite on the null space of A_eq
  InvalidInput,            ///< sizes do not match, a non-finite entry, or H not symmetric
  /// The dual method stopped at a point that violates a constraint, leaves an active one slack, has a negative
  /// multiplier or is not stationary, by more than 1e-6 (relative): the data is too badly scaled for double precision
  /// (found by fuzz_qp: H ~ 1e-277 against g ~ 1e5). x is that point.
  NumericalFailure,
};

inline const char* toString(QpStatus s) {
  switch (s) {
    case QpStatus::Optimal: return "optimal";
    case QpStatus::Infeasible: return "infeasible";
    case QpStatus::InconsistentEqualities: return "inconsistent-equalities";
    case QpStatus::MaxIterations: return "max-iterations";
    case QpStatus::NonConvex: return "non-convex";
    case QpStatus::InvalidInput: return "invalid-input";
    case QpStatus::NumericalFailure: return "numerical-failure";
  }
  return "unknown";
}

struct QpSolution {
  QpStatus status = QpStatus::InvalidInput;
  Eigen::VectorXd x;          ///< n; the solution when Optimal
  double objective = 0;       ///< 1/2 x^T H x + g^T x at x
  /// Multipliers with  H x + g + A_eq^T lambda_eq + A_in^T lambda_in = 0,  lambda_in >= 0, lambda_in_i = 0 for
  /// inactive rows. Redundant equality rows get 0 (the multipliers of the others absorb theirs).
  Eigen::VectorXd lambda_eq;  ///< me
  Eigen::VectorXd lambda_in;  ///< mi
  std::vector<int> active_set;  ///< indices into A_in of the active inequalities (pass back as the next hint)
  int iterations = 0;          ///< active-set changes of the dual method (adds + drops), hint additions excluded
  int hint_added = 0;          ///< hinted inequalities taken into the starting active set
  int hint_dropped = 0;        ///< of those, dropped again because their multiplier came out negative
  int equality_rank = 0;       ///< numerical rank of A_eq; me - equality_rank rows were found redundant
  int infeasible_constraint = -1;  ///< Infeasible: the inequality row that could not be satisfied
  int inconsistent_equality = -1;  ///< InconsistentEqualities: the equality row with the largest residual
};

}  // namespace stride::control::qp
