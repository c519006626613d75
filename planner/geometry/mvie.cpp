#include "planner/geometry/mvie.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "planner/geometry/chebyshev.h"

namespace stride {
namespace {

using Vec5 = Eigen::Matrix<double, 5, 1>;
using Mat5 = Eigen::Matrix<double, 5, 5>;

// v = (C11, C12, C22, d1, d2).
struct Barrier {
  const HPolytope& h;
  double t = 1;

  // phi(v) = t (-log det C) - sum log s_j; +inf outside the domain.
  double value(const Vec5& v) const {
    const double D = v(0) * v(2) - v(1) * v(1);
    if (v(0) <= 0 || D <= 0) return std::numeric_limits<double>::infinity();
    double phi = -t * std::log(D);
    for (int j = 0; j < h.faces(); ++j) {
      const double a1 = h.P(j, 0), a2 = h.P(j, 1);
      const double g1 = v(0) * a1 + v(1) * a2, g2 = v(1) * a1 + v(2) * a2;
      const double s = h.b(j) - a1 * v(3) - a2 * v(4) - std::hypot(g1, g2);
      if (s <= 0) return std::numeric_limits<double>::infinity();
      phi -= std::log(s);
    }
    return phi;
  }

  void derivatives(const Vec5& v, Vec5& grad, Mat5& hess) const {
    grad.setZero();
    hess.setZero();
    const double D = v(0) * v(2) - v(1) * v(1);
    const Eigen::Vector3d dD(v(2), -2 * v(1), v(0));
    Eigen::Matrix3d ddD;
    ddD << 0, 0, 1, 0, -2, 0, 1, 0, 0;
    grad.head<3>() = -t * dD / D;
    hess.topLeftCorner<3, 3>() = t * (dD * dD.transpose() / (D * D) - ddD / D);
    for (int j = 0; j < h.faces(); ++j) {
      const double a1 = h.P(j, 0), a2 = h.P(j, 1);
      Eigen::Matrix<double, 2, 3> M;
      M << a1, a2, 0, 0, a1, a2;  // g = C a = M (C11, C12, C22)
      const Eigen::Vector2d g = M * v.head<3>();
      const double ng = g.norm();
      const double s = h.b(j) - a1 * v(3) - a2 * v(4) - ng;
      const Eigen::Vector2d gh = g / ng;
      Vec5 ds;  // gradient of s
      ds.head<3>() = -M.transpose() * gh;
      ds(3) = -a1;
      ds(4) = -a2;
      grad -= ds / s;
      hess += ds * ds.transpose() / (s * s);
      // -d2s / s = + M^T (I - gh gh^T) M / (|g| s)
      hess.topLeftCorner<3, 3>() +=
          M.transpose() * (Eigen::Matrix2d::Identity() - gh * gh.transpose()) * M / (ng * s);
    }
  }
};

Vec5 pack(const Ellipse& e) {
  Vec5 v;
  v << e.C(0, 0), 0.5 * (e.C(0, 1) + e.C(1, 0)), e.C(1, 1), e.d(0), e.d(1);
  return v;
}

Ellipse unpack(const Vec5& v) {
  Ellipse e;
  e.C << v(0), v(1), v(1), v(2);
  e.d = Vec2(v(3), v(4));
  return e;
}

bool strictlyInside(const HPolytope& h, const Ellipse& e) {
  if (e.C(0, 0) <= 0 || e.C.determinant() <= 0) return false;
  for (int j = 0; j < h.faces(); ++j) {
    Vec2 a = h.P.row(j).transpose();
    if ((e.C * a).norm() + a.dot(e.d) >= h.b(j)) return false;
  }
  return true;
}

std::optional<MvieResult> solveFrom(const HPolytope& h, const Ellipse& start, const MvieOptions& options) {
  Barrier bar{h};
  Vec5 v = pack(start);
  MvieResult res;
  const int m = std::max(1, h.faces());
  // Start t where the two parts of the barrier gradient are of comparable size.
  bar.t = 1.0;
  while (true) {
    // Centering: damped Newton with backtracking line search.
    for (;;) {
      if (res.newton_iterations >= options.max_newton_iterations) {
        res.ellipse = unpack(v);
        res.gap = m / bar.t;
        return res;
      }
      Vec5 g;
      Mat5 H;
      bar.derivatives(v, g, H);
      Vec5 dv = H.ldlt().solve(-g);
      if (!dv.allFinite()) dv = H.fullPivLu().solve(-g);
      const double decrement2 = -g.dot(dv);
      ++res.newton_iterations;
      if (!(decrement2 > 2e-14)) break;
      const double phi0 = bar.value(v);
      double alpha = 1.0;
      Vec5 next = v + dv;
      double phi1 = bar.value(next);
      while (!(phi1 <= phi0 - 0.25 * alpha * decrement2) && alpha > 1e-12) {
        alpha *= 0.5;
        next = v + alpha * dv;
        phi1 = bar.value(next);
      }
      if (!(phi1 < phi0)) break;  // no progress possible at this precision
      v = next;
      if (decrement2 < 1e-10) break;
    }
    if (m / bar.t < options.gap_tolerance) break;
    bar.t *= options.t_growth;
  }
  res.ellipse = unpack(v);
  res.converged = true;
  res.gap = m / bar.t;
  return res;
}

}  // namespace

std::optional<MvieResult> maximumVolumeInscribedEllipse(const HPolytope& h, const MvieOptions& options) {
  auto ball = chebyshevBall(h);
  if (!ball || !(ball->radius > 0)) return std::nullopt;
  Ellipse start;
  start.C = 0.5 * ball->radius * Eigen::Matrix2d::Identity();
  start.d = ball->center;
  return solveFrom(h, start, options);
}

std::optional<MvieResult> maximumVolumeInscribedEllipse(const HPolytope& h, const Ellipse& start,
                                                       const MvieOptions& options) {
  if (!strictlyInside(h, start)) return maximumVolumeInscribedEllipse(h, options);
  return solveFrom(h, start, options);
}

}  // namespace stride
