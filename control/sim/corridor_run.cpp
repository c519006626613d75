#include "control/sim/corridor_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "planner/geometry/polygon.h"
#include "planner/mpc/safest_step.h"

namespace stride::control {

SequentialMpcOptions digitCorridorMpcOptions() {
  SequentialMpcOptions o;
  o.mpc.W1.tail<2>() *= 50;
  o.mpc.W2.tail<2>() *= 50;
  o.mpc.W3(1) *= 100;
  o.mpc.input_weights_in_heading_frame = true;  // the x 100 on the lateral foot offset, whatever the heading
  o.mpc.W1(2) *= 10;  // heading
  o.mpc.W2(2) *= 10;
  o.mpc.delta_max = 0.14;
  o.mpc.gamma = 0.15;  // the static faces' CBF rate: pushed runs touched the first passage's walls with 0.3
  o.mpc.recovery_delta_max = 0.14;  // no looser retry: measured, 0.2 and 0.315 m make Digit fall on fig7
  o.waypoint_lead = 1.0;
  o.switch_depth = 0.1;
  o.mpc.dcm_safety = true;  // the DCM 0.05 m inside H_i: the LIP path between step instants keeps off the faces
  o.mpc.dcm_margin = 0.05;
  // The moving barriers 0.2 m wider than the robot: one step of Digit's sway moves the COM up to |v| (1 - e^{-omega
  // T}) / omega ~ 0.2 m toward an obstacle (|v| up to 1 m/s at a step's end, measured), room that the escape step
  // may spend; 0.1 m cornered Digit on 3 of 42 crossing scenes (docs/RESULTS.md).
  o.moving_margin = 0.2;
  // x_des moving toward the waypoint at 0.3 m/s (the public Digit MPC's speed bound): with x_des at rest the x 50
  // velocity weights braked Digit to 0.4 of its plan's speed; 0.2 m/s reached as many crossing scenes, slower
  // (docs/control.md).
  o.mpc.desired_speed = 0.3;
  // A stop at the horizon's end clear of the moving obstacles for 4.2 s (12 T), not the LIP's 1.4: about the time
  // Digit needs at 0.3 m/s to leave a disc's track from its middle ((0.5 + 0.5 + 0.2) m / 0.3 m/s = 4 s), and Digit
  // starts each plan a step later than the LIP (x_init is predicted for the step end) (docs/RESULTS.md).
  o.mpc.capture_lookahead = 4.2;
  return o;
}

Scene planningScene(const Scene& scene, double safety_margin) {
  Scene s = scene;
  s.robot_radius += safety_margin;
  return s;
}

double runTimeLimit(const Corridor& corridor, const CorridorRunOptions& options) {
  if (options.time_limit > 0) return options.time_limit;
  double path = 0;
  for (size_t j = 1; j < corridor.seed_path.size(); ++j) path += (corridor.seed_path[j] - corridor.seed_path[j - 1]).norm();
  return 30 + 4 * path / 0.3;
}

const char* toString(RunOutcome o) {
  switch (o) {
    case RunOutcome::Reached: return "reached";
    case RunOutcome::Collided: return "collided";
    case RunOutcome::Fell: return "fell";
    case RunOutcome::Infeasible: return "infeasible";
    case RunOutcome::Timeout: return "timeout";
  }
  return "?";
}

namespace {

/// The stall rule of CorridorRunOptions: progress is MPC(i) advancing or the COM coming closer to w_{i+1}.
struct StallWatch {
  int index = -1;
  double best = 0, since = 0;
  bool stalled(const ReplanningMpc& mpc, const Vec2& y, double t, const CorridorRunOptions& o) {
    const Corridor& c = mpc.corridor();
    const double d = (c.waypoints[std::min<size_t>(mpc.index(), c.waypoints.size() - 1)] - y).norm();
    if (mpc.index() != index || d < best - o.stall_progress) {
      index = mpc.index();
      best = d;
      since = t;
      return false;
    }
    return t - since > o.stall_time;
  }
};

}  // namespace

CorridorRunResult runCorridor(const DigitModel& model, const Scene& start_scene, const Corridor& corridor,
                              const CorridorRunOptions& options, const RunObserver& observer, const SceneEdits& edits) {
  SequentialMpcOptions mpc_opt = options.mpc;
  mpc_opt.lip = options.walking.lip;
  if (!(options.safety_margin >= 0)) throw std::invalid_argument("safety_margin must be >= 0");
  Scene scene = start_scene;  // what the outcome is checked against; edits replace it
  Scene planning = planningScene(scene, options.safety_margin);
  ReplanningMpc mpc(planning, corridor, mpc_opt, mpc_opt.replan);
  const LipDiscrete lip = discretize(mpc_opt.lip);
  CorridorRunResult out;

  // The capture step: the foot at the LIP's capture point x + xd / omega, at least capture_min_lateral to its side.
  auto captureStep = [&](const LipState& x, Foot placed, double th) -> Eigen::Vector2d {
    const double w = mpc_opt.lip.omega();
    const Eigen::Vector2d fwd(std::cos(th), std::sin(th)), left(-std::sin(th), std::cos(th));
    const Eigen::Vector2d d(x(1) / w, x(3) / w);  // capture point minus COM
    double lat = d.dot(left);
    const double side = placed == Foot::Left ? 1 : -1;
    if (side * lat < options.capture_min_lateral) lat = side * options.capture_min_lateral;
    return d.dot(fwd) * fwd + lat * left;
  };
  // The footstep source: one MPC(i) solve from Digit's predicted x_init; the warm start shifts when a new step began.
  int last_step = -1, solved_step = -1, unsolved_run = 0;
  FootstepSource footsteps = [&](const LipState& x, Foot placed, int step, double t_init,
                                 double* ms) -> std::optional<Eigen::Vector3d> {
    if (step != last_step) {
      unsolved_run = solved_step == last_step || last_step < 0 ? 0 : unsolved_run + 1;
      last_step = step;
      mpc.check(x, t_init);  // re-plans (a new CorridorMpc, cold-started) if enabled and needed
    }
    const auto t0 = std::chrono::steady_clock::now();
    const CorridorMpc::Solve s = mpc.solve(x, placed, t_init, step != solved_step);
    *ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    out.mpc_index.push_back(s.mpc_index);
    out.recovery.push_back(static_cast<int>(s.step.recovery));
    if (s.step.recovery == Recovery::Failed) {
      const std::optional<SafestStep> safe =
          options.safest_step_fallback ? safestStep(x, placed, s.instance.polytope, lip, mpc_opt.mpc) : std::nullopt;
      if (!safe && !options.capture_step_fallback) return std::nullopt;
      const double th = x(4);
      Eigen::Vector2d u = captureStep(x, placed, th);
      if (safe) {
        ++out.safest_steps;
        u = options.capture_step_fallback
                ? towardSafety(x, u, *safe, options.safest_step_depth, s.instance.polytope, lip)
                : Eigen::Vector2d(safe->u.head<2>());
      } else {
        ++out.capture_steps;
      }
      return Eigen::Vector3d(x(0) + u.x(), x(2) + u.y(), th);
    }
    solved_step = step;
    return Eigen::Vector3d(x(0) + s.step.plan(0), x(2) + s.step.plan(1), x(4) + s.step.plan(2));
  };

  LipState x0;
  x0 << scene.start.x(), 0, scene.start.y(), 0, 0;
  const double yaw0 = desiredHeading(x0, corridor.waypoints.front());
  DigitSimulation sim(model, options.walking, options.sim, footsteps, scene.start.x(), scene.start.y(), yaw0);

  if (options.step_timing.enabled)
    sim.setStepTimer([&](const StepClock& c) {
      mpc.advance(c.x_nominal);  // the MPC(i) that will plan this step's landing
      const HPolytope& H = mpc.corridor().polytopes[mpc.index()].polytope;
      return latestSafeStepEnd(c.x_now, c.pivot, mpc_opt.lip.omega(), c.t_now, c.t_earliest, c.t_nominal, H,
                               options.step_timing.margin);
    });

  double limit = runTimeLimit(corridor, options);
  double stop_at = -1;
  std::string blocked;  // why the robot was stopped short of the goal
  const int torso = model.index().torso_body;
  const double dt = model.model()->opt.timestep;
  SampledPathClearance clearance;
  StallWatch stall;
  while (true) {
    if (std::optional<Scene> edited = edits ? edits() : std::nullopt) {
      edited->start = scene.start;
      scene = std::move(*edited);
      planning = planningScene(scene, options.safety_margin);
      const Vec2 com = sim.time() > 0 ? Vec2(sim.lastTick().com.x(), sim.lastTick().com.y()) : scene.start;
      if (mpc.sceneChanged(com, sim.time()).kind != ReplanKind::Failed && options.time_limit <= 0)
        limit = std::max(limit, sim.time() + runTimeLimit(mpc.corridor(), options));  // e.g. a goal farther away
      if (observer) observer(sim, mpc);  // the new corridor at once, also while a viewer holds the run paused
    }
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    for (const Push& p : options.pushes)
      if (sim.time() >= p.t && sim.time() < p.t + p.duration) f += p.force;
    for (int k = 0; k < 3; ++k) sim.mutableData()->xfrc_applied[6 * torso + k] = f(k);
    sim.step();
    const double t = sim.time();
    const Vec2 y(sim.lastTick().com.x(), sim.lastTick().com.y());
    // The COM of the state the physics step started from (MuJoCo's forward pass), at that state's time.
    const double* com = sim.data()->subtree_com + 3 * torso;
    clearance.add(scene, t - dt, Vec2(com[0], com[1]));
    if (observer) observer(sim, mpc);
    if (sim.fell()) {
      out.outcome = RunOutcome::Fell;
      out.reason = "fell at t = " + std::to_string(t) + " s";
      break;
    }
    if (clearance.clearance().entered()) {
      out.outcome = RunOutcome::Collided;
      out.reason = collisionReason(clearance.clearance());
      break;
    }
    if (unsolved_run >= options.infeasible_steps) {
      out.outcome = RunOutcome::Infeasible;
      out.reason = "no MPC(" + std::to_string(mpc.index()) + ") solution for " +
                   std::to_string(options.infeasible_steps) + " consecutive steps";
      break;
    }
    if (stop_at < 0 && out.stalls < options.max_stalls && stall.stalled(mpc, y, t, options)) {
      ++out.stalls;
      const ReplanEvent e = mpc.stalled(y, t, options.stall_min_overlap);
      stall = StallWatch{};
      if (e.kind == ReplanKind::Failed && e.no_path) {
        blocked = "blocked: stalled at t = " + std::to_string(t) + " s and no corridor to the goal from (" +
                  std::to_string(y.x()) + ", " + std::to_string(y.y()) + ") (" + e.reason + "); stopped there";
        sim.requestStop();
        stop_at = t;
      }
    }
    if (stop_at < 0 && mpc.atGoal(y)) {
      sim.requestStop();
      stop_at = t;
    }
    if (stop_at >= 0 && t >= stop_at + options.settle) {
      out.outcome = blocked.empty() ? RunOutcome::Reached : RunOutcome::Infeasible;
      out.reason = blocked;
      break;
    }
    if (t >= limit) {
      out.outcome = RunOutcome::Timeout;
      out.reason = "no goal after " + std::to_string(limit) + " s (MPC(" + std::to_string(mpc.index()) + "))";
      break;
    }
  }
  out.time = sim.time();
  out.clearance = clearance.clearance();
  out.steps = sim.controller().steps();
  out.metrics = sim.metrics();
  out.shortened_steps = out.metrics.shortened_steps;
  out.trace = sim.trace();
  out.replans = mpc.events();
  return out;
}

}  // namespace stride::control
