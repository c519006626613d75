#pragma once
// The sequential MPC of Sec. III-B-3 as a stepping object: MPC(i) on polytope H_i with waypoint w_{i+1}, switching
// to MPC(i+1) once the output C x has entered H_{i+1} (optionally by a depth, SequentialMpcOptions::switch_depth);
// moving obstacles within the inclusion distance enter as ellipses at the step instants of the horizon. Any robot
// drives it: the LIP itself (runSequentialMpc) or Digit, whose x_init is predicted from its measured state and which
// may re-solve several times within one step.
#include <optional>

#include "planner/corridor/corridor.h"
#include "planner/mpc/sequential_mpc.h"

namespace stride {

class CorridorMpc {
 public:
  /// `scene`, `corridor` and `options` must outlive the object. Throws std::invalid_argument for bad parameters,
  /// an empty corridor or a waypoint count that does not match the polytopes.
  CorridorMpc(const Scene& scene, const Corridor& corridor, const SequentialMpcOptions& options);

  struct Solve {
    StepSolve step;         ///< the solve with Remark 3 recovery (step.plan empty when it failed)
    MpcInstance instance;   ///< the program that was solved
    int mpc_index = 0;      ///< i of MPC(i)
  };
  /// One solve from x (the LIP state at the start of the step, time t) for the foot that step places. `new_step`:
  /// the warm start is the previous plan shifted by one step (else the previous plan as it is: a re-solve of the
  /// same step). Advances the MPC index first.
  Solve solve(const LipState& x, Foot placed, double t, bool new_step);

  /// Advances i while the output of x is inside H_{i+1} by at least switchDepth(i) and, with MpcParams::dcm_safety
  /// and an overlap H_i ∩ H_{i+1} of at least dcm_min_overlap, its DCM by dcm_margin (MPC(i+1)'s DCM rows then start
  /// from a DCM inside); returns the index.
  int advance(const LipState& x);
  /// m: SequentialMpcOptions::switch_depth, capped at half the depth of w_{i+1} in H_{i+1} (so that MPC(i), which
  /// drives the output to w_{i+1}, always gets there); 0 when the option is 0 (the paper's rule).
  double switchDepth(int i) const;
  int index() const { return i_; }
  /// True when MPC(M) is running and y is within the goal tolerance of the last waypoint.
  bool atGoal(const Vec2& y) const;
  const Vec2& goal() const { return corridor_.waypoints.back(); }
  /// The plan in force as outputs: C x_init of the last successful solve, then C x_1 .. C x_N (empty before one).
  const std::vector<Vec2>& prediction() const { return prediction_; }
  /// True when the last solve's waypoint was held back by the schedule (PathTiming::holding): the robot waits on
  /// purpose, and no progress is expected of it.
  bool holding() const { return timing_ && timing_->holding(); }
  /// PathTiming::arrives of the last solve (true without path timing).
  bool scheduleArrives() const { return !timing_ || timing_->arrives(); }

 private:
  /// The way the robot walks from y: toward w_{i+1}, and on to w_{i+2} once inside H_{i+1} by switchDepth(i) (the
  /// rule of advance() on the output alone), in 0.05 m steps, each in the H_i it is walked in; the schedule's
  /// path (path_timing.h).
  SchedulePath pursuitPath(const Vec2& y) const;

  const Scene& scene_;
  const Corridor& corridor_;
  const SequentialMpcOptions& opt_;
  LipDiscrete lip_;
  int i_ = 0;
  Eigen::VectorXd previous_;   // the last plan in force
  double previous_theta_ = 0;  // the heading it was solved from
  std::vector<Vec2> prediction_;
  std::vector<double> overlap_;  // Chebyshev radius of H_i ∩ H_{i+1}
  std::optional<PathTiming> timing_;  // along the robot's position at the first solve, w_1 .. w_M
};

}  // namespace stride
