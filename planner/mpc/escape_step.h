#pragma once
// The escape step: the last resort of the recovery (recovery.h) before giving up a step (beyond the paper). The
// swept rows separate the robot from a moving obstacle by a line fixed at the linearization point, which is
// conservative next to an obstacle: at the steps where the whole recovery found no input, a foot whose step is
// clear of it existed in most cases on the generated maps. This step searches the feet
// directly: on a grid over the reachability rectangle (5) (heading kept), the feet whose step path polygon
// (planner/lip/step_hull.h) is inside H_i, H_{i-1} or H_{i+1} (a neighbour can be the way out of a crossing
// obstacle's path) and whose continuous path keeps a certified clearance >= -MpcInstance::moving_margin (the true
// radius clear) from the instance's obstacles over the step (path_clearance.h: exact, not linearized), with travel
// within recovery_delta_max or the capture step's travel, whichever is larger (captureStepTravel: about what
// stopping a fast robot takes); of those, one whose next DCM is inside its polytope, then the clearest (up to 0.1 m)
// over the step and over the rest after it (the COM from C x_1 to a foot at xi_1, against the obstacles' pieces
// until the end of the capture look-ahead: a foot clear of the step alone lets an obstacle on its way in push the
// robot back step by step), then the slowest. The step is as safe as a solved program's first step; nothing is
// promised for the next.
#include <optional>

#include "planner/mpc/mpc_problem.h"

namespace stride {

struct EscapeStep {
  LipInput u = LipInput::Zero();  ///< (u^x, u^y, 0): foot - C x_0, world frame
  double clearance = 0;  ///< m, the certified clearance of the step from the grown obstacles (>= -moving_margin)
};

/// nullopt when no foot of the grid keeps the path in one of the three polytopes with a clearance >=
/// -inst.moving_margin.
std::optional<EscapeStep> escapeStep(const MpcInstance& inst, const LipDiscrete& lip, const MpcParams& params);

}  // namespace stride
