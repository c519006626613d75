#pragma once
// An independent, slow reference for the maximum-volume inscribed ellipse (planner/geometry/mvie.h), solved with
// Ipopt (a general-purpose primal-dual interior-point NLP solver) instead of stride's own barrier method:
//
//   min  -log(C11 C22 - C12^2)   over (C11, C12, C22, d1, d2)
//   s.t. sqrt((C a_j)_1^2 + (C a_j)_2^2) + a_j.d <= b_j   for every face j,   C = [C11 C12; C12 C22]
//
// with exact first and second derivatives. The start is a disc (C = r/2 I) about the mean of the polytope's vertices,
// found by brute force over all pairs of faces; no stride solver (MVIE, LP, Chebyshev, vertices) is called.
// Test-only code; not thread-safe (one Ipopt application is reused).
#include <Eigen/Core>
#include <optional>

#include "planner/geometry/hpolytope.h"

namespace stride::reference {

struct IpoptEllipse {
  Eigen::Matrix2d C = Eigen::Matrix2d::Identity();
  Eigen::Vector2d d = Eigen::Vector2d::Zero();
  double log_det = 0;          ///< log(C11 C22 - C12^2) at Ipopt's solution
  double start_radius = 0;     ///< radius of the start disc (the largest about the mean of the vertices)
  int status = 0;              ///< Ipopt's ApplicationReturnStatus (0 = Solve_Succeeded, 1 = acceptable level)
  int iterations = 0;          ///< Ipopt iterations of the MVIE solve
};

/// The MVIE of h by Ipopt; nullopt if h has no interior (or fewer than 3 faces) or Ipopt does not converge
/// (status other than Solve_Succeeded / Solved_To_Acceptable_Level).
std::optional<IpoptEllipse> ipoptMvie(const HPolytope& h, double tol = 1e-12);

}  // namespace stride::reference
