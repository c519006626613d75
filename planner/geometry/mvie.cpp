#include "planner/geometry/mvie.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "planner/geometry/chebyshev.h"

namespace stride {
namespace {

using Vec5 = Eigen::Matrix<double, 5, 1>;
using Mat5 = Eigen::Matrix<double, 5, 5>;

// v = (C11, C12, C22, d1, d2). The barrier of face j is the standard second-order-cone barrier
// -log((b_j - a_j.d)^2 - |C a_j|^2) on b_j - a_j.d > 0 (self-concordant, parameter 2), and -log det C is
// self-concordant, so t f0 + barrier is minimized by Newton's method with a backtracking line search, whose
// iterations are bounded independently of the data (Nesterov & Nemirovski; Boyd & Vandenberghe Sec. 9.6.4).
struct Barrier {
  const HPolytope& h;
  double t = 1;

  bool feasible(const Vec5& v) const {
    if (v(0) <= 0 || v(0) * v(2) - v(1) * v(1) <= 0) return false;
    for (int j = 0; j < h.faces(); ++j) {
      const double a1 = h.P(j, 0), a2 = h.P(j, 1);
      const double g1 = v(0) * a1 + v(1) * a2, g2 = v(1) * a1 + v(2) * a2;
      const double r = h.b(j) - a1 * v(3) - a2 * v(4);
      if (r <= 0 || r * r - g1 * g1 - g2 * g2 <= 0) return false;
    }
    return true;
  }

  // t (-log det C) - sum_j log((b_j - a_j.d)^2 - |C a_j|^2); +infinity outside the domain.
  double value(const Vec5& v) const {
    const double D = v(0) * v(2) - v(1) * v(1);
    if (v(0) <= 0 || D <= 0) return std::numeric_limits<double>::infinity();
    double f = -t * std::log(D);
    for (int j = 0; j < h.faces(); ++j) {
      const double a1 = h.P(j, 0), a2 = h.P(j, 1);
      const double g1 = v(0) * a1 + v(1) * a2, g2 = v(1) * a1 + v(2) * a2;
      const double r = h.b(j) - a1 * v(3) - a2 * v(4);
      const double q = r * r - g1 * g1 - g2 * g2;
      if (r <= 0 || q <= 0) return std::numeric_limits<double>::infinity();
      f -= std::log(q);
    }
    return f;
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
      const double g1 = v(0) * a1 + v(1) * a2, g2 = v(1) * a1 + v(2) * a2;  // g = C a = M (C11, C12, C22)
      const double r = h.b(j) - a1 * v(3) - a2 * v(4);
      const double q = r * r - g1 * g1 - g2 * g2;
      const double s = -2 / q;  // w = grad(q) / q
      const double w[5] = {s * a1 * g1, s * (a2 * g1 + a1 * g2), s * a2 * g2, s * r * a1, s * r * a2};
      for (int r1 = 0; r1 < 5; ++r1) {
        grad(r1) -= w[r1];
        for (int c1 = r1; c1 < 5; ++c1) hess(r1, c1) += w[r1] * w[c1];  // upper triangle, mirrored below
      }
      // -hess(q) / q: hess(q) = diag(-2 M^T M, 2 a a^T).
      const double k = 2.0 / q;
      hess(0, 0) += k * a1 * a1;
      hess(0, 1) += k * a1 * a2;
      hess(1, 1) += k * (a1 * a1 + a2 * a2);
      hess(1, 2) += k * a1 * a2;
      hess(2, 2) += k * a2 * a2;
      hess(3, 3) -= k * a1 * a1;
      hess(3, 4) -= k * a1 * a2;
      hess(4, 4) -= k * a2 * a2;
    }
    for (int r1 = 0; r1 < 5; ++r1)
      for (int c1 = r1 + 1; c1 < 5; ++c1) hess(c1, r1) = hess(r1, c1);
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

// Solves H x = -g for the symmetric positive definite 5 x 5 H by Cholesky factorization; false if H is not
// (numerically) positive definite.
bool choleskySolve(Mat5 H, const Vec5& g, Vec5& x) {
  for (int k = 0; k < 5; ++k) {
    double dkk = H(k, k);
    for (int p = 0; p < k; ++p) dkk -= H(k, p) * H(k, p);
    if (!(dkk > 0)) return false;
    const double lkk = std::sqrt(dkk);
    H(k, k) = lkk;
    for (int i = k + 1; i < 5; ++i) {
      double s = H(i, k);
      for (int p = 0; p < k; ++p) s -= H(i, p) * H(k, p);
      H(i, k) = s / lkk;
    }
  }
  for (int i = 0; i < 5; ++i) {  // L y = -g
    double s = -g(i);
    for (int p = 0; p < i; ++p) s -= H(i, p) * x(p);
    x(i) = s / H(i, i);
  }
  for (int i = 4; i >= 0; --i) {  // L^T x = y
    double s = x(i);
    for (int p = i + 1; p < 5; ++p) s -= H(p, i) * x(p);
    x(i) = s / H(i, i);
  }
  return true;
}

std::optional<MvieResult> solveFrom(const HPolytope& h, const Ellipse& start, const MvieOptions& options) {
  Barrier bar{h};
  Vec5 v = pack(start);
  MvieResult res;
  const double theta = 2.0 * std::max(1, h.faces());  // barrier parameter: duality gap = theta / t
  bar.t = options.initial_t;
  while (true) {
    const bool last = theta / bar.t < options.gap_tolerance;
    for (;;) {  // centering
      if (res.newton_iterations >= options.max_newton_iterations) {
        res.ellipse = unpack(v);
        res.gap = theta / bar.t;
        return res;
      }
      Vec5 g, dv;
      Mat5 H;
      bar.derivatives(v, g, H);
      if (!choleskySolve(H, g, dv)) dv = H.ldlt().solve(-g);
      const double lambda2 = -g.dot(dv);
      ++res.newton_iterations;
      if (!(lambda2 > 1e-18)) break;
      if (0.5 * lambda2 <= (last ? options.final_centering : options.centering)) break;
      // Within lambda < 1/4 the full Newton step stays in the Dikin ellipsoid (feasible) and converges
      // quadratically; beyond it, a backtracking line search on the barrier (Boyd & Vandenberghe Alg. 9.2,
      // alpha = 0.25, beta = 0.5) from the full step. Both guard against rounding.
      double alpha = 1.0;
      Vec5 next = v + dv;
      if (lambda2 < 0.0625) {
        while (!bar.feasible(next) && alpha > 1e-12) next = v + (alpha *= 0.5) * dv;
      } else {
        const double phi = bar.value(v);
        while (alpha > 1e-12 && !(bar.value(next) <= phi - 0.25 * alpha * lambda2)) next = v + (alpha *= 0.5) * dv;
      }
      if (!(alpha > 1e-12)) break;  // round-off: the centre is found to far better than the gap needs
      const bool negligible = (next - v).norm() <= 1e-12 * v.norm();
      v = next;
      if (negligible) break;
    }
    if (last) break;
    bar.t *= options.t_growth;
  }
  res.ellipse = unpack(v);
  res.converged = true;
  res.gap = theta / bar.t;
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
  // IRIS hands over the previous MVIE, which touches the new hyperplanes: shrink it about its centre until it
  // is strictly inside.
  Ellipse e = start;
  for (double shrink : {0.95, 0.8, 0.5}) {
    e.C = shrink * start.C;
    if (strictlyInside(h, e)) return solveFrom(h, e, options);
  }
  return maximumVolumeInscribedEllipse(h, options);
}

}  // namespace stride
