#include "planner/mpc/recovery.h"

#include <cmath>

namespace stride {

const char* toString(Recovery r) {
  switch (r) {
    case Recovery::None: return "none";
    case Recovery::RaisedGamma: return "raised_gamma";
    case Recovery::RaisedGammaNoDeltaMin: return "raised_gamma_delta_min_0";
    case Recovery::LooserTravelBound: return "looser_travel_bound";
    case Recovery::PreviousPlan: return "previous_plan";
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


bool stillSafe(const MpcInstance& inst, const LipDiscrete& lip, MpcParams params, const Eigen::VectorXd& shifted) {
  if (shifted.size() < 3) return false;
  params.N = 1;
  params.gamma = params.gamma_nu = 1;  // (9), (10) with gamma = 1: h(x_{k+1}) >= 0
  params.delta_min = 0;
  params.dcm_safety = false;
  MpcInstance one = inst;
  for (auto& traj : one.moving) traj.resize(2);
  for (auto& traj : one.moving_between) traj.resize(params.continuous_safety_samples);
  MpcProblem p(one, lip, params);
  return p.maxViolation(shifted.head(3)) <= 1e-9;
}

}  // namespace

StepSolve solveWithRecovery(const MpcInstance& inst, const LipDiscrete& lip, const MpcParams& params,
                            SolverKind kind, const SolveOptions& options, const Eigen::VectorXd& previous_shifted) {
  StepSolve out;
  MpcParams attempt = params;
  const Recovery order[] = {Recovery::None, Recovery::RaisedGamma, Recovery::RaisedGammaNoDeltaMin,
                             Recovery::LooserTravelBound};
  for (Recovery r : order) {
    if (r == Recovery::RaisedGamma) {
      attempt.gamma = attempt.gamma_nu = params.recovery_gamma;
      attempt.dcm_safety = false;  // after a push the DCM can be outside H_i: the retries are the paper's program
    }
    if (r == Recovery::RaisedGammaNoDeltaMin) attempt.delta_min = 0;
    if (r == Recovery::LooserTravelBound) attempt.delta_max = params.recovery_delta_max;
    MpcProblem problem(inst, lip, attempt);
    bool warm = previous_shifted.size() == problem.numVars();
    out.solve = solveMpc(problem, warm ? previous_shifted : problem.nominalInputs(), kind, options);
    out.solve_ms += out.solve.time_ms;
    if (out.solve.ok()) {
      out.recovery = r;
      out.plan = out.solve.u;
      return out;
    }
  }
  if (previous_shifted.size() == 3 * params.N && stillSafe(inst, lip, params, previous_shifted)) {
    out.recovery = Recovery::PreviousPlan;
    out.plan = previous_shifted;
    return out;
  }
  out.recovery = Recovery::Failed;
  return out;
}

}  // namespace stride
