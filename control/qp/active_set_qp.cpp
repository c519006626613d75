#include "control/qp/active_set_qp.h"

#include <cmath>
#include <limits>

namespace stride::control::qp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Rotates the pair (a, b) to (h, 0): [c s; -s c] [a; b] = [h; 0].
inline void givens(double a, double b, double& c, double& s, double& h) {
  h = std::hypot(a, b);
  if (h == 0) {
    c = 1, s = 0;
    return;
  }
  c = a / h, s = b / h;
}

// Columns (i, j) of M <- (c M_i + s M_j, -s M_i + c M_j).
inline void rotateColumns(Eigen::MatrixXd& M, Eigen::Index i, Eigen::Index j, double c, double s) {
  double* a = M.col(i).data();
  double* b = M.col(j).data();
  const Eigen::Index n = M.rows();
  for (Eigen::Index k = 0; k < n; ++k) {
    const double ak = a[k], bk = b[k];
    a[k] = c * ak + s * bk;
    b[k] = -s * ak + c * bk;
  }
}

// x <- Q x (transpose = false) or Q^T x, Q = H_0 ... H_{r-1} the first r Householder reflectors of a QR,
// H_k = I - tau_k v_k v_k^T, v_k = (0, 1, essential part below the diagonal of column k). Written out because
// Eigen's HouseholderSequence allocates a temporary per reflector when applied to a vector.
void applyReflectors(const Eigen::MatrixXd& qr, const Eigen::VectorXd& tau, int r, Eigen::VectorXd& x,
                     bool transpose) {
  const Eigen::Index n = qr.rows();
  for (int i = 0; i < r; ++i) {
    const int k = transpose ? i : r - 1 - i;
    const auto ess = qr.col(k).tail(n - k - 1);
    const double w = tau(k) * (x(k) + ess.dot(x.tail(n - k - 1)));
    x(k) -= w;
    x.tail(n - k - 1) -= w * ess;
  }
}

}  // namespace

void ActiveSetQpSolver::computeD(int i) { d_.noalias() = J_.transpose() * Nt_.row(i).transpose(); }

// Goldfarb & Idnani (1983), section 4 "adding a constraint": rotate d = J^T n from the bottom up so that only its
// first q+1 entries are nonzero; the same rotations keep J^T N_active = [R; 0].
bool ActiveSetQpSolver::addToActive(int i) {
  const int q = q_;
  const double dn = d_.norm();
  if (!(d_.tail(nr_ - q).norm() > options_.dependency_tolerance * dn)) return false;
  for (int j = nr_ - 1; j > q; --j) {
    double c, s, h;
    givens(d_(j - 1), d_(j), c, s, h);
    d_(j - 1) = h, d_(j) = 0;
    if (s != 0 || c != 1) rotateColumns(J_, j - 1, j, c, s);
  }
  R_.col(q).head(q + 1) = d_.head(q + 1);
  active_[q] = i;
  is_active_[i] = 1;
  ++q_;
  return true;
}

// Goldfarb & Idnani (1983), "dropping a constraint": delete column k of R and restore its triangular form by
// rotations of rows (j, j+1), applied as column rotations to J.
void ActiveSetQpSolver::dropFromActive(int k) {
  const int q = q_;
  is_active_[active_[k]] = 0;
  for (int j = k; j < q - 1; ++j) {
    R_.col(j).head(j + 2) = R_.col(j + 1).head(j + 2);
    active_[j] = active_[j + 1];
    u_(j) = u_(j + 1);
  }
  for (int j = k; j < q - 1; ++j) {
    double c, s, h;
    givens(R_(j, j), R_(j + 1, j), c, s, h);
    R_(j, j) = h, R_(j + 1, j) = 0;
    if (s == 0 && c == 1) continue;
    for (int col = j + 1; col < q - 1; ++col) {
      const double a = R_(j, col), b = R_(j + 1, col);
      R_(j, col) = c * a + s * b;
      R_(j + 1, col) = -s * a + c * b;
    }
    rotateColumns(J_, j, j + 1, c, s);
  }
  --q_;
}

// The minimizer on {n_i^T y = beta_i, i active}: y = y0 + J1 w with R^T w = beta_A - N_A^T y0, and its
// multipliers u = R^-1 w.
void ActiveSetQpSolver::subspaceMinimizer() {
  const int q = q_;
  for (int k = 0; k < q; ++k) w_(k) = beta_(active_[k]) - Nt_.row(active_[k]).dot(y0_);
  auto Rq = R_.topLeftCorner(q, q).triangularView<Eigen::Upper>();
  Rq.transpose().solveInPlace(w_.head(q));
  y_ = y0_;
  y_.noalias() += J_.leftCols(q) * w_.head(q);
  u_.head(q) = w_.head(q);
  Rq.solveInPlace(u_.head(q));
}

