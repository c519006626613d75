#pragma once
// Step-timing adaptation (beyond the paper, whose step duration T is fixed): end the current step early when the
// LIP's divergent component of motion (DCM) xi = C x + (xd, yd) / omega would leave H_i before its nominal end.
//
// A push that cancels the lateral sway just before a foot lands leaves the COM beside the new stance foot with
// nothing to stop it: reachability (5) puts that foot at least reach_y_inner to the side, so the whole next step
// drifts toward the other side, whatever foot the MPC picks for the step after (docs/control.md, "The DCM margin"). The
// remedy a fixed T lacks is to land that next foot sooner.
//
// About the stance foot p the DCM moves on a ray away from p, xi(t) = p + (xi(t0) - p) e^{omega (t - t0)} (from
// (1)), so each face distance h_j(xi(t)) = b_j - P_j xi(t) is monotone in t and where it crosses a level has a
// closed form. The COM follows the DCM, x(t) in conv{x(t0), xi(t0), xi(t)} (the argument of MpcParams::dcm_safety),
// so a step that ends while xi is inside the convex H_i keeps the COM inside H_i up to the touchdown, and hands the
// next MPC an x_init whose DCM is inside H_i: the start the MPC's DCM rows need for their guarantee.
#include "planner/geometry/hpolytope.h"
#include "planner/lip/lip_model.h"

namespace stride::loop {

struct StepTimingOptions {
  /// Off by default (the paper's fixed T); Digit's corridor runs turn it on (loop/corridor_run.h).
  bool enabled = false;
  /// m: the DCM at the step's end at least this far inside H_i. 0: inside H_i, the hull argument's requirement.
  double margin = 0.0;
};

/// The latest t_end in [t_earliest, t_nominal] at which the DCM, moving from the measured state x (at t_now)
/// about the stance foot `pivot`, is still `margin` inside every face of H: t_nominal if it stays inside until
/// then (or a face's distance is growing); t_earliest if a face's distance is shrinking and is already below the
/// margin. Requires t_now <= t_earliest <= t_nominal.
double latestSafeStepEnd(const LipState& x, const Vec2& pivot, double omega, double t_now, double t_earliest,
                         double t_nominal, const HPolytope& H, double margin);

}  // namespace stride::loop
