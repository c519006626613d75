#pragma once
// One MPC solve with the paper's Remark 3 recovery, warm-started from the shifted previous plan. A failed solve is
// retried (1) with gamma and gamma_nu raised to recovery_gamma (the DCM rows of MpcParams::dcm_safety kept only
// while the DCM at x_init is inside H_i, which their proof needs), then (2) additionally with delta_min = 0, then
// (3, ours) additionally with the looser travel bound recovery_delta_max instead of delta_max, and at least the
// capture step's travel (captureStepTravel): after a push or in a wide sway the COM moves faster than the cruise
// speed whatever the foot does (a kick of dv moves it about dv sinh(omega T) / omega = 0.4 dv m further within one
// step), so (5)'s speed bound, a preference and not a safety condition, makes the program infeasible while the
// CBFs (9)-(10) still have solutions; the look-aheads past the horizon (MpcParams::capture_lookahead, moving_lead)
// are dropped from (1) on; (4, ours) the first step alone (N = 1, the
// settings of (3)): every row of that step holds, so the step is as safe as any, though the N-step program had no
// solution; (5) else the previous plan's next input is kept if it is still safe now (reachability, heading bound,
// travel bound and h(x_{k+1}) >= 0 for every face of H_i and every moving-obstacle row of the step); (6, ours) else
// the escape step (escape_step.h: the foot of a grid whose step keeps the largest certified clearance); (7) else the
// step has no input.

#include "planner/mpc/mpc_solver.h"

namespace stride {

enum class Recovery {
  None, RaisedGamma, RaisedGammaNoDeltaMin, LooserTravelBound, FirstStepOnly, PreviousPlan, EscapeStep, Failed
};
const char* toString(Recovery r);

struct StepSolve {
  Recovery recovery = Recovery::Failed;
  Eigen::VectorXd plan;      ///< the 3N inputs now in force (empty when Failed)
  SolveResult solve;         ///< the last solver call
  double solve_ms = 0;       ///< wall time of the whole step's solve: every program built and solved
};

/// `previous_shifted` is the previous plan shifted by one step (its first input is the previous plan's next input);
/// it is also the warm start. Empty on the first step.
StepSolve solveWithRecovery(const MpcInstance& inst, const LipDiscrete& lip, const MpcParams& params,
                            SolverKind kind, const SolveOptions& options, const Eigen::VectorXd& previous_shifted);

/// The plan U of step k shifted to step k + 1: [u_1 .. u_{N-1}, u_N'] where u_N' is u_{N-1} mirrored across its
/// heading axis (the feet alternate) with no heading change. `theta0` is the heading at step k.
Eigen::VectorXd shiftPlan(const Eigen::VectorXd& U, double theta0);

}  // namespace stride
