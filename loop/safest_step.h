#pragma once
// The safest step: a fallback for a robot whose MPC(i) and its Remark 3 recovery all failed (beyond the paper).
// Among the feet the reachability rectangle (5) allows (heading kept, u^theta = 0), it picks the one that puts
// both the next step instant's output C x_1 and that state's capture point C x_1 + (xd, yd)_1 / omega (where the
// LIP could stop with the step after) deepest inside H_i: maximize t subject to
//   h_j(C x_1) >= t and h_j(xi_1) >= t for every face j of H_i, x_1 = A x_0 + B u (3).
// Both are affine in u, so this is a 3-variable LP (solveLp3). A capture step that ignores the corridor (the
// previous fallback) stops the LIP, but where it stops may be outside H_i; this one keeps the corridor in view.
#include <optional>

#include "planner/geometry/hpolytope.h"
#include "planner/lip/lip_model.h"
#include "planner/mpc/mpc_params.h"

namespace stride::loop {

struct SafestStep {
  LipInput u = LipInput::Zero();  ///< (u^x, u^y, 0): foot - C x_0, world frame
  double depth = 0;               ///< m, the t reached: min over faces of h_j(C x_1) and h_j(xi_1) (< 0: outside)
};

/// nullopt if the LP fails (it cannot be infeasible: t is free; only a degenerate polytope or the iteration limit).
std::optional<SafestStep> safestStep(const LipState& x0, Foot placed, const HPolytope& H, const LipDiscrete& lip,
                                     const MpcParams& params);

/// The LP's objective for one foot offset u (world frame): min over faces of h_j(C x_1) and h_j(xi_1).
double stepDepth(const LipState& x0, const Eigen::Vector2d& u, const HPolytope& H, const LipDiscrete& lip);

/// The foot offset on the segment from `preferred` (e.g. a capture step) to the safest step's that is closest to
/// `preferred` with stepDepth >= min(depth, safe.depth). stepDepth is concave along the segment (a minimum of affine
/// functions), so the set of such points is an interval ending at the safest step; found by bisection.
Eigen::Vector2d towardSafety(const LipState& x0, const Eigen::Vector2d& preferred, const SafestStep& safe,
                             double depth, const HPolytope& H, const LipDiscrete& lip);

}  // namespace stride::loop
