#include "control/qp/qp_kkt.h"

namespace stride::control::qp {

KktResiduals kktResiduals(const DenseQpProblem& p, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda_eq,
                          const Eigen::VectorXd& lambda_in) {
  KktResiduals r;
  Eigen::VectorXd grad = p.H * x + p.g;
  if (p.equalities() > 0) grad += p.A_eq.transpose() * lambda_eq;
  if (p.inequalities() > 0) grad += p.A_in.transpose() * lambda_in;
  r.stationarity = grad.lpNorm<Eigen::Infinity>();
  if (p.equalities() > 0) r.equality = (p.A_eq * x - p.b_eq).lpNorm<Eigen::Infinity>();
  if (p.inequalities() > 0) {
    const Eigen::VectorXd slack = p.A_in * x - p.b_in;
    r.inequality = std::max(0.0, slack.maxCoeff());
    r.dual = std::max(0.0, -lambda_in.minCoeff());
    r.complementarity = lambda_in.cwiseProduct(slack).cwiseAbs().maxCoeff();
  }
  return r;
}

}  // namespace stride::control::qp