bool ActiveSetQpSolver::eliminateEqualities(const DenseQpProblem& p, QpSolution& out) {
  const int n = p.variables(), me = p.equalities();
  xp_.setZero(n);
  if (me == 0) {
    rank_ = 0;
    Z_.setIdentity(n, n);
    return true;
  }
  At_ = p.A_eq.transpose();
  qr_.setThreshold(options_.dependency_tolerance);
  qr_.compute(At_);
  rank_ = static_cast<int>(qr_.rank());
  const auto& perm = qr_.colsPermutation().indices();
  const auto& QR = qr_.matrixQR();
  auto Q = qr_.householderQ();
  Q.setLength(rank_);
  // Particular solution x_p = Q [R11^-T (P^T b)_1..r; 0].
  tmp_n_.setZero(n);
  for (int k = 0; k < rank_; ++k) tmp_n_(k) = p.b_eq(perm(k));
  QR.topLeftCorner(rank_, rank_).triangularView<Eigen::Upper>().transpose().solveInPlace(tmp_n_.head(rank_));
  xp_ = tmp_n_;
  applyReflectors(QR, qr_.hCoeffs(), rank_, xp_, false);
  // Every row, redundant ones included, must hold at x_p.
  tmp_me_.noalias() = p.A_eq * xp_;
  tmp_me_ -= p.b_eq;
  const double scale = std::max(1.0, xp_.lpNorm<Eigen::Infinity>());
  double worst = 0;
  int worst_row = -1;
  for (int i = 0; i < me; ++i) {
    const double an = p.A_eq.row(i).norm();
    const double viol = std::abs(tmp_me_(i)) / (an > 0 ? an * scale : 1.0);
    if (viol > options_.primal_tolerance && viol > worst) worst = viol, worst_row = i;
  }
  if (worst_row >= 0) {
    out.inconsistent_equality = worst_row;
    return false;
  }
  // Null-space basis: the last n - r columns of Q.
  Z_.setZero(n, n - rank_);
  if (rank_ == n) return true;  // the equalities fix x: no null space (Eigen's reflector update is UB on 0 columns)
  Z_.bottomRows(n - rank_).setIdentity();
  Q.applyThisOnTheLeft(Z_, work_);
  return true;
}

void ActiveSetQpSolver::finish(const DenseQpProblem& p, QpSolution& out, QpStatus status) {
  const int n = p.variables(), me = p.equalities(), mi = p.inequalities();
  out.status = status;
  out.x = xp_;
  if (nr_ > 0 && y_.size() == nr_) out.x.noalias() += Z_ * y_;
  tmp_n_.noalias() = p.H * out.x;
  out.objective = 0.5 * out.x.dot(tmp_n_) + p.g.dot(out.x);
  out.lambda_in.setZero(mi);
  out.active_set.clear();
  for (int k = 0; k < q_; ++k) {
    out.lambda_in(active_[k]) = u_(k);
    out.active_set.push_back(active_[k]);
  }
  out.lambda_eq.setZero(me);
  out.equality_rank = rank_;
  if (me == 0 || rank_ == 0) {
    if (out.status == QpStatus::Optimal && !out.x.allFinite()) out.status = QpStatus::NonConvex;  // as below
    verifyFeasible(p, out);
    return;
  }
  // A_eq^T lambda_eq = -(H x + g + A_in^T lambda_in), solved on the independent rows: R11 lambda = (Q^T v)_1..r.
  tmp_n_ += p.g;
  if (mi > 0) tmp_n_.noalias() += p.A_in.transpose() * out.lambda_in;
  tmp_n_ = -tmp_n_;
  applyReflectors(qr_.matrixQR(), qr_.hCoeffs(), rank_, tmp_n_, true);
  qr_.matrixQR().topLeftCorner(rank_, rank_).triangularView<Eigen::Upper>().solveInPlace(tmp_n_.head(rank_));
  const auto& perm = qr_.colsPermutation().indices();
  for (int k = 0; k < rank_; ++k) out.lambda_eq(perm(k)) = tmp_n_(k);
  (void)n;
  // A Hessian that passed the Cholesky test but is numerically zero (found by fuzz_qp: entries ~1e-120 and
  // subnormal) overflows the solution: that is a non-convex problem for this solver, never an "optimal" one.
  if (out.status == QpStatus::Optimal && (!out.x.allFinite() || !out.lambda_eq.allFinite()))
    out.status = QpStatus::NonConvex;
  verifyFeasible(p, out);
}

