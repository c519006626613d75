#include "planner/geometry/chebyshev.h"

#include "planner/geometry/small_lp.h"

namespace stride {
namespace {

std::optional<ChebyshevBall> solve(const HPolytope* const* hs, int count) {
  int m = 0;
  for (int i = 0; i < count; ++i) m += hs[i]->faces();
  Eigen::Matrix<double, Eigen::Dynamic, 3> A(m, 3);
  Eigen::VectorXd b(m);
  int row = 0;
  for (int i = 0; i < count; ++i)
    for (int f = 0; f < hs[i]->faces(); ++f, ++row) {
      A(row, 0) = hs[i]->P(f, 0);
      A(row, 1) = hs[i]->P(f, 1);
      A(row, 2) = hs[i]->P.row(f).norm();
      b(row) = hs[i]->b(f);
    }
  LpResult lp = solveLp3(Eigen::Vector3d(0, 0, 1), A, b);
  if (lp.status != LpStatus::Optimal) return std::nullopt;
  return ChebyshevBall{Vec2(lp.z(0), lp.z(1)), lp.z(2)};
}

}  // namespace

std::optional<ChebyshevBall> chebyshevBall(const HPolytope& h) {
  const HPolytope* hs[] = {&h};
  return solve(hs, 1);
}

std::optional<ChebyshevBall> chebyshevBall(const HPolytope& h1, const HPolytope& h2) {
  const HPolytope* hs[] = {&h1, &h2};
  return solve(hs, 2);
}

}  // namespace stride
