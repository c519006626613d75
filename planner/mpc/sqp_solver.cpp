// The fast solver: SQP with an exact Lagrangian Hessian (made positive definite by eigenvalue reflection when
// needed), one dense interior-point QP per iteration (dense_qp.h), an elastic variable that keeps every QP
// feasible (an l-infinity penalty, Fletcher's Sl1QP idea with the l-inf norm) and a backtracking line search on the
// merit f + rho * max(0, max_i c_i). Warm starts come from the caller (the shifted previous plan); a failed warm
// start is retried once from the nominal inputs.
#include <Eigen/Eigenvalues>
#include <chrono>
#include <cmath>

#include "planner/mpc/dense_qp.h"
#include "planner/mpc/mpc_solver.h"

namespace stride {
namespace {

/// Trust box of each QP step: |d_i| <= 0.5 (m for the foot offsets, rad for the heading change whose bound is
/// 0.17 rad anyway); it only keeps early steps inside the region where the rotation in (5) is well modelled.
constexpr double kStepBox = 0.5;
/// Weight of the elastic variable's quadratic term (keeps the QP Hessian positive definite).
constexpr double kElasticCurvature = 1e-6;
/// Converged when the QP step is below this (relative): the QP's own accuracy is ~1e-10 relative, and a step of
/// 1e-8 changes the cost by |grad| 1e-8, ~1e-9 relative on these costs.
constexpr double kStepTolerance = 1e-8;
/// A stationary step whose elastic variable is above this means the linearized constraints are inconsistent.
constexpr double kInfeasibleElastic = 1e-8;
constexpr double kAcceptableStep = 1e-7;
constexpr double kAcceptableViolation = 1e-8;
/// KKT test of a point with the QP's multipliers: stationarity |grad f + J^T lambda| relative to max(1, |grad f|)
/// and complementarity max_i lambda_i (|c_i| - 1e-6)+ relative to max(1, |f|), the first-order cost of the gap between
/// a row the QP treats as active and the point: 1e-6, the agreement target with Ipopt (relative cost). The QP's own
/// complementarity tolerance is relative to its objective scale, so a tighter test here can fail forever at a
/// converged point (measured on Digit's MPC instances).
constexpr double kStationarityTolerance = 1e-6;
constexpr double kComplementarityTolerance = 1e-6;
constexpr double kActiveRow = 1e-6;

bool isKktPoint(double cost, const Eigen::VectorXd& c, const Eigen::MatrixXd& J, const Eigen::VectorXd& grad,
                const Eigen::VectorXd& lambda) {
  double stationarity = (grad + J.transpose() * lambda).lpNorm<Eigen::Infinity>();
  // Rows within kActiveRow of their bound count as active (c ~ 0 to the feasibility tolerance, where a large
  // multiplier times a round-off gap would otherwise fail the test).
  double complementarity = lambda.cwiseProduct((c.cwiseAbs().array() - kActiveRow).cwiseMax(0.0).matrix()).maxCoeff();
  return stationarity <= kStationarityTolerance * std::max(1.0, grad.lpNorm<Eigen::Infinity>()) &&
         complementarity <= kComplementarityTolerance * std::max(1.0, std::abs(cost));
}

Eigen::MatrixXd positiveDefinite(const Eigen::MatrixXd& H) {
  Eigen::LLT<Eigen::MatrixXd> llt(H);
  if (llt.info() == Eigen::Success) return H;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(H);
  Eigen::VectorXd ev = es.eigenvalues().cwiseAbs().cwiseMax(1e-3);
  return es.eigenvectors() * ev.asDiagonal() * es.eigenvectors().transpose();
}

}  // namespace

namespace {

SolveResult sqpFrom(const MpcProblem& p, const Eigen::VectorXd& u0, const SolveOptions& opt) {
  auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  };
  const int n = p.numVars(), m = p.numConstraints();
  SolveResult res;
  Eigen::VectorXd u = u0, lambda = Eigen::VectorXd::Zero(m), c;
  Eigen::MatrixXd J;
  double rho = 1e3;
  double last_step = 1e300;
  auto merit = [&](const Eigen::VectorXd& v) { return p.cost(v) + rho * p.maxViolation(v); };

