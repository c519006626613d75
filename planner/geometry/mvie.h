#pragma once
// Maximum-volume inscribed ellipse (MVIE) of a 2-D polytope, the convex step of IRIS (Deits & Tedrake 2015,
// eq. (7)):   max log det C   s.t.  |C a_j| + a_j.d <= b_j  for every face j,  C symmetric positive definite.
// iris-distro solves it with Mosek; stride solves it with a barrier (interior-point) method in the five unknowns
// (C11, C12, C22, d1, d2): Newton's method on  t (-log det C) - sum_j log(b_j - a_j.d - |C a_j|)  for increasing t
// (Boyd & Vandenberghe, Convex Optimization, Sec. 11.3). At the end the duality gap on -log det C is at most
// faces / t <= gap_tolerance.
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
