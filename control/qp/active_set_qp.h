#pragma once
// A dense dual active-set solver for strictly convex QPs (dense_qp_problem.h), sized for the Digit OSC-QP
// (54-66 variables, 28-34 equality rows, 64-88 inequality rows in its reduced form; 120 variables and 88 equality
// rows in the full form), solved at 400 Hz with a warm start.
//
// Method (docs/qp.md):
//  1. Equalities by elimination: a column-pivoted Householder QR of A_eq^T gives the numerical rank (redundant rows
//     are dropped, inconsistent ones reported), a particular solution x_p and an orthonormal null-space basis Z,
//     so x = x_p + Z y.
//  2. The reduced problem  min 1/2 y^T (Z^T H Z) y + (Z^T (H x_p + g))^T y  s.t.  (A_in Z) y <= b_in - A_in x_p
//     is solved by the dual method of D. Goldfarb and A. Idnani, "A numerically stable dual method for solving
//     strictly convex quadratic programs", Mathematical Programming 27 (1983) 1-33: start at the unconstrained
//     minimum, repeatedly add the most violated inequality, taking partial (dual) steps that drop active
//     constraints whose multiplier would turn negative. The factorization J = L^-T Q, R of the active set is
//     updated by Givens rotations.
//  3. Warm start: the hinted inequalities (e.g. the previous solve's active set) are taken in first, as long as
//     they are linearly independent; those that come out with a negative multiplier are dropped again (most
//     negative first) until the start is dual feasible, then step 2 continues from there.
//
// Thread-compatible: one solver object per thread. The solver keeps its workspace between solves, so after the
// first solve of a given size a solve allocates only inside Eigen's blocked Householder routines.
#include <Eigen/Core>
#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <vector>

#include "control/qp/dense_qp_problem.h"
#include "control/qp/qp_solution.h"

namespace stride::control::qp {

struct ActiveSetQpOptions {
  /// Cap on active-set changes (adds + drops) of the dual method per solve; then status MaxIterations.
  /// The dual method needs about (active constraints) + (drops) changes; 1000 is far above what an OSC-sized
  /// problem needs (~15-40 cold, a few warm).
  int max_iterations = 1000;
  /// An inequality counts as satisfied if (a_i^T x - b_i) / |a_i| <= primal_tolerance (a distance, in the units
  /// of x). Also the tolerance below which an equality residual (scaled the same way) counts as consistent.
  double primal_tolerance = 1e-9;
  /// A constraint normal counts as linearly dependent on the active ones if the part of it outside their span is
  /// below dependency_tolerance times its norm (measured in the metric of the reduced Hessian). The same relative
  /// threshold on |R_kk| / |R_00| sets the numerical rank of A_eq.
  double dependency_tolerance = 1e-10;
};

class ActiveSetQpSolver {
 public:
  explicit ActiveSetQpSolver(ActiveSetQpOptions options = {}) : options_(options) {}

  /// Solves `problem` into `out` (whose vectors are reused: no allocation when the sizes repeat). `hint`: indices
  /// into A_in believed to be active (the previous solution's active_set); out-of-range or duplicate entries are
  /// ignored. Goldfarb & Idnani (1983), with the equality elimination and warm start described above.
  void solve(const DenseQpProblem& problem, QpSolution& out, const std::vector<int>& hint = {});

  /// Convenience form returning the solution by value.
  QpSolution solve(const DenseQpProblem& problem, const std::vector<int>& hint = {}) {
    QpSolution s;
    solve(problem, s, hint);
    return s;
  }

  const ActiveSetQpOptions& options() const { return options_; }
  ActiveSetQpOptions& options() { return options_; }

 private:
  bool eliminateEqualities(const DenseQpProblem& p, QpSolution& out);
  bool addToActive(int i);  // Givens update with d_ = J^T n_i already computed; false if dependent
  void dropFromActive(int k);
  void computeD(int i);     // d_ = J^T n_i
  void subspaceMinimizer();  // y_, u_ from the factorization (warm start)
  void finish(const DenseQpProblem& p, QpSolution& out, QpStatus status);
  void verifyFeasible(const DenseQpProblem& p, QpSolution& out) const;  // Optimal -> NumericalFailure if violated

  ActiveSetQpOptions options_;
  // Equality elimination.
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr_;
  Eigen::MatrixXd At_;                 // A_eq^T (n x me)
  Eigen::MatrixXd Z_;                  // n x nr null-space basis
  Eigen::MatrixXd HZ_;                 // H Z
  Eigen::VectorXd xp_, tmp_n_, tmp_me_, work_;
  // Reduced problem (internal form n_i^T y >= beta_i, n_i = -(A_in Z)_i, beta_i = -(b_in - A_in x_p)_i).
  Eigen::MatrixXd Hr_, Nt_;            // Hr: nr x nr;  Nt_: mi x nr, rows are the normals n_i^T
  Eigen::VectorXd gr_, beta_, nnorm_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  // Dual method state.
  Eigen::MatrixXd J_, R_;              // nr x nr
  Eigen::VectorXd y_, y0_, d_, z_, r_, u_, s_, w_;
  std::vector<int> active_;            // active inequality indices, in factorization order
  std::vector<char> is_active_;
  int q_ = 0, nr_ = 0, rank_ = 0;
};

}  // namespace stride::control::qp
