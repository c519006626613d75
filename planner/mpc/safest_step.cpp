#include "planner/mpc/safest_step.h"

#include <cmath>

#include "planner/geometry/small_lp.h"

namespace stride {

std::optional<SafestStep> safestStep(const LipState& x0, Foot placed, const HPolytope& H, const LipDiscrete& lip,
                                     const MpcParams& params) {
  const int l = H.faces();
  if (l == 0 || !(lip.omega > 0)) return std::nullopt;
  // x_1 = A x0 + B u with u = (u^x, u^y, 0); the outputs as e + E (u^x, u^y).
  const LipState xa = lip.A * x0;
  Eigen::Matrix<double, 5, 2> Bxy = lip.B.leftCols<2>();
  const Eigen::Vector2d y0(xa(0), xa(2)), xi0(xa(0) + xa(1) / lip.omega, xa(2) + xa(3) / lip.omega);
  Eigen::Matrix2d Ey, Exi;
  Ey << Bxy.row(0), Bxy.row(2);
  Exi << Bxy.row(0) + Bxy.row(1) / lip.omega, Bxy.row(2) + Bxy.row(3) / lip.omega;
  // Rows of A z <= b in z = (u^x, u^y, t).
  Eigen::Matrix<double, Eigen::Dynamic, 3> A(2 * l + 4, 3);
  Eigen::VectorXd b(2 * l + 4);
  int r = 0;
  auto row = [&](const Eigen::RowVector2d& a, double at, double rhs) {
    A.row(r) << a, at;
    b(r++) = rhs;
  };
  for (int j = 0; j < l; ++j) {  // h_j(p) = b_j - P_j p >= t  <=>  P_j E u + t <= b_j - P_j e
    const Eigen::RowVector2d Pj = H.P.row(j);
    row(Pj * Ey, 1, H.b(j) - Pj.dot(y0));
    row(Pj * Exi, 1, H.b(j) - Pj.dot(xi0));
  }
  // (5) in the heading frame of theta_0: lb <= R(theta)^T (u^x, u^y) <= ub.
  const double c = std::cos(x0(4)), s = std::sin(x0(4));
  const Eigen::RowVector2d fwd(c, s), lat(-s, c);
  const bool left = placed == Foot::Left;
  const double ylo = left ? params.reach_y_inner : -params.reach_y_outer;
  const double yhi = left ? params.reach_y_outer : -params.reach_y_inner;
  row(fwd, 0, params.reach_x_max);
  row(-fwd, 0, -params.reach_x_min);
  row(lat, 0, yhi);
  row(-lat, 0, -ylo);
  const LpResult lp = solveLp3(Eigen::Vector3d(0, 0, 1), A, b);
  if (lp.status != LpStatus::Optimal) return std::nullopt;
  SafestStep out;
  out.u << lp.z(0), lp.z(1), 0;
  out.depth = lp.z(2);
  return out;
}

}  // namespace stride
