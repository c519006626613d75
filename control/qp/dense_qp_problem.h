#pragma once
// The dense convex quadratic program solved by the OSC-QP of the Digit controller:
//
//   min_x  1/2 x^T H x + g^T x
//   s.t.   A_eq x  = b_eq      (me rows; may be rank-deficient: redundant rows are detected and ignored,
//                               inconsistent ones reported)
//          A_in x <= b_in      (mi rows; one-sided: write a two-sided row lo <= c^T x <= hi as two rows)
//
// x has n entries. H must be symmetric (to 1e-12 relative; otherwise the solve reports InvalidInput) and positive
// definite on the null space of A_eq (the OSC adds a small Tikhonov term, so in practice H is positive definite). Any
// of me, mi may be 0 (empty matrices with n columns).
#include <Eigen/Core>

namespace stride::control::qp {

struct DenseQpProblem {
  Eigen::MatrixXd H;     ///< n x n Hessian, symmetric positive definite (on the equality null space)
  Eigen::VectorXd g;     ///< n linear term
  Eigen::MatrixXd A_eq;  ///< me x n equality rows
  Eigen::VectorXd b_eq;  ///< me right-hand sides
  Eigen::MatrixXd A_in;  ///< mi x n inequality rows, A_in x <= b_in
  Eigen::VectorXd b_in;  ///< mi right-hand sides

  int variables() const { return static_cast<int>(g.size()); }
  int equalities() const { return static_cast<int>(b_eq.size()); }
  int inequalities() const { return static_cast<int>(b_in.size()); }

  /// 1/2 x^T H x + g^T x.
  double objective(const Eigen::VectorXd& x) const { return 0.5 * x.dot(H * x) + g.dot(x); }

  /// True if every matrix and vector has the size implied by n = g.size(), me = b_eq.size(), mi = b_in.size().
  bool consistentSizes() const {
    const Eigen::Index n = g.size();
    return H.rows() == n && H.cols() == n && A_eq.rows() == b_eq.size() && (A_eq.cols() == n || b_eq.size() == 0) &&
           A_in.rows() == b_in.size() && (A_in.cols() == n || b_in.size() == 0);
  }
};

}  // namespace stride::control::qp
