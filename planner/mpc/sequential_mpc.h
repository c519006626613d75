#pragma once
// The sequential MPC (paper Sec. III-B-3): MPC(i) runs until the output C x_k enters H_{i+1}, then MPC(i+1), until
// the goal; moving obstacles move along their known trajectories (poseAt(k T)).
#include <functional>
#include <string>
#include <vector>

#include "planner/corridor/corridor.h"
#include "planner/corridor/pipeline.h"
#include "planner/mpc/path_clearance.h"
#include "planner/mpc/path_timing.h"
#include "planner/mpc/recovery.h"
#include "planner/mpc/replan_options.h"
#include "planner/scene/scene.h"

namespace stride {

struct SequentialMpcOptions {
  LipParams lip;
  MpcParams mpc;
  SolverKind solver = SolverKind::Fast;
  SolveOptions solve;
  Foot first_foot = Foot::Left;  ///< the foot the first step places (convention; either works)
  /// m, the goal counts as reached within this distance (less than half a Digit foot length, 0.235 m, plus the
  /// 0.01 m delta_min the LIP may keep walking).
  double goal_tolerance = 0.15;
  /// Stuck: no 0.05 m of progress toward the current waypoint within this many steps (35 s at T = 0.35 s).
  int stuck_steps = 100;
  /// Step bound; 0 means 3 x (seed path length / delta_max) + 200.
  int max_steps = 0;
  /// m. 0: the cost's waypoint is w_{i+1}, as in the paper. > 0: the point toward w_{i+1} at most this far from the
  /// output C x. Digit needs it (docs/control.md): with a waypoint metres away the N-step plan lunges (feet 0.2 m
  /// behind, then far ahead of the COM) and Digit fell within seconds.
  double waypoint_lead = 0;
  /// m. 0: MPC(i+1) takes over as soon as the output is inside H_{i+1}, as in the paper. > 0: only once it is this
  /// deep inside (capped at half the depth of w_{i+1} in H_{i+1}, which MPC(i) drives to). For Digit
  /// (digitCorridorMpcOptions): switching on H_{i+1}'s boundary starts MPC(i+1) with h ~ 0 on a face while Digit's
  /// COM sways across it, and the corrections grew into a lateral oscillation of +-1.4 m/s (docs/control.md).
  double switch_depth = 0;
  /// m added to the robot radius in the moving-obstacle barriers (10) alone; the outcome is still checked with the
  /// radius. 0: the paper. Digit (digitCorridorMpcOptions): the discrete barrier lets the output creep up to a
  /// stopped obstacle, and Digit's sway between the step instants closed the last centimetres (docs/control.md).
  double moving_margin = 0;
  /// The options the corridor was built with (Algorithm 1, the seed path, the inflation): the moving barriers use
  /// robot_radius + pipeline.safety_margin + moving_margin, and re-plans (replanning.h) run Algorithm 1 with them.
  /// The caller builds the first corridor with these.
  CorridorPipelineOptions pipeline;
  /// When to be where along the corridor against the moving obstacles (path_timing.h; beyond the paper): the
  /// cost's waypoint is held back where the schedule waits. On by default; acts only where a moving obstacle comes
  /// within reach of the corridor's waypoint path.
  PathTimingOptions timing;
  /// Online re-planning (replanning.h): when the output leaves H_i (off by default, as in the paper) and when a
  /// moving obstacle parks on the corridor ahead (on by default).
  ReplanOptions replan;
  /// Called after every step with the step instant k + 1 and the state there; may change the state (pushes in
  /// tests and benchmarks: a velocity change).
  std::function<void(int k, LipState& x)> disturb;
  /// Called with every MPC instance and its warm start before it is solved (solver comparisons, benchmarks).
  std::function<void(const MpcInstance&, const Eigen::VectorXd& warm)> on_instance;
};

enum class PlanStatus { Reached, Collided, Stuck, Infeasible };
const char* toString(PlanStatus s);

struct PlanStep {
  int k = 0;
  double t = 0;                 ///< s, k T
  LipState x;                   ///< state at the start of the step
  LipInput u;                   ///< input applied during the step
  Eigen::Vector3d foot;         ///< [x, y, theta] of the placed foot: C x + (u^x, u^y), theta + u^theta
  Foot side = Foot::Left;
  int mpc_index = 0;            ///< i of MPC(i)
  double solve_ms = 0;
  SolveStatus solver_status = SolveStatus::Failed;
  Recovery recovery = Recovery::None;
  int iterations = 0;
  std::vector<Vec2> predicted;  ///< the solution's predicted outputs C x_{k+1} .. C x_{k+N} (for the view)
};

struct PlanResult {
  PlanStatus status = PlanStatus::Stuck;
  std::string reason;
  std::vector<PlanStep> steps;
  LipState final_state;
  double distance = 0;          ///< m, COM path length at the step instants
  /// The smallest clearances of the robot's disc along the continuous LIP path of every walked step
  /// (path_clearance.h): < 0 is an entry, and the run is then `collided` at that step.
  PathClearance clearance;
  std::vector<ReplanEvent> replans;  ///< re-plans in order (SequentialMpcOptions::replan)
  Corridor final_corridor;           ///< the corridor in force at the end (the input one without re-plans)
};

/// The LIP driven by the sequential MPC from the scene's start. Collided: the robot's disc overlaps a static or a
/// moving obstacle anywhere along the continuous path of a step (PlanResult::clearance, not only at the step
/// instants); without re-planning, also the output outside the corridor's union at a step instant (the paper's
/// guarantee broken). Throws std::invalid_argument for bad parameters or an empty corridor.
PlanResult runSequentialMpc(const Scene& scene, const Corridor& corridor, const SequentialMpcOptions& options);

/// The same run continued from state x0 at step k0 >= 0, the next step placing `foot` (e.g. the rest of a run
/// after an edit of the scene, on a corridor built from C x0): steps are numbered k0, k0 + 1, ... with t = k T, so
/// moving obstacles stay on their clock (poseAt(k T)). The step bound (SequentialMpcOptions::max_steps, 0: from
/// the seed path length, at least |goal - C x0|) and the stuck count start at k0; `distance` counts the new steps
/// only. runSequentialMpc is this with x0 = [start, 0, start, 0, heading to w_1], k0 = 0 and
/// options.first_foot. Throws std::invalid_argument like runSequentialMpc, and for k0 < 0.
PlanResult runSequentialMpcFrom(const Scene& scene, const Corridor& corridor, const SequentialMpcOptions& options,
                                const LipState& x0, int k0, Foot foot);

/// "the robot disc entered moving obstacle 0 at t = 12.345 s (4.2 mm deep)": the deeper of the two entries of `c`.
std::string collisionReason(const PathClearance& c);

/// What a failed run's reason adds about the moving obstacles at its end: the one within 1 m of the robot's disc at
/// y, and any covering the goal at time t ("; moving obstacle 1 is 0.104 m from the robot's disc at t = 21.70 s").
std::string movingObstacleNote(const Scene& scene, const Vec2& y, const Vec2& goal, double t);

/// Index of a corridor polytope containing y (tolerance 1e-9), or -1: "inside the corridor's union".
int containingPolytope(const Corridor& c, const Vec2& y);

/// The outputs C x_1 .. C x_N that the inputs `plan` (3N) give from x by (3): the MPC's prediction, for the view.
std::vector<Vec2> predictedOutputs(const LipDiscrete& lip, const LipState& x, const Eigen::VectorXd& plan);

}  // namespace stride