void ActiveSetQpSolver::verifyFeasible(const DenseQpProblem& p, QpSolution& out) const {
  if (out.status != QpStatus::Optimal || p.variables() == 0) return;
  const double scale = std::max(1.0, out.x.lpNorm<Eigen::Infinity>());
  for (int i = 0; i < p.inequalities(); ++i) {
    const double an = p.A_in.row(i).norm();
    if ((p.A_in.row(i).dot(out.x) - p.b_in(i)) / (std::max(an, 1e-300) * scale) > 1e-6) {
      out.status = QpStatus::NumericalFailure;
      return;
    }
  }
  for (int i = 0; i < p.equalities(); ++i) {
    const double an = p.A_eq.row(i).norm();
    if (std::abs(p.A_eq.row(i).dot(out.x) - p.b_eq(i)) / (std::max(an, 1e-300) * scale) > 1e-6) {
      out.status = QpStatus::NumericalFailure;
      return;
    }
  }
  // Stationarity: H x + g + A_eq^T lambda_eq + A_in^T lambda_in = 0, relative to the size of its terms.
  Eigen::VectorXd r = p.H * out.x + p.g;
  double size = p.H.cwiseAbs().maxCoeff() * scale + p.g.lpNorm<Eigen::Infinity>();
  if (p.equalities() > 0) {
    r.noalias() += p.A_eq.transpose() * out.lambda_eq;
    size += p.A_eq.cwiseAbs().maxCoeff() * out.lambda_eq.lpNorm<Eigen::Infinity>();
  }
  if (p.inequalities() > 0) {
    r.noalias() += p.A_in.transpose() * out.lambda_in;
    size += p.A_in.cwiseAbs().maxCoeff() * out.lambda_in.lpNorm<Eigen::Infinity>();
  }
  if (!(r.lpNorm<Eigen::Infinity>() <= 1e-6 * (1 + size))) {
    out.status = QpStatus::NumericalFailure;
    return;
  }
  // Dual feasibility: no negative inequality multiplier (beyond round-off of their own size).
  if (p.inequalities() > 0 &&
      out.lambda_in.minCoeff() < -1e-9 * (1 + out.lambda_in.lpNorm<Eigen::Infinity>())) {
    out.status = QpStatus::NumericalFailure;
    return;
  }
  // Complementarity: an active inequality with a positive multiplier must be tight.
  for (int i : out.active_set) {
    const double an = p.A_in.row(i).norm();
    if (out.lambda_in(i) > 0 &&
        std::abs(p.A_in.row(i).dot(out.x) - p.b_in(i)) / (std::max(an, 1e-300) * scale) > 1e-6) {
      out.status = QpStatus::NumericalFailure;
      return;
    }
  }
}