  DenseQp qp;
  qp.A = Eigen::MatrixXd::Zero(m + 1 + 2 * n, n + 1);
  qp.b = Eigen::VectorXd::Zero(m + 1 + 2 * n);
  qp.H = Eigen::MatrixXd::Zero(n + 1, n + 1);
  qp.g = Eigen::VectorXd::Zero(n + 1);
  res.status = SolveStatus::IterationLimit;
  for (int it = 0; it < opt.max_iterations; ++it) {
    res.iterations = it + 1;
    if (opt.max_time_ms > 0 && elapsed() > opt.max_time_ms) {
      res.status = SolveStatus::TimeLimit;
      break;
    }
    p.constraints(u, &c, &J);
    Eigen::VectorXd grad = p.costGradient(u);
    double v0 = std::max(0.0, c.maxCoeff());
    // QP in (d, sigma), sigma = rho tau the scaled elastic variable, so that rho does not dominate the QP's scale:
    // min 1/2 d^T H d + grad^T d + sigma + eps sigma^2 / 2  s.t.  c + J d <= sigma / rho, sigma >= 0, |d| <= box
    qp.H.topLeftCorner(n, n) = positiveDefinite(p.costHessian() + p.constraintHessian(u, lambda));
    qp.H(n, n) = kElasticCurvature;
    qp.g.head(n) = grad;
    qp.g(n) = 1;
    qp.A.setZero();
    qp.A.topLeftCorner(m, n) = J;
    qp.A.block(0, n, m, 1).setConstant(-1 / rho);
    qp.b.head(m) = -c;
    qp.A(m, n) = -1;
    qp.b(m) = 0;
    qp.A.block(m + 1, 0, n, n).setIdentity();
    qp.A.block(m + 1 + n, 0, n, n) = -Eigen::MatrixXd::Identity(n, n);
    qp.b.tail(2 * n).setConstant(kStepBox);
    DenseQpResult sub = solveDenseQp(qp);
    if (!sub.converged) {
      res.status = SolveStatus::Failed;
      break;
    }
    Eigen::VectorXd d = sub.x.head(n);
    double tau = std::max(0.0, sub.x(n)) / rho;
    Eigen::VectorXd lambda_qp = sub.lambda.head(m);
    double dmax = d.lpNorm<Eigen::Infinity>();
    rho = std::max(rho, 2 * lambda_qp.lpNorm<1>() + 10);
    const double f0 = p.cost(u), phi0 = f0 + rho * v0;
    double dphi = grad.dot(d) - rho * (v0 - tau);
    double alpha = 1;
    const bool kkt = v0 <= opt.feasibility_tolerance && isKktPoint(f0, c, J, grad, lambda_qp);
    if (dphi >= 0 && dmax <= 1e-4 && kkt) {
      // The QP finds no descent left at round-off level and its multipliers make u a KKT point.
      res.status = SolveStatus::Optimal;
      break;
    }
    if (dmax > 1e-6) {  // far from the solution: globalize; close to it, take the full (locally quadratic) step
      while (alpha > 1e-10 && merit(u + alpha * d) > phi0 + 1e-4 * alpha * std::min(dphi, 0.0)) alpha *= 0.5;
      if (alpha <= 1e-10) {
        res.status = v0 > opt.feasibility_tolerance ? SolveStatus::Infeasible : SolveStatus::Failed;
        break;
      }
    }
    u += alpha * d;
    last_step = kkt ? alpha * dmax : 1e300;
    lambda += alpha * (lambda_qp - lambda);
    if (dmax <= kStepTolerance * (1 + u.lpNorm<Eigen::Infinity>())) {
      // Stationary for the QP model: a KKT point of the NLP if feasible and the multipliers pass the KKT test; a
      // stationary point of the violation if the elastic variable stays positive; else keep iterating.
      double v = p.maxViolation(u);
      if (v <= opt.feasibility_tolerance && kkt) {
        res.status = SolveStatus::Optimal;
        break;
      }
      if (tau > kInfeasibleElastic) {
        res.status = SolveStatus::Infeasible;
        break;
      }
    }
  }
  res.u = u;
  res.cost = p.cost(u);
  res.max_violation = p.maxViolation(u);
  // Like Ipopt's "solved to acceptable level": stopped (iteration bound, stalled line search) after a tiny last
  // step with a violation within the acceptable tolerance counts as solved (round-off keeps some instances cycling
  // at ~1e-9 violation).
  if (res.status != SolveStatus::Optimal && last_step <= kAcceptableStep && res.max_violation <= kAcceptableViolation)
    res.status = SolveStatus::Optimal;
  if (res.status == SolveStatus::Optimal && res.max_violation > kAcceptableViolation)
    res.status = SolveStatus::Infeasible;
  res.time_ms = elapsed();
  return res;
}

}  // namespace

SolveResult solveSqp(const MpcProblem& p, const Eigen::VectorXd& u0, const SolveOptions& opt) {
  SolveResult res = sqpFrom(p, u0, opt);
  if (res.ok() || res.status == SolveStatus::TimeLimit) return res;
  // A warm start can sit where the line search stalls or the linearized constraints are inconsistent although the
  // program is feasible: restart once from the nominal inputs, within what is left of the time bound.
  SolveOptions rest = opt;
  if (opt.max_time_ms > 0) rest.max_time_ms = std::max(1e-3, opt.max_time_ms - res.time_ms);
  SolveResult cold = sqpFrom(p, p.nominalInputs(), rest);
  cold.time_ms += res.time_ms;
  cold.iterations += res.iterations;
  return cold;
}

}  // namespace stride
