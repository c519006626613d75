#pragma once
// Digit through a scene (paper Sec. V): the sequential MPC on the safe corridor (planner/mpc/corridor_mpc.h) is
// the footstep source of the Digit simulation; every physics step checks the outcome: the robot's disc (radius of
// the scene, around the COM) against the true static obstacles and the moving ellipses at the current time, and
// along the chord to the next physics step (planner/mpc/path_clearance.h), falls, and the goal. Moving obstacles
// follow their known trajectories in scene time (= simulation time). Beyond the paper, the corridor can be
// re-planned during the run (planner/mpc/replanning.h): when the COM leaves H_i (SequentialMpcOptions::replan) and
// when the scene is edited (SceneEdits, the GUI).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "control/sim/digit_simulation.h"
#include "loop/step_timing.h"
#include "planner/core/progress_sink.h"
#include "planner/corridor/corridor.h"
#include "planner/mpc/corridor_mpc.h"
#include "planner/mpc/path_clearance.h"
#include "planner/mpc/replanning.h"
#include "planner/scene/scene.h"

namespace stride::loop {

/// An external force on the torso (paper Fig. 7(c)): `force` (N, world frame) at the torso's centre of mass for
/// [t, t + duration).
struct Push {
  double t = 0;
  double duration = 0.1;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
};

struct CorridorRunOptions {
  control::WalkingParams walking;
  control::DigitSimOptions sim;
  /// The MPC: the paper's parameters with the Digit changes of digitCorridorMpcOptions(). Its `replan` options
  /// also drive the Digit run: with replan.enabled, a COM more than replan.outside_tolerance outside H_i at a step
  /// start re-plans (Remark 1 rewiring, else Algorithm 1 from there). Its `pipeline` holds the options the corridor
  /// was built with (Algorithm 1 runs with them after re-plans, stalls and scene edits) and the planner's safety
  /// margin (CorridorPipelineOptions::safety_margin: the corridor and the moving barriers keep the robot radius
  /// plus it; the outcome checks the true radius): a buffer for what the LIP plan does not contain, Digit's COM
  /// tracking error, its sway between step instants and pushes. 0 by default (docs/control.md).
  SequentialMpcOptions mpc;
  /// s after the goal is reached (stop request) during which the robot must settle without falling.
  double settle = 2.0;
  /// s of simulated time before the run is a timeout; 0: 30 s + 4 x (seed path length) / (0.3 m/s).
  double time_limit = 0;
  /// The run is infeasible when this many consecutive steps got no MPC solution at all.
  int infeasible_steps = 3;
  /// When MPC(i) and its Remark 3 recovery fail (beyond the paper), the foot goes to the LIP's capture point
  /// x + xd / omega (the divergent component of motion at x_init, which brings the LIP to rest over the foot) if
  /// `capture_step_fallback`, moved toward the safest step (loop/safest_step.h: the reachable foot that
  /// puts C x_1 and its capture point deepest inside H_i) just enough that both are `safest_step_depth` inside H_i
  /// (or as deep as the safest step gets) if `safest_step_fallback`. Counted in CorridorRunResult::safest_steps
  /// (the safest step was used) and ::capture_steps (a plain capture step: the LP failed or is off). Off by
  /// default: on fig7 the safest step makes runs fall that the plain capture step brings home (docs/control.md,
  /// "The fallback step").
  bool safest_step_fallback = false;
  bool capture_step_fallback = true;
  double safest_step_depth = 0.0;  ///< m
  /// m, the capture step's lateral offset from the COM is at least this, on the placed foot's side (no crossing).
  double capture_min_lateral = 0.1;
  /// Step-timing adaptation (loop/step_timing.h; beyond the paper): a step ends early (at the earliest
  /// WalkingController::earliestStepEnd) when the LIP's DCM would otherwise leave H_i (of the MPC(i) that plans
  /// its landing) before the step's nominal end. On for Digit.
  StepTimingOptions step_timing{true, 0.0};
  /// Disturbances applied during the run (MuJoCo xfrc_applied on the torso).
  std::vector<Push> pushes;
  /// Stall recovery (beyond the paper): when for `stall_time` s neither MPC(i) advanced nor the COM came
  /// `stall_progress` m closer to the waypoint w_{i+1} than it had been, the run re-plans from where it stands
  /// (ReplanningMpc::stalled: Algorithm 1 with a minimum overlap radius of at least `stall_min_overlap`, room for
  /// Digit's ~0.1 m sway) and counts a stall; at most `max_stalls` times, then the time limit decides. A stall
  /// re-plan that finds no seed path from where the robot stands (the way is blocked, e.g. by a disc that came to
  /// rest on the passage) stops the robot: it settles in place and the run ends `infeasible`, "blocked", instead
  /// of stepping about in front of the obstacle until the time limit.
  double stall_time = 8.0;          ///< s: about 23 steps of T = 0.35 s
  double stall_progress = 0.2;      ///< m
  double stall_min_overlap = 0.15;  ///< m
  int max_stalls = 3;
};

/// The paper's MPC parameters adapted for Digit as measured on scenes/fig7.json (docs/control.md): velocity weights
/// of (13)-(14) x 50, the weight of u^y in (14) x 100 (narrow steps, less lateral sway in narrow passages) in the
/// heading frame (MpcParams::input_weights_in_heading_frame; in the world frame it weighed forward steps when
/// Digit walked along y, and pushed runs fell more often: docs/control.md), the
/// heading weights of (13)-(14) x 10 (with x 1 the u^y weight turned the heading away from the path), delta_max
/// 0.14 m, gamma of (9) 0.15 (pushes: 24 of 30 reached against 13 with 0.3), moving barriers (10) inflated by a
/// further 0.2 m (`moving_margin`), the DCM rows kept 0.05 m inside H_i (MpcParams::dcm_safety, dcm_margin: a push
/// that cancels the sway before a foot lands makes the next step drift toward a face), the cost's waypoint at most
/// `waypoint_lead` = 1 m ahead toward w_{i+1}, MPC(i+1) taking over only 0.1 m inside H_{i+1} (`switch_depth`), and
/// x_des moving toward the waypoint at 0.3 m/s (MpcParams::desired_speed), so that Digit walks at its plan's speed,
/// a capture look-ahead of 4.2 s (MpcParams::capture_lookahead; the LIP's 1.4 s), and the path timing's schedule
/// at most 1 m behind it (PathTimingOptions::retreat; the LIP's 5 m).
SequentialMpcOptions digitCorridorMpcOptions();

/// The options of a Digit run on the corridor as `stride run` starts from them (and the Python module's
/// DigitRunOptions): the defaults above with mpc = digitCorridorMpcOptions().
CorridorRunOptions digitCorridorRunOptions();

/// s: options.time_limit, or when 0, 30 s + 4 x (seed path length) / (0.3 m/s).
double runTimeLimit(const Corridor& corridor, const CorridorRunOptions& options);

enum class RunOutcome { Reached, Collided, Fell, Infeasible, Timeout };
const char* toString(RunOutcome o);

struct CorridorRunResult {
  RunOutcome outcome = RunOutcome::Timeout;
  std::string reason;
  double time = 0;                  ///< s, simulated
  int steps = 0;
  /// The robot's disc around the COM at every physics step and along the chords between them
  /// (SampledPathClearance): the smallest clearances from the static and the moving obstacles (m, < 0: collided),
  /// when and which.
  PathClearance clearance;
  std::vector<int> mpc_index;         ///< per MPC solve, i of MPC(i)
  std::vector<int> recovery;          ///< per MPC solve, its Recovery
  std::vector<ReplanEvent> replans;   ///< every re-plan of the run, in order
  int safest_steps = 0;               ///< failed solves answered with the safest step
  int capture_steps = 0;              ///< failed solves answered with a capture step
  int shortened_steps = 0;            ///< steps ended early by the step timing
  int stalls = 0;                     ///< stalls detected (each re-planned: a ReplanEvent with cause "stalled")
  /// Every push that began before the run ended, scheduled (CorridorRunOptions::pushes) or requested during it
  /// (PushRequests), in the order they began.
  std::vector<Push> pushes;
  control::DigitRunMetrics metrics;   ///< tracking error, QP / MPC times, saturation (digit_simulation.h)
  control::DigitTrace trace;          ///< per control tick: COM, reference, phase
};

/// Observer called after every physics step and after the re-plan of an edit (video frames, GUI snapshots); must
/// not change the simulation. The MPC gives the corridor in force (replaced by re-plans) and i of MPC(i).
using RunObserver = std::function<void(const control::DigitSimulation&, const ReplanningMpc&)>;

/// Edits of the scene during the run (the GUI), polled before every physics step: the scene as it is now when it
/// changed since the last call, else nullopt. An edit replaces the obstacles and the goal the outcome is checked
/// against, and re-plans the corridor from the COM to the new goal (ReplanningMpc::sceneChanged; a failed re-plan
/// keeps the corridor in force, as its ReplanEvent says). The start is ignored (the robot has left it).
using SceneEdits = std::function<std::optional<Scene>()>;

/// Pushes requested during the run (the GUI), polled before every physics step with the simulated time t: each
/// push returned begins at t (its own `t` is ignored) and is recorded in CorridorRunResult::pushes.
using PushRequests = std::function<std::vector<Push>(double t)>;

/// Runs Digit from the scene's start (heading toward w_1) until an outcome. `corridor` should be built with
/// options.mpc.pipeline. After every physics step, reports "run (digit): simulated s" to `progress`: the simulated
/// time of the time limit (the run usually ends earlier, at the goal). Throws std::invalid_argument for an empty
/// corridor; an exception of the observer or the sink ends the run.
CorridorRunResult runCorridor(const control::DigitModel& model, const Scene& scene, const Corridor& corridor,
                              const CorridorRunOptions& options, const RunObserver& observer = {},
                              const SceneEdits& edits = {}, const PushRequests& push_requests = {},
                              ProgressSink* progress = nullptr);

}  // namespace stride::loop