void ActiveSetQpSolver::solve(const DenseQpProblem& p, QpSolution& out, const std::vector<int>& hint) {
  out.iterations = out.hint_added = out.hint_dropped = 0;
  out.infeasible_constraint = out.inconsistent_equality = -1;
  out.equality_rank = 0;
  q_ = 0, nr_ = 0, rank_ = 0;
  y_.resize(0);
  const int n = p.variables(), me = p.equalities(), mi = p.inequalities();
  // A non-symmetric H is invalid input (found by fuzz_qp: the reduced Cholesky and the KKT multipliers then
  // disagree and an "optimal" answer was not stationary).
  const bool symmetric =
      !p.consistentSizes() || !p.H.allFinite() || p.H.size() == 0 ||
      (p.H - p.H.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * std::max(1.0, p.H.cwiseAbs().maxCoeff());
  if (!p.consistentSizes() || !p.H.allFinite() || !symmetric || !p.g.allFinite() || !p.A_eq.allFinite() ||
      !p.b_eq.allFinite() || !p.A_in.allFinite() || !p.b_in.allFinite()) {
    xp_.setZero(std::max(n, 0));
    out.status = QpStatus::InvalidInput;
    out.x = xp_;
    out.objective = 0;
    out.lambda_eq.setZero(me);
    out.lambda_in.setZero(mi);
    out.active_set.clear();
    return;
  }
  active_.resize(std::max(n, 1));
  is_active_.assign(mi, 0);

  // 1. Equalities: x = x_p + Z y.
  if (!eliminateEqualities(p, out)) {
    finish(p, out, QpStatus::InconsistentEqualities);
    return;
  }
  nr_ = n - rank_;
  const int nr = nr_;
  if (nr == 0) {
    // The equalities fix x = x_p (found by fuzz_qp: Eigen's zero-column blocks below are undefined behaviour). It is
    // optimal if every inequality holds there, with lambda_in = 0 and lambda_eq absorbing the gradient.
    int worst_row = -1;
    double worst = options_.primal_tolerance;
    for (int i = 0; i < mi; ++i) {
      const double an = p.A_in.row(i).norm();
      const double v = (p.A_in.row(i).dot(xp_) - p.b_in(i)) / (an > 0 ? an : 1.0);
      if (v > worst) worst = v, worst_row = i;
    }
    out.infeasible_constraint = worst_row;
    finish(p, out, worst_row >= 0 ? QpStatus::Infeasible : QpStatus::Optimal);
    return;
  }

  // 2. The reduced problem, in Goldfarb-Idnani form n_i^T y >= beta_i.
  HZ_.noalias() = p.H * Z_;
  Hr_.noalias() = Z_.transpose() * HZ_;
  gr_.noalias() = HZ_.transpose() * xp_;
  gr_.noalias() += Z_.transpose() * p.g;
  Nt_.noalias() = -p.A_in * Z_;
  beta_.noalias() = p.A_in * xp_;
  beta_ -= p.b_in;
  nnorm_ = p.A_in.rowwise().norm();
  for (int i = 0; i < mi; ++i) {
    if (!(nnorm_(i) > 0)) nnorm_(i) = 1;
    // A row constant on the equality manifold (its normal in the row space of A_eq) has a reduced normal of
    // roundoff size; make it exactly zero so that it is either satisfied or reported infeasible.
    if (Nt_.row(i).norm() <= options_.dependency_tolerance * nnorm_(i)) Nt_.row(i).setZero();
  }

  llt_.compute(Hr_);
  bool pd = llt_.info() == Eigen::Success;
  if (pd && nr > 0) {
    const auto L = llt_.matrixLLT().diagonal();
    pd = L.minCoeff() > 1e-8 * L.maxCoeff();  // condition number of the reduced Hessian below ~1e16
  }
  if (!pd) {
    finish(p, out, QpStatus::NonConvex);
    return;
  }
  // J = L^-T (no constraint active), y0 = unconstrained minimizer.
  J_.setIdentity(nr, nr);
  llt_.matrixU().solveInPlace(J_);
  R_.setZero(nr, nr);
  y0_ = -gr_;
  llt_.solveInPlace(y0_);
  y_ = y0_;
  d_.resize(nr), z_.resize(nr), r_.resize(nr), u_.setZero(nr + 1), w_.resize(nr), s_.resize(mi);

  // 3. Warm start: the hinted constraints that are independent, then drop negative multipliers.
  for (int i : hint) {
    if (i < 0 || i >= mi || is_active_[i] || q_ >= nr) continue;
    computeD(i);
    if (addToActive(i)) ++out.hint_added;
  }
  if (q_ > 0) {
    subspaceMinimizer();
    for (;;) {
      int k = -1;
      double most = 0;
      for (int j = 0; j < q_; ++j)
        if (u_(j) < most) most = u_(j), k = j;
      if (k < 0) break;
      dropFromActive(k);
      ++out.hint_dropped;
      subspaceMinimizer();
    }
  }

  // 4. The dual method.
  const double tol = options_.primal_tolerance;
  for (;;) {
    s_.noalias() = Nt_ * y_;
    s_ -= beta_;
    int p_idx = -1;
    double worst = -tol;
    for (int i = 0; i < mi; ++i) {
      if (is_active_[i]) continue;
      const double v = s_(i) / nnorm_(i);
      if (v < worst) worst = v, p_idx = i;
    }
    if (p_idx < 0) {
      finish(p, out, QpStatus::Optimal);
      return;
    }
    double u_p = 0;
    for (;;) {
      if (out.iterations >= options_.max_iterations) {
        finish(p, out, QpStatus::MaxIterations);
        return;
      }
      const int q = q_;
      computeD(p_idx);
      // Primal direction z = J2 d2, dual direction r = R^-1 d1.
      const auto d2 = d_.tail(nr - q);
      const double d2sq = d2.squaredNorm();
      const bool dependent = !(std::sqrt(d2sq) > options_.dependency_tolerance * d_.norm());
      r_.head(q) = d_.head(q);
      R_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(r_.head(q));
      // Partial step t1: the largest dual step keeping the active multipliers >= 0.
      double t1 = kInf;
      int k_block = -1;
      for (int j = 0; j < q; ++j)
        if (r_(j) > 0) {
          const double t = u_(j) / r_(j);
          if (t < t1) t1 = t, k_block = j;
        }
      const double s_p = Nt_.row(p_idx).dot(y_) - beta_(p_idx);
      const double t2 = dependent ? kInf : std::max(0.0, -s_p) / d2sq;
      if (t1 == kInf && t2 == kInf) {
        out.infeasible_constraint = p_idx;
        finish(p, out, QpStatus::Infeasible);
        return;
      }
      ++out.iterations;
      const double t = std::min(t1, t2);
      u_.head(q) -= t * r_.head(q);
      u_p += t;
      if (t2 < kInf) {
        z_.noalias() = J_.rightCols(nr - q) * d2;
        y_ += t * z_;
      }
      if (t2 <= t1) {
        addToActive(p_idx);
        u_(q) = u_p;
        break;
      }
      u_(k_block) = 0;
      dropFromActive(k_block);
    }
  }
}

}  // namespace stride::control::qp
