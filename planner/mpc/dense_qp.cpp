#include "planner/mpc/dense_qp.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace stride {
namespace {

/// The looser acceptance of a solve that stalls in round-off: tol x 100.
constexpr double kLooseFactor = 100;

double maxStep(const Eigen::VectorXd& v, const Eigen::VectorXd& dv) {
  double a = 1.0;
  for (int i = 0; i < v.size(); ++i)
    if (dv(i) < 0) a = std::min(a, -v(i) / dv(i));
  return a;
}

/// The largest s_i lambda_i. Not the mean s^T lambda / m: the mean lets one row keep a multiplier far from its
/// constraint (a wrong active set) while the other rows' products are tiny; the SQP then stops at a point that is
/// not a KKT point of the NLP (found by the independent local-minimum check of tests/test_mpc.cpp).
double maxComplementarity(const Eigen::VectorXd& s, const Eigen::VectorXd& lam) {
  return s.size() ? s.cwiseProduct(lam).maxCoeff() : 0.0;
}

}  // namespace

DenseQpResult solveDenseQp(const DenseQp& qp_in, int max_iterations, double tol) {
  const int n = static_cast<int>(qp_in.g.size()), m = static_cast<int>(qp_in.b.size());
  DenseQpResult res;
  // Scale the objective so that the multipliers are O(1), which the unit starting point assumes.
  const double obj_scale = std::max({1.0, qp_in.g.lpNorm<Eigen::Infinity>(), qp_in.H.lpNorm<Eigen::Infinity>()});
  DenseQp qp{qp_in.H / obj_scale, qp_in.g / obj_scale, qp_in.A, qp_in.b};
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd s = (qp.b - qp.A * x).cwiseMax(1.0);
  Eigen::VectorXd lam = Eigen::VectorXd::Ones(m);
  const double scale_d = 1 + qp.g.lpNorm<Eigen::Infinity>(), scale_p = 1 + qp.b.lpNorm<Eigen::Infinity>();
  Eigen::LLT<Eigen::MatrixXd> llt;
  for (int it = 0; it < max_iterations; ++it) {
    res.iterations = it;
    Eigen::VectorXd rd = qp.H * x + qp.g + qp.A.transpose() * lam;
    Eigen::VectorXd rp = qp.A * x + s - qp.b;
    double mu = m ? s.dot(lam) / m : 0.0;
    if (rd.lpNorm<Eigen::Infinity>() <= tol * scale_d && rp.lpNorm<Eigen::Infinity>() <= tol * scale_p &&
        maxComplementarity(s, lam) <= tol) {
      res.converged = true;
      break;
    }
    Eigen::VectorXd D = lam.cwiseQuotient(s);
    Eigen::MatrixXd M = qp.H + qp.A.transpose() * D.asDiagonal() * qp.A;
    llt.compute(M);
    if (llt.info() != Eigen::Success) {  // complementarity near round-off: regularize once, else stop here
      llt.compute(M + 1e-12 * M.diagonal().cwiseAbs().maxCoeff() * Eigen::MatrixXd::Identity(n, n));
      if (llt.info() != Eigen::Success) break;
    }
    auto direction = [&](const Eigen::VectorXd& rc, Eigen::VectorXd& dx, Eigen::VectorXd& ds, Eigen::VectorXd& dl) {
      Eigen::VectorXd rhs = -rd - qp.A.transpose() * (lam.cwiseProduct(rp) - rc).cwiseQuotient(s);
      dx = llt.solve(rhs);
      ds = -rp - qp.A * dx;
      dl = (-rc - lam.cwiseProduct(ds)).cwiseQuotient(s);
    };
    Eigen::VectorXd dx, ds, dl;
    Eigen::VectorXd rc = s.cwiseProduct(lam);
    direction(rc, dx, ds, dl);  // predictor (affine scaling)
    double a_aff = std::min(maxStep(s, ds), maxStep(lam, dl));
    double mu_aff = (s + a_aff * ds).dot(lam + a_aff * dl) / m;
    double sigma = std::pow(mu_aff / mu, 3);
    // Keep centring while the dual residual lags far behind complementarity, lest pairs (s_i, lambda_i) collapse to
    // zero together before the multipliers are right.
    if (rd.lpNorm<Eigen::Infinity>() > 1e3 * mu) sigma = std::max(sigma, 0.1);
    rc += ds.cwiseProduct(dl) - Eigen::VectorXd::Constant(m, sigma * mu);
    direction(rc, dx, ds, dl);  // corrector
    double a = std::min(1.0, 0.995 * std::min(maxStep(s, ds), maxStep(lam, dl)));
    x += a * dx;
    s += a * ds;
    lam += a * dl;
    s = s.cwiseMax(1e-300);
    lam = lam.cwiseMax(1e-300);
  }
  if (!res.converged) {  // stopped by round-off or the bound: accept a point converged to a looser tolerance
    Eigen::VectorXd rd = qp.H * x + qp.g + qp.A.transpose() * lam;
    Eigen::VectorXd rp = qp.A * x + s - qp.b;
    res.converged = rd.lpNorm<Eigen::Infinity>() <= kLooseFactor * tol * scale_d &&
                    rp.lpNorm<Eigen::Infinity>() <= kLooseFactor * tol * scale_p &&
                    maxComplementarity(s, lam) <= kLooseFactor * tol;
  }
  res.x = x;
  res.lambda = lam * obj_scale;
  return res;
}

}  // namespace stride
