#include "planner/mpc/corridor_mpc.h"

#include <algorithm>
#include <stdexcept>

namespace stride {

CorridorMpc::CorridorMpc(const Scene& scene, const Corridor& corridor, const SequentialMpcOptions& options)
    : scene_(scene), corridor_(corridor), opt_(options), lip_(discretize(options.lip)) {
  validate(opt_.mpc);
  if (corridor.empty()) throw std::invalid_argument("sequential MPC: the corridor is empty (no polytopes)");
  if (static_cast<int>(corridor.waypoints.size()) != corridor.size())
    throw std::invalid_argument("sequential MPC: the corridor needs one waypoint per polytope");
}

int CorridorMpc::advance(const Vec2& y) {
  while (i_ + 1 < corridor_.size()) {  // MPC(i+1) once C x is inside H_{i+1} (at least switchDepth() deep)
    if (corridor_.polytopes[i_ + 1].polytope.margin(y) < switchDepth(i_)) break;
    ++i_;
  }
  return i_;
}

double CorridorMpc::switchDepth(int i) const {
  if (opt_.switch_depth <= 0 || i + 1 >= corridor_.size()) return 0;
  const double w_depth = corridor_.polytopes[i + 1].polytope.margin(corridor_.waypoints[i]);
  return std::min(opt_.switch_depth, 0.5 * std::max(0.0, w_depth));
}

bool CorridorMpc::atGoal(const Vec2& y) const {
  return i_ == corridor_.size() - 1 && (y - goal()).norm() <= opt_.goal_tolerance;
}

CorridorMpc::Solve CorridorMpc::solve(const LipState& x, Foot placed, double t, bool new_step) {
  const Vec2 y = outputOf(x);
  advance(y);
  const double T = opt_.lip.T;
  Solve out;
  out.mpc_index = i_;
  MpcInstance& inst = out.instance;
  inst.x0 = x;
  inst.first_foot = placed;
  inst.polytope = corridor_.polytopes[i_].polytope;
  inst.waypoint = corridor_.waypoints[i_];
  const Vec2 to_w = inst.waypoint - y;
  if (opt_.waypoint_lead > 0 && to_w.norm() > opt_.waypoint_lead)
    inst.waypoint = y + to_w * (opt_.waypoint_lead / to_w.norm());
  const double r = scene_.robot_radius + opt_.moving_margin;
  for (const MovingObstacle& o : scene_.moving_obstacles) {
    if ((o.poseAt(t).center - y).norm() > opt_.mpc.moving_inclusion_distance) continue;
    std::vector<BarrierEllipse> traj;
    for (int q = 0; q <= opt_.mpc.N; ++q) traj.push_back(barrierAt(o, r, t + q * T));
    inst.moving.push_back(std::move(traj));
    const int S = opt_.mpc.continuous_safety_samples;
    if (S > 0) {
      std::vector<BarrierEllipse> mid;
      for (int q = 0; q < opt_.mpc.N; ++q)
        for (int s = 1; s <= S; ++s) mid.push_back(barrierAt(o, r, t + q * T + T * s / (S + 1)));
      inst.moving_between.push_back(std::move(mid));
    }
  }
  Eigen::VectorXd warm;
  if (previous_.size() > 0) warm = new_step ? shiftPlan(previous_, previous_theta_) : previous_;
  if (opt_.on_instance) opt_.on_instance(inst, warm);
  out.step = solveWithRecovery(inst, lip_, opt_.mpc, opt_.solver, opt_.solve, warm);
  if (out.step.recovery != Recovery::Failed) {
    previous_ = out.step.plan, previous_theta_ = x(4);
    prediction_ = predictedOutputs(lip_, x, out.step.plan);
    prediction_.insert(prediction_.begin(), outputOf(x));
  }
  return out;
}

}  // namespace stride
