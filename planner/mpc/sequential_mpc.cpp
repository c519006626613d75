#include "planner/mpc/sequential_mpc.h"

#include "planner/mpc/replanning.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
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

std::string collisionReason(const PathClearance& c) {
  const bool moving = c.moving.value < c.statics.value;
  const Clearance& e = moving ? c.moving : c.statics;
  char buf[160];
  std::snprintf(buf, sizeof buf, "the robot disc entered %s obstacle %d at t = %.3f s (%.1f mm deep)",
                moving ? "moving" : "static", e.obstacle, e.t, -1000 * e.value);
  return buf;
}

std::string movingObstacleNote(const Scene& scene, const Vec2& y, const Vec2& goal, double t) {
  int nearest = -1;
  double clearance = 1.0;  // m: only an obstacle this close is named
  for (int j = 0; j < static_cast<int>(scene.moving_obstacles.size()); ++j)
    if (const double c = movingClearance(scene, j, y, t); c < clearance) clearance = c, nearest = j;
  std::string note;
  char buf[160];
  if (nearest >= 0) {
    std::snprintf(buf, sizeof buf, "; moving obstacle %d is %.3f m from the robot's disc at t = %.2f s", nearest,
                  clearance, t);
    note += buf;
  }
  for (int j = 0; j < static_cast<int>(scene.moving_obstacles.size()); ++j)
    if (movingClearance(scene, j, goal, t) < 0) {
      std::snprintf(buf, sizeof buf, "; moving obstacle %d covers the goal at t = %.2f s", j, t);
      note += buf;
    }
  return note;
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

namespace {

/// The step bound: options.max_steps, or 3 x (seed path length, at least |goal - C x0|) / delta_max + 200.
int stepBound(const Corridor& corridor, const SequentialMpcOptions& opt, const Vec2& from, const Vec2& goal) {
  if (opt.max_steps > 0) return opt.max_steps;
  double path_length = 0;
  for (size_t j = 1; j < corridor.seed_path.size(); ++j)
    path_length += (corridor.seed_path[j] - corridor.seed_path[j - 1]).norm();
  path_length = std::max(path_length, (goal - from).norm());
  return static_cast<int>(3 * path_length / opt.mpc.delta_max) + 200;
}

/// "Stuck": no 0.05 m of progress toward the waypoint of MPC(i) within stuck_steps steps (a new MPC(i) or a
/// re-planned chain starts over).
class ProgressWatch {
 public:
  ProgressWatch(int k0, int steps) : best_k_(k0), steps_(steps) {}
  void restart() { best_ = 1e300; }
  /// False when stuck at step k with the output `dist` from the waypoint of MPC(i).
  /// `holding`: the schedule (path_timing.h) makes the robot wait, which is not being stuck.
  bool progressing(int k, int i, double dist, bool holding) {
    if (holding || i != best_i_ || dist < best_ - 0.05) best_ = dist, best_k_ = k, best_i_ = i;
    return k - best_k_ <= steps_;
  }

 private:
  double best_ = 1e300;
  int best_k_, best_i_ = 0, steps_;
};

/// The step record of a solve at step k from x (the foot `foot`, MPC(i)).
PlanStep stepRecord(int k, double t, const LipState& x, Foot foot, int i, const StepSolve& s, const LipDiscrete& lip) {
  PlanStep st;
  st.k = k, st.t = t, st.x = x, st.side = foot, st.mpc_index = i;
  st.solve_ms = s.solve_ms;
  st.solver_status = s.solve.status;
  st.recovery = s.recovery;
  st.iterations = s.solve.iterations;
  const Vec2 y = outputOf(x);
  if (s.recovery == Recovery::Failed) {
    st.u.setZero();
    st.foot << y.x(), y.y(), x(4);
    return st;
  }
  st.u = s.plan.head<3>();
  st.foot << y.x() + st.u(0), y.y() + st.u(1), x(4) + st.u(2);
  st.predicted = predictedOutputs(lip, x, s.plan);
  return st;
}

}  // namespace

PlanResult runSequentialMpcFrom(const Scene& scene, const Corridor& corridor, const SequentialMpcOptions& opt,
                                const LipState& x0, int k0, Foot first) {
  if (k0 < 0) throw std::invalid_argument("sequential MPC: the first step number must be >= 0");
  ReplanningMpc mpc(scene, corridor, opt, opt.replan);
  const LipDiscrete lip = discretize(opt.lip);
  const double T = opt.lip.T;
  const Vec2 goal = mpc.goal();
  const int max_steps = stepBound(corridor, opt, outputOf(x0), goal);
  PlanResult out;
  LipState x = x0;
  Foot foot = first;
  ProgressWatch watch(k0, opt.stuck_steps);
  out.status = PlanStatus::Stuck;
  out.reason = "step bound reached";
  for (int k = k0; k < k0 + max_steps; ++k) {
    const Vec2 y = outputOf(x);
    if (auto e = mpc.check(x, k * T); e && e->kind != ReplanKind::Failed) watch.restart();  // a new chain
    const int i = mpc.advance(x);  // MPC(i) -> MPC(i+1)
    if (mpc.atGoal(y)) {
      out.status = PlanStatus::Reached;
      out.reason.clear();
      break;
    }
    if (!watch.progressing(k, i, (y - mpc.corridor().waypoints[i]).norm(), mpc.holding())) {
      out.status = PlanStatus::Stuck;
      out.reason = "no progress toward waypoint " + std::to_string(i + 1) + " for " + std::to_string(opt.stuck_steps) +
                   " steps";
      break;
    }
    const double t = k * T;
    CorridorMpc::Solve cs = mpc.solve(x, foot, t, true);
    // Standing at the start either foot can step first: when the first foot's program has no solution (e.g. the
    // start close to a face the first sway would cross), the other foot steps first.
    if (k == k0 && k0 == 0 && cs.step.recovery == Recovery::Failed) {
      CorridorMpc::Solve other_first = mpc.solve(x, other(foot), t, true);
      if (other_first.step.recovery != Recovery::Failed) cs = std::move(other_first), foot = other(foot);
    }
    const PlanStep st = stepRecord(k, t, x, foot, i, cs.step, lip);
    out.steps.push_back(st);
    if (cs.step.recovery == Recovery::Failed) {
      out.status = PlanStatus::Infeasible;
      out.reason = std::string("MPC(") + std::to_string(i) + ") infeasible at step " + std::to_string(k) +
                   " and no recovery applied (last solver status " + toString(cs.step.solve.status) + ")";
      break;
    }
    x = lip.A * x + lip.B * st.u;  // (3)
    out.distance += (outputOf(x) - y).norm();
    foot = other(foot);
    if (opt.disturb) opt.disturb(k + 1, x);
    // Safety along the whole step, [k T, (k+1) T], the continuous path of (1); without re-planning also the
    // output inside the corridor's union at the step instant (obstacle-free by construction: the paper's guarantee).
    addStepClearance(scene, opt.lip, st.x, st.u, t, T, &out.clearance);
    if (out.clearance.entered()) {
      out.status = PlanStatus::Collided;
      out.reason = collisionReason(out.clearance);
      break;
    }
    if (!opt.replan.enabled && containingPolytope(mpc.corridor(), outputOf(x)) < 0) {
      out.status = PlanStatus::Collided;
      out.reason = "left the corridor at step " + std::to_string(k + 1);
      break;
    }
  }
  if (out.status == PlanStatus::Stuck || out.status == PlanStatus::Infeasible) {
    const bool last_walked = out.steps.empty() || out.steps.back().recovery != Recovery::Failed;
    const int walked = static_cast<int>(out.steps.size()) - (last_walked ? 0 : 1);
    out.reason += movingObstacleNote(scene, outputOf(x), goal, (k0 + walked) * T) + mpc.unscheduledNote();
  }
  out.final_state = x;
  out.replans = mpc.events();
  out.final_corridor = mpc.corridor();
  return out;
}

}  // namespace stride
