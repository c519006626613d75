#include "planner/mpc/recovery.h"

#include "planner/mpc/escape_step.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace stride {

const char* toString(Recovery r) {
  switch (r) {
    case Recovery::None: return "none";
    case Recovery::RaisedGamma: return "raised_gamma";
    case Recovery::RaisedGammaNoDeltaMin: return "raised_gamma_delta_min_0";
    case Recovery::LooserTravelBound: return "looser_travel_bound";
    case Recovery::FirstStepOnly: return "first_step_only";
    case Recovery::PreviousPlan: return "previous_plan";
    case Recovery::EscapeStep: return "escape_step";
    case Recovery::Failed: return "failed";
  }
  return "failed";
}

Eigen::VectorXd shiftPlan(const Eigen::VectorXd& U, double theta0) {
  const int N = static_cast<int>(U.size()) / 3;
  Eigen::VectorXd S(U.size());
  S.head(3 * (N - 1)) = U.tail(3 * (N - 1));
  double phi = theta0;
  for (int k = 0; k < N; ++k) phi += U(3 * k + 2);
  Vec2 a(std::cos(phi), std::sin(phi));       // heading axis of the last foot
  Vec2 v = U.segment<2>(3 * (N - 1));
  Vec2 mirrored = 2 * v.dot(a) * a - v;        // reflect the offset across the axis
  S.segment<2>(3 * (N - 1)) = mirrored;
  S(3 * N - 1) = 0;
  return S;
}

namespace {


/// The instance cut to its first step (N = 1): one ellipse pair of (10), the swept pieces of step 0.
MpcInstance firstStep(const MpcInstance& inst, const Eigen::VectorXd& linearization) {
  MpcInstance one = inst;
  for (auto& traj : one.moving) traj.resize(2);
  one.swept.erase(std::remove_if(one.swept.begin(), one.swept.end(), [](const SweptObstacle& s) { return s.step > 0; }),
                  one.swept.end());
  one.linearization = linearization.size() >= 3 ? Eigen::VectorXd(linearization.head(3)) : Eigen::VectorXd();
  return one;
}

bool stillSafe(const MpcInstance& inst, const LipDiscrete& lip, MpcParams params, const Eigen::VectorXd& shifted) {
  if (shifted.size() < 3) return false;
  params.N = 1;
  params.gamma = params.gamma_nu = 1;  // (9), (10) with gamma = 1: h(x_{k+1}) >= 0
  params.delta_min = 0;
  params.dcm_safety = false;
  MpcProblem p(firstStep(inst, shifted), lip, params);
  return p.maxViolation(shifted.head(3)) <= 1e-9;
}

StepSolve solveWithRecoveryUntimed(const MpcInstance& inst, const LipDiscrete& lip, const MpcParams& params,
                                   SolverKind kind, const SolveOptions& options,
                                   const Eigen::VectorXd& previous_shifted);

}  // namespace

