#include "planner/mpc/corridor_mpc.h"

#include "planner/geometry/chebyshev.h"

#include <algorithm>
#include <stdexcept>

namespace stride {
namespace {

/// Whether the obstacle's centre comes within `d` of y during the horizon (its pieces are segments).
bool withinInclusionDistance(const std::vector<SweptObstacle>& pieces, const Vec2& y, double d) {
  for (const SweptObstacle& p : pieces) {
    const Vec2 e = p.c1 - p.c0;
    const double u = e.squaredNorm() > 0 ? std::clamp((y - p.c0).dot(e) / e.squaredNorm(), 0.0, 1.0) : 0.0;
    if ((p.c0 + u * e - y).norm() <= d) return true;
  }
  return false;
}

double timingRadius(const Scene& scene, const SequentialMpcOptions& o) {
  return scene.robot_radius + o.pipeline.safety_margin;
}

/// PathTimingOptions::speed, or its fraction of the cruise speed.
double timingSpeed(const SequentialMpcOptions& o) {
  if (o.timing.speed > 0) return o.timing.speed;
  const double cruise = o.mpc.desired_speed > 0 ? o.mpc.desired_speed : o.mpc.delta_max / o.lip.T;
  return o.timing.speed_fraction * cruise;
}

}  // namespace

CorridorMpc::CorridorMpc(const Scene& scene, const Corridor& corridor, const SequentialMpcOptions& options)
    : scene_(scene), corridor_(corridor), opt_(options), lip_(discretize(options.lip)) {
  validate(opt_.mpc);
  if (corridor.empty()) throw std::invalid_argument("sequential MPC: the corridor is empty (no polytopes)");
  if (static_cast<int>(corridor.waypoints.size()) != corridor.size())
    throw std::invalid_argument("sequential MPC: the corridor needs one waypoint per polytope");
  for (int i = 0; i + 1 < corridor.size(); ++i) {
    const bool known = static_cast<int>(corridor.overlap_radius.size()) == corridor.size() - 1;
    const auto ball =
        known ? std::nullopt : chebyshevBall(corridor.polytopes[i].polytope, corridor.polytopes[i + 1].polytope);
    overlap_.push_back(known ? corridor.overlap_radius[i] : ball ? ball->radius : 0.0);
  }
}

int CorridorMpc::advance(const LipState& x) {
  const Vec2 y = outputOf(x), xi = dcmOf(x, lip_.omega);
  while (i_ + 1 < corridor_.size()) {  // MPC(i+1) once C x is inside H_{i+1} (at least switchDepth() deep)
    const HPolytope& next = corridor_.polytopes[i_ + 1].polytope;
    if (next.margin(y) < switchDepth(i_)) break;
    // With the DCM rows, also the DCM (their proof starts from it), except before an overlap too thin for it.
    if (opt_.mpc.dcm_safety && overlap_[i_] >= opt_.mpc.dcm_min_overlap && next.margin(xi) < opt_.mpc.dcm_margin) break;
    ++i_;
  }
  return i_;
}

double CorridorMpc::switchDepth(int i) const {
  if (opt_.switch_depth <= 0 || i + 1 >= corridor_.size()) return 0;
  const double w_depth = corridor_.polytopes[i + 1].polytope.margin(corridor_.waypoints[i]);
  return std::min(opt_.switch_depth, 0.5 * std::max(0.0, w_depth));
}

namespace {

/// Where the pursuit comes back within kLoopGap of where it was at least kLoopLength before (toward a waypoint
/// behind an overlap's far side, then back), the robot, which switches when its own state allows, does not walk
/// the loop: the path is cut back to that point.
void cutLoop(std::vector<Vec2>& path, std::vector<const HPolytope*>& passages, const Vec2& p) {
  constexpr double kLoopGap = 0.5, kLoopLength = 2.0, kStep = 0.05;  // m
  const int skip = static_cast<int>(kLoopLength / kStep);
  for (int j = 0; j + skip < static_cast<int>(path.size()); ++j)
    if ((path[j] - p).norm() < kLoopGap) {
      path.resize(j + 1);
      passages.resize(j);
      return;
    }
}

}  // namespace

SchedulePath CorridorMpc::pursuitPath(const Vec2& y) const {
  constexpr double kStep = 0.05;  // m
  std::vector<Vec2> path{y};
  std::vector<const HPolytope*> passages;  // per segment: the H_i it runs in
  Vec2 p = y;
  int i = i_;
  double walked = 0, bound = (corridor_.waypoints[i] - y).norm();
  for (size_t k = i + 1; k < corridor_.waypoints.size(); ++k)
    bound += (corridor_.waypoints[k] - corridor_.waypoints[k - 1]).norm();
  while (walked <= 2 * bound + 1) {  // the pursuit is never longer than the waypoints' polyline
    while (i + 1 < corridor_.size() && corridor_.polytopes[i + 1].polytope.margin(p) >= switchDepth(i)) ++i;
    const Vec2 to = corridor_.waypoints[i] - p;
    const bool last = to.norm() <= kStep;
    p = last ? corridor_.waypoints[i] : Vec2(p + to * (kStep / to.norm()));
    walked += kStep;
    cutLoop(path, passages, p);
    path.push_back(p);
    passages.push_back(&corridor_.polytopes[i].polytope);  // MPC(i) keeps the robot in H_i on this step
    if (last && ++i >= corridor_.size()) break;  // w_{i+1} is in H_{i+1}, at least switchDepth(i) deep
  }
  return SchedulePath(std::move(path), std::move(passages));
}

bool CorridorMpc::atGoal(const Vec2& y) const {
  return i_ == corridor_.size() - 1 && (y - goal()).norm() <= opt_.goal_tolerance;
}

CorridorMpc::Solve CorridorMpc::solve(const LipState& x, Foot placed, double t, bool new_step) {
  const Vec2 y = outputOf(x);
  advance(x);
  const double T = opt_.lip.T;
  Solve out;
  out.mpc_index = i_;
  MpcInstance& inst = out.instance;
  inst.x0 = x;
  inst.first_foot = placed;
  inst.polytope = corridor_.polytopes[i_].polytope;
  if (i_ > 0) inst.previous_polytope = corridor_.polytopes[i_ - 1].polytope;
  if (i_ + 1 < corridor_.size()) inst.next_polytope = corridor_.polytopes[i_ + 1].polytope;
  inst.waypoint = corridor_.waypoints[i_];
  if (opt_.timing.enabled && !scene_.moving_obstacles.empty()) {  // nothing to time without moving obstacles
    if (!timing_) timing_.emplace(scene_, pursuitPath(y), timingRadius(scene_, opt_), timingSpeed(opt_), opt_.timing);
    const PathTiming::Target target = timing_->waypoint(y, t, inst.waypoint);
    inst.waypoint = target.waypoint, inst.facing = target.facing;
  }
  const Vec2 to_w = inst.waypoint - y;
  if (opt_.waypoint_lead > 0 && to_w.norm() > opt_.waypoint_lead)
    inst.waypoint = y + to_w * (opt_.waypoint_lead / to_w.norm());
  inst.moving_margin = opt_.moving_margin;
  const double r = scene_.robot_radius + opt_.pipeline.safety_margin + opt_.moving_margin;  // (10)-(11)
  const bool swept = opt_.mpc.moving_barriers == MovingBarriers::Swept;
  for (size_t j = 0; j < scene_.moving_obstacles.size(); ++j) {
    const MovingObstacle& o = scene_.moving_obstacles[j];
    const std::vector<SweptObstacle> pieces =
        sweptObstacles(o, static_cast<int>(j), r, t, T, opt_.mpc.N, opt_.mpc.capture_lookahead, opt_.mpc.moving_lead);
    if (!withinInclusionDistance(pieces, y, opt_.mpc.moving_inclusion_distance)) continue;
    if (swept) {
      inst.swept.insert(inst.swept.end(), pieces.begin(), pieces.end());
    } else {
      std::vector<BarrierEllipse> traj;
      for (int q = 0; q <= opt_.mpc.N; ++q) traj.push_back(barrierAt(o, r, t + q * T));
      inst.moving.push_back(std::move(traj));
    }
  }
  Eigen::VectorXd warm;
  if (previous_.size() > 0) warm = new_step ? shiftPlan(previous_, previous_theta_) : previous_;
  inst.linearization = warm;
  if (opt_.on_instance) opt_.on_instance(inst, warm);
  MpcParams params = opt_.mpc;
  if (params.dcm_safety && i_ + 1 < corridor_.size() && overlap_[i_] < params.dcm_min_overlap)
    params.dcm_safety = false;
  out.step = solveWithRecovery(inst, lip_, params, opt_.solver, opt_.solve, warm);
  if (out.step.recovery != Recovery::Failed) {
    previous_ = out.step.plan, previous_theta_ = x(4);
    prediction_ = predictedOutputs(lip_, x, out.step.plan);
    prediction_.insert(prediction_.begin(), outputOf(x));
  }
  return out;
}

}  // namespace stride
