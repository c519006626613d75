#include "planner/mpc/sequential_mpc.h"

#include "planner/mpc/replanning.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace stride {

const char* toString(PlanStatus s) {
  switch (s) {
    case PlanStatus::Reached: return "reached";
    case PlanStatus::Collided: return "collided";
    case PlanStatus::Stuck: return "stuck";
    case PlanStatus::Infeasible: return "infeasible";
  }
  return "stuck";
}

BetweenStepViolations checkBetweenSteps(const Scene& scene, const Corridor& corridor, const PlanResult& plan,
                                        const LipParams& lip, int samples_per_step) {
  BetweenStepViolations v;
  for (const PlanStep& st : plan.steps) {
    if (st.recovery == Recovery::Failed) continue;  // the step the run stopped at is never walked
    for (int q = 1; q < samples_per_step; ++q) {
      double tau = lip.T * q / samples_per_step;
      Vec2 y = outputOf(lipStateAt(lip, st.x, st.u, tau));
      ++v.samples;
      if (containingPolytope(corridor, y) < 0) ++v.outside_corridor;
      bool inside = false;
      for (const MovingObstacle& o : scene.moving_obstacles) {
        double h = barrierValue(barrierAt(o, scene.robot_radius, st.t + tau), y);
        v.min_moving_barrier = std::min(v.min_moving_barrier, h);
        inside = inside || h < 0;
      }
      v.inside_moving += inside;
    }
  }
  return v;
}

std::vector<Vec2> predictedOutputs(const LipDiscrete& lip, const LipState& x, const Eigen::VectorXd& plan) {
  std::vector<Vec2> out;
  LipState xp = x;
  for (int q = 0; q + 2 < static_cast<int>(plan.size()); q += 3) {
    xp = lip.A * xp + lip.B * plan.segment<3>(q);  // (3) over the horizon
    out.push_back(outputOf(xp));
  }
  return out;
}

int containingPolytope(const Corridor& c, const Vec2& y) {
  for (int i = 0; i < c.size(); ++i)
    if (c.polytopes[i].polytope.contains(y, 1e-9)) return i;
  return -1;
}

PlanResult runSequentialMpc(const Scene& scene, const Corridor& corridor, const SequentialMpcOptions& opt) {
  LipState x0;
  x0 << scene.start.x(), 0, scene.start.y(), 0, 0;
  // heading to w_1; a corridor without waypoints is refused by runSequentialMpcFrom
  if (!corridor.waypoints.empty()) x0(4) = desiredHeading(x0, corridor.waypoints[0]);
  return runSequentialMpcFrom(scene, corridor, opt, x0, 0, opt.first_foot);
}

PlanResult runSequentialMpcFrom(const Scene& scene, const Corridor& corridor, const SequentialMpcOptions& opt,
                                const LipState& x0, int k0, Foot first) {
  if (k0 < 0) throw std::invalid_argument("sequential MPC: the first step number must be >= 0");
  ReplanningMpc mpc(scene, corridor, opt, opt.replan);
  const LipDiscrete lip = discretize(opt.lip);
  const double T = opt.lip.T;
  const Vec2 goal = mpc.goal();

  double path_length = 0;
  for (size_t j = 1; j < corridor.seed_path.size(); ++j)
    path_length += (corridor.seed_path[j] - corridor.seed_path[j - 1]).norm();
  path_length = std::max(path_length, (goal - outputOf(x0)).norm());
  const int max_steps = opt.max_steps > 0 ? opt.max_steps : static_cast<int>(3 * path_length / opt.mpc.delta_max) + 200;

  PlanResult out;
  LipState x = x0;
  Foot foot = first;
  double best = 1e300;
  int best_k = k0, best_i = 0;
  out.status = PlanStatus::Stuck;
  out.reason = "step bound reached";
  for (int k = k0; k < k0 + max_steps; ++k) {
    const Vec2 y = outputOf(x);
    if (auto e = mpc.check(y, k * T); e && e->kind != ReplanKind::Failed) best = 1e300;  // a new chain
    const int i = mpc.advance(y);  // MPC(i) -> MPC(i+1)
    if (mpc.atGoal(y)) {
      out.status = PlanStatus::Reached;
      out.reason.clear();
      break;
    }
    double dist = (y - mpc.corridor().waypoints[i]).norm();
    if (i != best_i || dist < best - 0.05) best = dist, best_k = k, best_i = i;
    if (k - best_k > opt.stuck_steps) {
      out.status = PlanStatus::Stuck;
      out.reason = "no progress toward waypoint " + std::to_string(i + 1) + " for " + std::to_string(opt.stuck_steps) +
                   " steps";
      break;
    }
    const double t = k * T;
    const CorridorMpc::Solve cs = mpc.solve(x, foot, t, true);
    const StepSolve& s = cs.step;
    PlanStep st;
    st.k = k;
    st.t = t;
    st.x = x;
    st.side = foot;
    st.mpc_index = i;
    st.solve_ms = s.solve_ms;
    st.solver_status = s.solve.status;
    st.recovery = s.recovery;
    st.iterations = s.solve.iterations;
    if (s.recovery == Recovery::Failed) {
      st.u.setZero();
      st.foot << y.x(), y.y(), x(4);
      out.steps.push_back(st);
      out.status = PlanStatus::Infeasible;
      out.reason = std::string("MPC(") + std::to_string(i) + ") infeasible at step " + std::to_string(k) +
                   " and no recovery applied (last solver status " + toString(s.solve.status) + ")";
      break;
    }
    st.u = s.plan.head<3>();
    st.foot << y.x() + st.u(0), y.y() + st.u(1), x(4) + st.u(2);
    st.predicted = predictedOutputs(lip, x, s.plan);
    out.steps.push_back(st);
    LipState next = lip.A * x + lip.B * st.u;  // (3)
    out.distance += (outputOf(next) - y).norm();
    x = next;
    foot = other(foot);
    if (opt.disturb) opt.disturb(k + 1, x);
    // Safety at the step instant (k+1) T: the disc clear of every static obstacle and the output outside every
    // inflated moving ellipse; without re-planning also inside the corridor's union (obstacle-free by
    // construction: the paper's guarantee).
    const Vec2 yn = outputOf(x);
    if (int j = touchedObstacle(scene, yn); j >= 0) {
      out.status = PlanStatus::Collided;
      out.reason = "the robot disc touched static obstacle " + std::to_string(j) + " at step " + std::to_string(k + 1);
      break;
    }
    if (!opt.replan.enabled && containingPolytope(mpc.corridor(), yn) < 0) {
      out.status = PlanStatus::Collided;
      out.reason = "left the corridor at step " + std::to_string(k + 1);
      break;
    }
    bool hit = false;
    for (const MovingObstacle& o : scene.moving_obstacles)
      if (barrierValue(barrierAt(o, scene.robot_radius, (k + 1) * T), yn) < 0) hit = true;
    if (hit) {
      out.status = PlanStatus::Collided;
      out.reason = "inside an inflated moving obstacle at step " + std::to_string(k + 1);
      break;
    }
  }
  out.final_state = x;
  out.replans = mpc.events();
  out.final_corridor = mpc.corridor();
  return out;
}

}  // namespace stride
