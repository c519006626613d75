#pragma once
// Maximum-volume inscribed ellipse (MVIE) of a 2-D polytope, the convex step of IRIS (Deits & Tedrake 2015,
// eq. (7)):   max log det C   s.t.  |C a_j| + a_j.d <= b_j  for every face j,  C symmetric positive definite.
// iris-distro solves it with Mosek; stride solves it with a barrier (interior-point) method in the five unknowns
// (C11, C12, C22, d1, d2): Newton's method on  t (-log det C) - sum_j log((b_j - a_j.d)^2 - |C a_j|^2)  for
// increasing t (Boyd & Vandenberghe, Convex Optimization, Sec. 11.3), with a backtracking line search. At the end
// the duality gap on -log det C is at most 2 faces / t <= gap_tolerance.
#include <optional>

#include "planner/geometry/ellipse.h"
#include "planner/geometry/hpolytope.h"

namespace stride {

struct MvieOptions {
  /// Bound on the duality gap of -log det C at termination (absolute; = relative error of det C).
  double gap_tolerance = 1e-9;
  /// Factor by which t grows between centering steps (Boyd & Vandenberghe suggest 10-20).
  double t_growth = 16;
  /// Bound on Newton iterations over all centering steps; hitting it returns the current (feasible) ellipse
  /// with converged = false.
  int max_newton_iterations = 300;
  /// t of the first centering step. The result is the centre of the last one, t = initial_t * t_growth^k for the
  /// first k with 2 faces / t <= gap_tolerance, so it depends on initial_t, t_growth and gap_tolerance, not on how
  /// the earlier centres were reached.
  double initial_t = 1;
  /// A centering step before the last ends when half the squared Newton decrement is at most this: lambda <= 0.14,
  /// inside the region lambda < 1/4 where Newton's method converges quadratically (Boyd & Vandenberghe Sec.
  /// 9.6.4), so the next centering starts close to its centre. These centres only lead to the last one.
  double centering = 1e-2;
  /// The same for the last centering step, whose centre is the result: round-off level.
  double final_centering = 1e-12;
};

struct MvieResult {
  Ellipse ellipse;
  bool converged = false;
  int newton_iterations = 0;
  double gap = 0;  ///< duality-gap bound on -log det C reached
};

/// The MVIE of h, or nullopt if h has no interior (Chebyshev radius <= 0) or is unbounded.
std::optional<MvieResult> maximumVolumeInscribedEllipse(const HPolytope& h, const MvieOptions& options = {});

/// Same, started from a given ellipse strictly inside h (a warm start; falls back to the Chebyshev disc).
std::optional<MvieResult> maximumVolumeInscribedEllipse(const HPolytope& h, const Ellipse& start,
                                                       const MvieOptions& options = {});

}  // namespace stride