StepSolve solveWithRecovery(const MpcInstance& inst, const LipDiscrete& lip, const MpcParams& params,
                            SolverKind kind, const SolveOptions& options, const Eigen::VectorXd& previous_shifted) {
  const auto t0 = std::chrono::steady_clock::now();
  StepSolve out = solveWithRecoveryUntimed(inst, lip, params, kind, options, previous_shifted);
  out.solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

namespace {

StepSolve solveWithRecoveryUntimed(const MpcInstance& own, const LipDiscrete& lip, const MpcParams& params,
                                   SolverKind kind, const SolveOptions& options,
                                   const Eigen::VectorXd& previous_shifted) {
  StepSolve out;
  // The retries keep what the step's safety needs: the keep-out ahead of the moving obstacles (MpcParams::
  // moving_lead) is dropped with the capture look-ahead. Copied only when there is one (every solve passes here).
  const bool lead = std::any_of(own.swept.begin(), own.swept.end(),
                                [](const SweptObstacle& s) { return s.ahead.squaredNorm() > 0; });
  MpcInstance bare;
  if (lead) {
    bare = own;
    for (SweptObstacle& s : bare.swept) s.ahead.setZero();
  }
  const MpcInstance& inst = lead ? bare : own;
  const MpcInstance* in_force = &own;
  MpcParams attempt = params;
  const Recovery order[] = {Recovery::None, Recovery::RaisedGamma, Recovery::RaisedGammaNoDeltaMin,
                             Recovery::LooserTravelBound};
  // The DCM rows stay in the retries while the DCM at x_init is inside H_i (their proof holds); after a push it can
  // be outside, where no foot brings it back in one step, and the retries are the paper's program.
  const bool dcm_inside = inst.polytope.margin(dcmOf(inst.x0, lip.omega)) >= params.dcm_margin;
  for (Recovery r : order) {
    if (r == Recovery::RaisedGamma) {
      attempt.gamma = attempt.gamma_nu = params.recovery_gamma;
      attempt.dcm_safety = params.dcm_safety && dcm_inside;
      attempt.capture_lookahead = 0;  // look-aheads past the horizon, not conditions of the planned steps' safety
    }
    if (r == Recovery::RaisedGammaNoDeltaMin) attempt.delta_min = 0;
    // (3) At least the capture step's travel: a robot moving faster than delta_max allows (a wide sway, a push)
    // cannot meet it, whatever the foot; the capture step (what follows when every retry fails) travels this far.
    if (r == Recovery::LooserTravelBound)
      attempt.delta_max = attempt.recovery_delta_max =
          std::max(params.recovery_delta_max, 1.01 * captureStepTravel(inst.x0, lip));
    if (r == Recovery::RaisedGamma) in_force = &inst;
    MpcProblem problem(*in_force, lip, attempt);
    bool warm = previous_shifted.size() == problem.numVars();
    out.solve = solveMpc(problem, warm ? previous_shifted : problem.nominalInputs(), kind, options);
    if (out.solve.ok()) {
      out.recovery = r;
      out.plan = out.solve.u;
      return out;
    }
  }
  // (ours) The first step alone, N = 1, first with the program's own settings, then with the loosest: the whole
  // N-step program can be infeasible while a first step that keeps every row (and so the whole step safe) exists;
  // the next step plans again. The own settings first: a one-step plan with the loosest travel bound runs at the
  // waypoint at up to 0.9 m/s, into states from which no next step is safe (measured).
  if (params.N > 1) {
    const MpcInstance first_inst = firstStep(inst, previous_shifted);
    for (const MpcParams* settings : {&params, static_cast<const MpcParams*>(&attempt)}) {
      MpcParams one = *settings;
      one.N = 1;
      one.dcm_safety = one.dcm_safety && dcm_inside;
      const MpcProblem problem(first_inst, lip, one);
      const Eigen::VectorXd warm = previous_shifted.size() >= 3 ? Eigen::VectorXd(previous_shifted.head(3))
                                                                 : problem.nominalInputs();
      const SolveResult first = solveMpc(problem, warm, kind, options);
      if (!first.ok()) continue;
      out.solve = first;
      out.recovery = Recovery::FirstStepOnly;
      out.plan = previous_shifted.size() == 3 * params.N ? previous_shifted
                                                         : MpcProblem(inst, lip, params).nominalInputs();
      out.plan.head(3) = first.u;
      return out;
    }
  }
  if (previous_shifted.size() == 3 * params.N && stillSafe(inst, lip, params, previous_shifted)) {
    out.recovery = Recovery::PreviousPlan;
    out.plan = previous_shifted;
    return out;
  }
  if (const std::optional<EscapeStep> escape = escapeStep(inst, lip, params)) {
    out.recovery = Recovery::EscapeStep;
    out.plan =
        previous_shifted.size() == 3 * params.N ? previous_shifted : MpcProblem(inst, lip, params).nominalInputs();
    out.plan.head(3) = escape->u;
    return out;
  }
  out.recovery = Recovery::Failed;
  return out;
}

}  // namespace

}  // namespace stride
