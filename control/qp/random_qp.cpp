#include "control/qp/random_qp.h"

#include <algorithm>
#include <numeric>

namespace stride::control::qp {

Eigen::MatrixXd gaussian(int rows, int cols, std::mt19937_64& rng) {
  std::normal_distribution<double> N(0, 1);
  Eigen::MatrixXd M(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) M(i, j) = N(rng);
  return M;
}

namespace {

void recombine(RandomQp& qp) {
  auto& A = qp.problem.A_eq;
  auto& b = qp.problem.b_eq;
  for (size_t k = 0; k < qp.redundant_rows.size(); ++k) {
    const auto [i, j] = qp.combined_rows[k];
    const auto [wi, wj] = qp.weights[k];
    A.row(qp.redundant_rows[k]) = wi * A.row(i) + wj * A.row(j);
    b(qp.redundant_rows[k]) = wi * b(i) + wj * b(j);
  }
}

}  // namespace

RandomQp randomQp(const RandomQpSpec& spec, std::mt19937_64& rng) {
  const int n = spec.n, me = spec.n_eq, mi = spec.n_in;
  const int red = std::min(spec.redundant, me / 3);
  const int act = std::min(spec.active, mi);
  std::uniform_real_distribution<double> U(0, 1);
  RandomQp qp;
  qp.tikhonov = spec.tikhonov;
  qp.B = gaussian(n, n, rng);
  DenseQpProblem& p = qp.problem;
  p.H = qp.B * qp.B.transpose() / n;
  p.H.diagonal().array() += spec.tikhonov;
  qp.x_star = gaussian(n, 1, rng);
  p.A_eq = gaussian(me, n, rng);
  p.b_eq = p.A_eq * qp.x_star;
  // Redundant rows at random positions, each a combination of two independent rows.
  std::vector<int> rows(me);
  std::iota(rows.begin(), rows.end(), 0);
  std::shuffle(rows.begin(), rows.end(), rng);
  qp.redundant_rows.assign(rows.begin(), rows.begin() + red);
  std::vector<int> independent(rows.begin() + red, rows.end());
  for (int k = 0; k < red; ++k) {
    std::uniform_int_distribution<int> pick(0, static_cast<int>(independent.size()) - 1);
    int i = independent[pick(rng)], j = independent[pick(rng)];
    while (j == i) j = independent[pick(rng)];
    qp.combined_rows.emplace_back(i, j);
    qp.weights.emplace_back(2 * U(rng) - 1, 2 * U(rng) - 1);
  }
  recombine(qp);
  p.A_in = gaussian(mi, n, rng);
  p.b_in = p.A_in * qp.x_star;
  std::vector<int> in_rows(mi);
  std::iota(in_rows.begin(), in_rows.end(), 0);
  std::shuffle(in_rows.begin(), in_rows.end(), rng);
  qp.active.assign(in_rows.begin(), in_rows.begin() + act);
  std::sort(qp.active.begin(), qp.active.end());
  Eigen::VectorXd lambda_in = Eigen::VectorXd::Zero(mi);
  for (int i = 0; i < mi; ++i) {
    if (std::binary_search(qp.active.begin(), qp.active.end(), i))
      lambda_in(i) = 0.5 + 1.5 * U(rng);
    else
      p.b_in(i) += 0.1 + 0.9 * U(rng);
  }
  Eigen::VectorXd lambda_eq = gaussian(me, 1, rng);
  for (int i : qp.redundant_rows) lambda_eq(i) = 0;
  p.g = -(p.H * qp.x_star + p.A_eq.transpose() * lambda_eq + p.A_in.transpose() * lambda_in);
  return qp;
}

void drift(RandomQp& qp, double sigma, std::mt19937_64& rng) {
  DenseQpProblem& p = qp.problem;
  const int n = p.variables();
  qp.B += sigma * gaussian(n, n, rng);
  p.H.noalias() = qp.B * qp.B.transpose() / n;
  p.H.diagonal().array() += qp.tikhonov;
  const double gscale = p.g.norm() / std::sqrt(std::max(n, 1));
  p.g += sigma * gscale * gaussian(n, 1, rng);
  p.A_eq += sigma * gaussian(p.equalities(), n, rng);
  p.b_eq += sigma * gaussian(p.equalities(), 1, rng);
  recombine(qp);
  p.A_in += sigma * gaussian(p.inequalities(), n, rng);
  p.b_in += sigma * gaussian(p.inequalities(), 1, rng);
}

}  // namespace stride::control::qp
