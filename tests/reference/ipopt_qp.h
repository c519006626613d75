#pragma once
// An independent, slow reference for the dense QP solver (control/qp/active_set_qp.h), solved with Ipopt (a
// general-purpose primal-dual interior-point NLP solver, MUMPS linear algebra) through its TNLP interface:
//
//   min 1/2 x^T H x + g^T x   s.t.  A_eq x = b_eq,  A_in x <= b_in
//
// with dense constant Jacobian and Hessian. Ipopt copes with redundant equality rows by regularizing its KKT
// matrix. Test-only code; not thread-safe (one Ipopt application is reused).
#include <Eigen/Core>
#include <optional>

#include "control/qp/dense_qp_problem.h"

namespace stride::reference {

struct IpoptQp {
  Eigen::VectorXd x;
  Eigen::VectorXd
      lambda_eq;  ///< H x + g + A_eq^T lambda_eq + A_in^T lambda_in = 0 (the stride::control::qp convention)
  Eigen::VectorXd lambda_in;  ///< >= 0
  double objective = 0;
  int status = 0;             ///< Ipopt's ApplicationReturnStatus (0 = Solve_Succeeded, 1 = acceptable level)
  int iterations = 0;
};

/// The QP by Ipopt; nullopt if Ipopt does not converge (status other than Solve_Succeeded / acceptable level).
std::optional<IpoptQp> ipoptQp(const control::qp::DenseQpProblem& p, double tol = 1e-11);

}  // namespace stride::reference
