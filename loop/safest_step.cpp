#include "loop/safest_step.h"

#include <algorithm>
#include <cmath>

#include "planner/geometry/small_lp.h"

namespace stride::loop {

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

double stepDepth(const LipState& x0, const Eigen::Vector2d& u, const HPolytope& H, const LipDiscrete& lip) {
  const LipState x1 = lip.A * x0 + lip.B * LipInput(u.x(), u.y(), 0);
  const Vec2 y(x1(0), x1(2)), xi(x1(0) + x1(1) / lip.omega, x1(2) + x1(3) / lip.omega);
  return std::min(H.margin(y), H.margin(xi));
}

Eigen::Vector2d towardSafety(const LipState& x0, const Eigen::Vector2d& preferred, const SafestStep& safe,
                             double depth, const HPolytope& H, const LipDiscrete& lip) {
  const double target = std::min(depth, safe.depth);
  const Eigen::Vector2d best = safe.u.head<2>();
  if (stepDepth(x0, preferred, H, lip) >= target) return preferred;
  double lo = 0, hi = 1;  // depth(lo) < target <= depth(hi)
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    (stepDepth(x0, preferred + mid * (best - preferred), H, lip) >= target ? hi : lo) = mid;
  }
  return preferred + hi * (best - preferred);
}

}  // namespace stride::loop
