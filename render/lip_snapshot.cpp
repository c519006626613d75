#include "render/lip_snapshot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "planner/lip/lip_model.h"

namespace stride::render {

double planDuration(const PlanResult& plan, const LipParams& lip) { return plan.steps.size() * lip.T; }

FrameSnapshot lipSnapshot(const Scene& scene, const Corridor& corridor, const PlanResult& plan,
                          const SequentialMpcOptions& options, double t) {
  FrameSnapshot snap;
  snap.t = t;
  const double T = options.lip.T;
  if (plan.steps.empty()) {
    snap.com = scene.start;
    return snap;
  }
  const int n = static_cast<int>(plan.steps.size());
  const int k = std::clamp(static_cast<int>(std::floor(t / T)), 0, n - 1);
  const double tau = std::clamp(t - k * T, 0.0, T);
  const PlanStep& st = plan.steps[k];
  const LipState x = lipStateAt(options.lip, st.x, st.u, tau);
  snap.com = outputOf(x);
  snap.has_stance = true;
  snap.stance_foot = Vec2(st.foot(0), st.foot(1));
  for (int j = 0; j <= k; ++j) {
    const PlanStep& s = plan.steps[j];
    snap.footsteps.push_back({Vec2(s.foot(0), s.foot(1)), s.foot(2), s.side == Foot::Left});
    snap.executed_path.push_back(outputOf(s.x));
  }
  snap.executed_path.push_back(snap.com);
  // The LIP is its own reference: its tracking error is zero (the Digit runs fill this chart).
  for (int j = 0; j <= k; ++j) {
    snap.tracking_error_t.push_back(static_cast<float>(j * T));
    snap.tracking_error.push_back(0.0f);
  }
  // The running MPC's prediction over its horizon, from the step's start.
  snap.predicted_path.push_back(outputOf(st.x));
  for (const Vec2& p : st.predicted) snap.predicted_path.push_back(p);
  for (const auto& m : scene.moving_obstacles) {
    std::vector<Vec2> pred;
    for (int j = 1; j <= options.mpc.N; ++j) pred.push_back(m.poseAt((k + j) * T).center);
    snap.moving_predictions.push_back(pred);
  }
  snap.active_polytope = st.mpc_index;
  char buf[64];
  snap.hud_left = {"time", "step", "MPC", "solve", "solver", "status"};
  std::snprintf(buf, sizeof buf, "%.2f s", t);
  snap.hud_right.push_back(buf);
  snap.hud_right.push_back(std::to_string(k) + " / " + std::to_string(n));
  snap.hud_right.push_back(std::to_string(st.mpc_index) + " of " + std::to_string(corridor.size()));
  std::snprintf(buf, sizeof buf, "%.3f ms", st.solve_ms);
  snap.hud_right.push_back(buf);
  snap.hud_right.push_back(toString(st.solver_status));
  snap.hud_right.push_back(k == n - 1 || t >= n * T ? toString(plan.status) : "running");
  return snap;
}

}  // namespace stride::render
