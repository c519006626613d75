#pragma once
// Generate_Polytopes of the paper (Sec. III-A): IRIS, Iterative Regional Inflation by Semidefinite programming
// (R. Deits and R. Tedrake, "Computing large convex regions of obstacle-free space through semidefinite
// programming", WAFR 2014), in 2-D. It alternates
//   (a) separating hyperplanes: for the ellipse E = {C u + d}, take obstacles in the order of their distance to d
//       in the ellipse's coordinates u = C^-1 (x - d); for the closest one not yet cut off, the line through its
//       closest point x*, normal to the gradient of |C^-1 (x - d)|^2 at x*; drop every obstacle that line cuts off;
//   (b) the maximum-volume inscribed ellipse of the resulting polytope (planner/geometry/mvie.h),
// until det C grows by less than `termination_threshold`. As in the paper, it is stopped so that the seed stays
// strictly inside: a polytope that would lose the seed is rejected and the previous one returned.
#include <optional>
#include <string>

#include "planner/corridor/obstacle_index.h"
#include "planner/corridor/obstacle_set.h"
#include "planner/geometry/ellipse.h"
#include "planner/geometry/hpolytope.h"
#include "planner/geometry/mvie.h"

namespace stride {

class CorridorObserver;

struct IrisOptions {
  /// Stop when det C grows by less than this fraction (iris-distro's termination_threshold default, 2e-2).
  double termination_threshold = 2e-2;
  /// Bound on alternations (iris-distro's iter_limit default, 100).
  int max_iterations = 100;
  /// Radius (m) of the seed disc that starts the alternation (iris-distro starts from a small sphere at the seed).
  double initial_radius = 1e-3;
  /// Every obstacle hyperplane is moved this far (m) towards the seed, so polytopes keep a robust gap to the
  /// obstacles that survives rounding (checked exactly in the tests).
  double face_margin = 1e-6;
  /// The seed must keep at least this distance (m) to every face of the returned polytope (paper: strictly inside).
  double seed_margin = 1e-4;
  /// Accuracy of the ellipse step: a gap of 1e-5 on log det C is far below the 2% termination threshold. The first
  /// centering at t = 50 (the cold start's t = 1 centre is never used: warm starts are already near the optimum)
  /// keeps the centering sequence t = 50^k, hence the same ellipses, as from t = 1 (tests/test_mvie.cpp).
  MvieOptions mvie{1e-5, 50, 300, 50};
};

struct IrisResult {
  HPolytope polytope;  ///< obstacle-free, inside the workspace, redundant faces removed, seed strictly inside
  Ellipse ellipse;     ///< the MVIE of `polytope`
  int iterations = 0;
  bool stopped_for_containment = false;  ///< the last alternation would have lost the seed
};

/// Generate_Polytopes(W^s, seed). Returns nullopt (with `error` set) if the seed is not in the free space. With
/// `index` (an ObstacleIndex of `obstacles`) step (a) looks only at the obstacles near the ellipse; the result is
/// the same as without, where every obstacle is looked at.
std::optional<IrisResult> generatePolytope(const ObstacleSet& obstacles, const Vec2& seed, const IrisOptions& options,
                                           CorridorObserver* observer = nullptr, std::string* error = nullptr,
                                           const ObstacleIndex* index = nullptr);

}  // namespace stride
