#pragma once
// Online re-planning (beyond the paper): the sequential MPC on a corridor that is replaced while the robot
// walks. The paper plans its corridor once; a push or an edit of the scene can leave the robot where MPC(i) no
// longer fits:
//  - the output is pushed out of H_i but is still inside the corridor's union: Remark 1 rewiring, the chain from
//    the polytope that contains it to the goal, without running Algorithm 1 again;
//  - it is outside the union (or the scene changed under the corridor): Algorithm 1 again, from the current
//    position, on the current scene. Every Algorithm 1 re-plan also avoids the moving obstacles that have come to
//    rest for good (withParkedObstacles, scene.h): a disc parked on the old corridor's passage blocks it.
// A failed re-plan (e.g. the position is inside an inflated obstacle, so no seed path starts there) keeps the
// corridor in force; the CBFs (9) then steer the output back, h < 0 being allowed to grow at rate gamma.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/mpc/corridor_mpc.h"
#include "planner/mpc/replan_options.h"

namespace stride {

/// A CorridorMpc whose corridor can be replaced. Owns its corridor; `scene` and `options` must outlive it (the
/// scene may change between calls: sceneChanged()).
class ReplanningMpc {
 public:
  /// Throws std::invalid_argument like CorridorMpc.
  ReplanningMpc(const Scene& scene, Corridor corridor, const SequentialMpcOptions& options, ReplanOptions replan);

  /// Re-plans if a moving obstacle has come to rest on the corridor ahead (ReplanOptions::on_parked), or if the
  /// output of x (time t) is more than the tolerance outside H_i and re-planning is enabled.
  std::optional<ReplanEvent> check(const LipState& x, double t);
  /// The scene changed (an obstacle moved, was added or deleted, the goal moved): Algorithm 1 again from y to the
  /// scene's goal, on the scene as it is now. Runs whether or not `enabled` is set (the caller asked for it).
  ReplanEvent sceneChanged(const Vec2& y, double t);
  /// The robot stalls (the caller's rule, e.g. no progress for some seconds): Algorithm 1 again from y to the goal
  /// on the scene as it is now, its minimum overlap radius (CorridorOptions::min_overlap_radius) raised to at least
  /// `min_overlap`, so that consecutive polytopes share a passage the robot's sway fits through. Runs whether or
  /// not `enabled` is set.
  ReplanEvent stalled(const Vec2& y, double t, double min_overlap);

  CorridorMpc::Solve solve(const LipState& x, Foot placed, double t, bool new_step) {
    CorridorMpc::Solve s = mpc_->solve(x, placed, t, new_step);
    if (mpc_->scheduleArrives()) unscheduled_since_ = -1;
    else if (unscheduled_since_ < 0) unscheduled_since_ = t;
    return s;
  }
  /// For an outcome's reason: "; no schedule along the corridor clears the moving obstacles since t = X s (path
  /// timing)", X the time of the first of the solves since which the path timing has found no schedule that
  /// arrives (CorridorMpc::scheduleArrives), over re-plans; empty while it has one or needs none.
  std::string unscheduledNote() const;
  int advance(const LipState& x) { return mpc_->advance(x); }
  int index() const { return mpc_->index(); }
  bool atGoal(const Vec2& y) const { return mpc_->atGoal(y); }
  const Vec2& goal() const { return mpc_->goal(); }
  const std::vector<Vec2>& prediction() const { return mpc_->prediction(); }
  bool holding() const { return mpc_->holding(); }
  /// The corridor in force (replaced by each successful re-plan).
  const Corridor& corridor() const { return *corridor_; }
  const std::vector<ReplanEvent>& events() const { return events_; }

 private:
  ReplanEvent rebuild(const Vec2& y, const Vec2& goal, double t, const std::string& cause,
                      const CorridorPipelineOptions& pipeline);
  void install(Corridor corridor);
  /// The first moving obstacle parked at time t that the corridor in force was not built around and whose
  /// enclosing disc, grown by the robot radius, reaches into one of H_i .. H_M (by its centre's distance to their
  /// face lines: conservative at a polytope's corners); -1 when none. Each parked obstacle is looked at once.
  int parkedOnCorridor(double t);

  const Scene& scene_;
  const SequentialMpcOptions& opt_;
  ReplanOptions replan_;
  // unique_ptr: the CorridorMpc holds a reference to the corridor, which must not move when it is replaced.
  std::unique_ptr<Corridor> corridor_;
  std::unique_ptr<CorridorMpc> mpc_;
  std::vector<ReplanEvent> events_;
  double unscheduled_since_ = -1;
  int attempts_ = 0;
  std::vector<bool> parked_seen_;  // per moving obstacle: parked and looked at, or avoided by the corridor in force
};

}  // namespace stride
