#include "loop/corridor_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "loop/safest_step.h"
#include "planner/geometry/polygon.h"

namespace stride::loop {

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
  // The path timing's schedule 1 m back at most (the LIP's 5 m): Digit steps back facing the way
  // (MpcInstance::facing), and turning round to walk further back took failed solves and capture steps. On the
  // 42 development crossing rooms, 20 capture steps and 3 stalls against 42 and 9 with none back (docs/RESULTS.md).
  o.timing.retreat = 1;
  // The path timing's walk rule (PathTimingOptions::walk_slack): Digit's slow lateral steps lose a dodge against a
  // disc that comes at the path's point as it gets there; on the 42 development crossing rooms with Theta*
  // corridors, 3 contacts and 42 capture steps without it, none and 5 with it (docs/RESULTS.md).
  o.timing.walk_slack = 0.5;
  return o;
}

CorridorRunOptions digitCorridorRunOptions() {
  CorridorRunOptions o;
  o.mpc = digitCorridorMpcOptions();
  return o;
}

double runTimeLimit(const Corridor& corridor, const CorridorRunOptions& options) {
  if (options.time_limit > 0) return options.time_limit;
  double path = 0;
  for (size_t j = 1; j < corridor.seed_path.size(); ++j)
    path += (corridor.seed_path[j] - corridor.seed_path[j - 1]).norm();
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

/// The stall rule of CorridorRunOptions: progress is MPC(i) advancing or the COM coming closer to w_{i+1}, or the
/// schedule holding the robot back.
struct StallWatch {
  int index = -1;
  double best = 0, since = 0;
  bool stalled(const ReplanningMpc& mpc, const Vec2& y, double t, const CorridorRunOptions& o) {
    const Corridor& c = mpc.corridor();
    const double d = (c.waypoints[std::min<size_t>(mpc.index(), c.waypoints.size() - 1)] - y).norm();
    // Waiting where the schedule waits (path_timing.h) is not a stall.
    if (mpc.holding() || mpc.index() != index || d < best - o.stall_progress) {
      index = mpc.index();
      best = d;
      since = t;
      return false;
    }
    return t - since > o.stall_time;
  }
};

/// The capture step: the placed foot at the LIP's capture point x + xd / omega (relative to the COM), at least
/// `min_lateral` to its side of the heading th.
Eigen::Vector2d captureStep(const LipState& x, Foot placed, double th, double omega, double min_lateral) {
  const Eigen::Vector2d fwd(std::cos(th), std::sin(th)), left(-std::sin(th), std::cos(th));
  const Eigen::Vector2d d(x(1) / omega, x(3) / omega);  // capture point minus COM
  double lat = d.dot(left);
  const double side = placed == Foot::Left ? 1 : -1;
  if (side * lat < min_lateral) lat = side * min_lateral;
  return d.dot(fwd) * fwd + lat * left;
}

/// One Digit run through a scene: what runCorridor's loop carries from one physics step to the next.
class CorridorRun {
 public:
  CorridorRun(const control::DigitModel& model, const Scene& scene, const Corridor& corridor,
              const CorridorRunOptions& options, const RunObserver& observer, const SceneEdits& edits,
              const PushRequests& push_requests, ProgressSink* progress);
  CorridorRunResult run();

 private:
  static SequentialMpcOptions mpcOptions(const CorridorRunOptions& o);
  std::optional<Eigen::Vector3d> footstep(const LipState& x, Foot placed, int step, double t_init, double* ms);
  std::optional<Eigen::Vector3d> fallbackStep(const LipState& x, Foot placed, const HPolytope& H);
  void applyEdits();
  void applyPushes();
  void watchProgress(double t, const Vec2& y);
  bool ended(double t);  // sets out_.outcome and out_.reason when the run is over

  const CorridorRunOptions& options_;
  const RunObserver& observer_;
  const SceneEdits& edits_;
  const PushRequests& push_requests_;
  ProgressSink* progress_;
  std::vector<Push> pushes_;  // scheduled and requested
  const SequentialMpcOptions mpc_opt_;
  const LipDiscrete lip_;
  Scene scene_;     // what the outcome is checked against; edits replace it
  ReplanningMpc mpc_;
  control::DigitSimulation sim_;
  CorridorRunResult out_;
  SampledPathClearance clearance_;
  StallWatch stall_;
  int last_step_ = -1, solved_step_ = -1, unsolved_run_ = 0;  // the footstep source's bookkeeping
  double limit_ = 0, stop_at_ = -1;
  std::string blocked_;  // why the robot was stopped short of the goal
};

SequentialMpcOptions CorridorRun::mpcOptions(const CorridorRunOptions& o) {
  if (!(o.mpc.pipeline.safety_margin >= 0)) throw std::invalid_argument("safety_margin must be >= 0");
  SequentialMpcOptions m = o.mpc;
  m.lip = o.walking.lip;
  return m;
}

CorridorRun::CorridorRun(const control::DigitModel& model, const Scene& scene, const Corridor& corridor,
                         const CorridorRunOptions& options, const RunObserver& observer, const SceneEdits& edits,
                         const PushRequests& push_requests, ProgressSink* progress)
    : options_(options),
      observer_(observer),
      edits_(edits),
      push_requests_(push_requests),
      progress_(progress),
      pushes_(options.pushes),
      mpc_opt_(mpcOptions(options)),
      lip_(discretize(mpc_opt_.lip)),
      scene_(scene),
      mpc_(scene_, corridor, mpc_opt_, mpc_opt_.replan),
      sim_(model, options.walking, options.sim,
           [this](const LipState& x, Foot placed, int step, double t_init, double* ms) {
             return footstep(x, placed, step, t_init, ms);
           },
           scene.start.x(), scene.start.y(),
           desiredHeading((LipState() << scene.start.x(), 0, scene.start.y(), 0, 0).finished(),
                          corridor.waypoints.front())),
      limit_(runTimeLimit(corridor, options)) {
  if (options.step_timing.enabled)
    sim_.setStepTimer([this](const control::StepClock& c) {
      mpc_.advance(c.x_nominal);  // the MPC(i) that will plan this step's landing
      const HPolytope& H = mpc_.corridor().polytopes[mpc_.index()].polytope;
      return latestSafeStepEnd(c.x_now, c.pivot, mpc_opt_.lip.omega(), c.t_now, c.t_earliest, c.t_nominal, H,
                               options_.step_timing.margin);
    });
}

// The footstep source: one MPC(i) solve from Digit's predicted x_init; the warm start shifts when a new step began.
std::optional<Eigen::Vector3d> CorridorRun::footstep(const LipState& x, Foot placed, int step, double t_init,
                                                     double* ms) {
  if (step != last_step_) {
    unsolved_run_ = solved_step_ == last_step_ || last_step_ < 0 ? 0 : unsolved_run_ + 1;
    last_step_ = step;
    mpc_.check(x, t_init);  // re-plans (a new CorridorMpc, cold-started) if enabled and needed
  }
  const auto t0 = std::chrono::steady_clock::now();
  const CorridorMpc::Solve s = mpc_.solve(x, placed, t_init, step != solved_step_);
  *ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  out_.mpc_index.push_back(s.mpc_index);
  out_.recovery.push_back(static_cast<int>(s.step.recovery));
  if (s.step.recovery == Recovery::Failed) return fallbackStep(x, placed, s.instance.polytope);
  solved_step_ = step;
  return Eigen::Vector3d(x(0) + s.step.plan(0), x(2) + s.step.plan(1), x(4) + s.step.plan(2));
}

// MPC(i) and its recovery failed: the capture step, moved toward the safest step if that is on.
std::optional<Eigen::Vector3d> CorridorRun::fallbackStep(const LipState& x, Foot placed, const HPolytope& H) {
  const std::optional<SafestStep> safe =
      options_.safest_step_fallback ? safestStep(x, placed, H, lip_, mpc_opt_.mpc) : std::nullopt;
  if (!safe && !options_.capture_step_fallback) return std::nullopt;
  const double th = x(4);
  Eigen::Vector2d u = captureStep(x, placed, th, mpc_opt_.lip.omega(), options_.capture_min_lateral);
  if (safe) {
    ++out_.safest_steps;
    u = options_.capture_step_fallback ? towardSafety(x, u, *safe, options_.safest_step_depth, H, lip_)
                                       : Eigen::Vector2d(safe->u.head<2>());
  } else {
    ++out_.capture_steps;
  }
  return Eigen::Vector3d(x(0) + u.x(), x(2) + u.y(), th);
}

void CorridorRun::applyEdits() {
  std::optional<Scene> edited = edits_ ? edits_() : std::nullopt;
  if (!edited) return;
  edited->start = scene_.start;
  scene_ = std::move(*edited);
  const Vec2 com = sim_.time() > 0 ? Vec2(sim_.lastTick().com.x(), sim_.lastTick().com.y()) : scene_.start;
  if (mpc_.sceneChanged(com, sim_.time()).kind != ReplanKind::Failed && options_.time_limit <= 0)
    limit_ = std::max(limit_, sim_.time() + runTimeLimit(mpc_.corridor(), options_));  // e.g. a goal farther away
  if (observer_) observer_(sim_, mpc_);  // the new corridor at once, also while a viewer holds the run paused
}

void CorridorRun::applyPushes() {
  if (push_requests_)
    for (Push p : push_requests_(sim_.time())) p.t = sim_.time(), pushes_.push_back(p);
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  for (const Push& p : pushes_)
    if (sim_.time() >= p.t && sim_.time() < p.t + p.duration) f += p.force;
  const int torso = sim_.model().index().torso_body;
  for (int k = 0; k < 3; ++k) sim_.mutableData()->xfrc_applied[6 * torso + k] = f(k);
}

// Stalls (re-planned; a blocked way stops the robot) and the goal (stops it).
void CorridorRun::watchProgress(double t, const Vec2& y) {
  if (stop_at_ < 0 && out_.stalls < options_.max_stalls && stall_.stalled(mpc_, y, t, options_)) {
    ++out_.stalls;
    const ReplanEvent e = mpc_.stalled(y, t, options_.stall_min_overlap);
    stall_ = StallWatch{};
    if (e.kind == ReplanKind::Failed && e.no_path) {
      blocked_ = "blocked: stalled at t = " + std::to_string(t) + " s and no corridor to the goal from (" +
                 std::to_string(y.x()) + ", " + std::to_string(y.y()) + ") (" + e.reason + "); stopped there";
      sim_.requestStop();
      stop_at_ = t;
    }
  }
  if (stop_at_ < 0 && mpc_.atGoal(y)) {
    sim_.requestStop();
    stop_at_ = t;
  }
}

bool CorridorRun::ended(double t) {
  if (sim_.fell()) {
    out_.outcome = RunOutcome::Fell;
    out_.reason = "fell at t = " + std::to_string(t) + " s";
  } else if (clearance_.clearance().entered()) {
    out_.outcome = RunOutcome::Collided;
    out_.reason = collisionReason(clearance_.clearance());
  } else if (unsolved_run_ >= options_.infeasible_steps) {
    out_.outcome = RunOutcome::Infeasible;
    out_.reason = "no MPC(" + std::to_string(mpc_.index()) + ") solution for " +
                  std::to_string(options_.infeasible_steps) + " consecutive steps";
  } else {
    return false;
  }
  return true;
}

CorridorRunResult CorridorRun::run() {
  const int torso = sim_.model().index().torso_body;
  const double dt = sim_.model().model()->opt.timestep;
  while (true) {
    applyEdits();
    applyPushes();
    sim_.step();
    const double t = sim_.time();
    const Vec2 y(sim_.lastTick().com.x(), sim_.lastTick().com.y());
    // The COM of the state the physics step started from (MuJoCo's forward pass), at that state's time.
    const double* com = sim_.data()->subtree_com + 3 * torso;
    clearance_.add(scene_, t - dt, Vec2(com[0], com[1]));
    if (observer_) observer_(sim_, mpc_);
    reportProgress(progress_, "run (digit): simulated s", t, std::ceil(limit_));
    if (ended(t)) break;
    watchProgress(t, y);
    if (stop_at_ >= 0 && t >= stop_at_ + options_.settle) {
      out_.outcome = blocked_.empty() ? RunOutcome::Reached : RunOutcome::Infeasible;
      out_.reason = blocked_;
      break;
    }
    if (t >= limit_) {
      out_.outcome = RunOutcome::Timeout;
      out_.reason = "no goal after " + std::to_string(limit_) + " s (MPC(" + std::to_string(mpc_.index()) + "))" +
                    mpc_.unscheduledNote();
      break;
    }
  }
  out_.time = sim_.time();
  out_.clearance = clearance_.clearance();
  out_.steps = sim_.controller().steps();
  out_.metrics = sim_.metrics();
  out_.shortened_steps = out_.metrics.shortened_steps;
  out_.trace = sim_.trace();
  out_.replans = mpc_.events();
  std::stable_sort(pushes_.begin(), pushes_.end(), [](const Push& a, const Push& b) { return a.t < b.t; });
  for (const Push& p : pushes_)
    if (p.t < out_.time) out_.pushes.push_back(p);
  return std::move(out_);
}

}  // namespace

CorridorRunResult runCorridor(const control::DigitModel& model, const Scene& scene, const Corridor& corridor,
                              const CorridorRunOptions& options, const RunObserver& observer, const SceneEdits& edits,
                              const PushRequests& push_requests, ProgressSink* progress) {
  CorridorRun run(model, scene, corridor, options, observer, edits, push_requests, progress);
  return run.run();
}

}  // namespace stride::loop
