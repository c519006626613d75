#pragma once
// When to be where along the corridor (beyond the paper): a schedule s(t) along the corridor's waypoint path
// start, w_1, ..., w_M that keeps the robot's disc, grown by a clearance for its deviation from that path, clear of
// every moving obstacle's known trajectory: the path-velocity decomposition of Kant & Zucker (1986, "Toward
// efficient trajectory planning: the path-velocity decomposition", IJRR 5(3)).
//
// The MPC's barriers keep every step of its horizon off the moving obstacles and look a few seconds past it, but a
// passage that crossing obstacles sweep in turn needs a decision tens of seconds ahead: wait before it, or go
// through now. Without one the robot walks into the passage and is cornered there. The schedule is searched on a
// grid over arc length (cells of speed x dt) and time (layers of dt): each layer the robot moves one cell forward
// onto a cell where it may walk: its passage is open (the obstacles, alone or together, do not cover the whole
// cross-section of the corridor there) and no moving obstacle covers the path's own point as the robot gets there
// (the barriers would have to dodge it sideways; one that stands beside the path they take the robot round); or it
// waits or moves one cell back onto a cell where it may stand: open, and no obstacle covers the path's own point
// (a disc that passes beside the path comes at a robot that waits in its way). Breadth-first over the layers, it
// finds the earliest arrival at the end of the planned window (complete on the grid); of the schedules that arrive
// then, it keeps the one that walks first and waits last, in front of the blocked passage. With no arrival within
// the horizon it keeps the one that stays clear longest and then gets farthest, walking first too.
//
// The schedule does not make a step safe: the MPC's rows do. It only holds back the waypoint of the MPC's cost
// (CorridorMpc), so that the robot waits where the schedule waits.
#include <optional>
#include <utility>
#include <vector>

#include "planner/geometry/hpolytope.h"
#include "planner/scene/scene.h"

namespace stride {

struct PathTimingOptions {
  /// Off: the MPC's cost waypoint is never held back (the paper's sequential MPC).
  bool enabled = true;
  /// m/s along the path; 0 (default): 0.85 x the robot's cruise speed, MpcParams::desired_speed or, when that is
  /// 0, delta_max / T (CorridorMpc): the robot walks the path's corners and sways, so it covers less than its
  /// cruise speed along it.
  double speed = 0;
  double speed_fraction = 0.85;
  /// s: the time layers; the cells are speed x dt long (0.064 m at 0.255 m/s).
  double dt = 0.25;
  /// m beyond the robot radius (and the pipeline's safety margin): a cell is blocked when a moving obstacle grown
  /// by the robot's disc this much larger covers the passage's whole cross-section there (both ends of its chord,
  /// the grown obstacle being convex) at some time of the layer, and the robot may not stand on it (wait or step
  /// back onto it) when the grown obstacle covers the path's point there. Room for the robot's sway and for the
  /// MPC's moving margin. An obstacle at rest for good (parkedFrom) is the corridor's to avoid (re-plans take it as a
  /// static obstacle): it blocks only where its disc covers the passage without the clearance.
  double clearance = 0.25;
  /// s: a cell counts as open only when it is open over this much time before and after its layer too, so that
  /// the robot, which starts and stops with a lag behind the schedule, finds the passage open when it gets there
  /// late (or early) by up to this.
  double slack = 1.5;
  /// s: the robot walks on onto a cell only if no moving obstacle, grown as above, covers the path's point there
  /// within this much time of its layer (one that stands or has come to rest for good it walks past); < 0: the
  /// walk rule is off. Off (-1) for the LIP, whose barriers dodge a disc on its way (on the 24 sample maps with
  /// crossing discs the rule at 0.5 s left one LIP plan `stuck`). Digit 0.5 s (digitCorridorMpcOptions): on the 42
  /// development crossing rooms with Theta* corridors, Digit had 3 contacts and 42 capture steps without the rule,
  /// 1 and 13 with the layer's instant alone, none and 5 with 0.5 s (docs/RESULTS.md).
  double walk_slack = -1;
  /// m: the chord of a cross-section is taken at most this far to each side of the path.
  double half_width = 3.0;
  /// m of path ahead of the robot planned at once (and `retreat` m behind it); re-planned as it walks. Bounds
  /// the grid on long paths; 15 m is 59 s of walking at 0.255 m/s, half the horizon, so that a schedule that
  /// waits up to a minute still arrives. Digit (digitCorridorMpcOptions): 0 m back, the held waypoint never
  /// behind it (turning round to walk back, Digit took failed solves and capture steps, and touched an
  /// obstacle on 3 of 43 crossing rooms, measured).
  double window = 15;
  double retreat = 5;
  /// s of time searched ahead.
  double horizon = 120;
  /// s: the cost's waypoint is the schedule's point this far ahead (the MPC's desired-speed taper: at 0.3 m/s
  /// toward a waypoint 2 s of walking ahead, the robot keeps pace with the schedule).
  double lead_time = 2.0;
  /// m: the schedule is searched again from where the robot is when it is this far from its scheduled point, and
  /// at least every `replan_period` s (new obstacles come within the window as the robot walks).
  double replan_tolerance = 0.3;
  double replan_period = 5.0;
};

/// A schedule: s at t0 + n dt for n = 0, 1, ...; held at its last value after that.
struct PathSchedule {
  double t0 = 0, dt = 0.25;
  std::vector<double> s;
  /// True when it arrives at the end of its window (else it is the longest-clear fallback).
  bool arrives = false;
  double at(double t) const;
};

/// The path the schedule runs along, with arc lengths, and for each segment the passage it runs in: the corridor
/// polytope the robot is kept in there (none: the path alone).
class SchedulePath {
 public:
  /// `passages[k]`: segment k's passage, which must outlive the path (the corridor's polytopes); without one per
  /// segment, the path has no passages.
  explicit SchedulePath(std::vector<Vec2> points, std::vector<const HPolytope*> passages = {});
  double length() const { return cum_.back(); }
  int segments() const { return static_cast<int>(points_.size()) - 1; }
  Vec2 pointAt(double s) const;
  /// The passage's cross-section at s: the chord through pointAt(s), normal to the path, inside the segment's
  /// polytope, at most `half_width` m to each side (the point twice without passages).
  std::pair<Vec2, Vec2> chordAt(double s, double half_width) const;
  /// Arc length of the point nearest to y among the path's points within `reach` m of arc length from `near`.
  double project(const Vec2& y, double near, double reach) const;
  const std::vector<Vec2>& points() const { return points_; }

 private:
  int segmentAt(double s) const;
  std::vector<Vec2> points_;
  std::vector<const HPolytope*> passages_;  // per segment, or empty
  std::vector<double> cum_;
};

/// The search of one schedule from arc length s0 at time t0, on `scene`'s moving obstacles, for a disc of `radius`
/// (the robot's, plus the safety margin) moving along `path` at `speed` m/s. An empty schedule when the robot is
/// certain to be reached within one layer whatever it does (nothing to choose).
PathSchedule searchSchedule(const Scene& scene, const SchedulePath& path, double radius, double speed, double s0,
                            double t0, const PathTimingOptions& options);

/// The schedule of one corridor, searched again as the robot walks (PathTimingOptions::replan_*).
class PathTiming {
 public:
  /// `path`: the way the robot will walk the corridor (CorridorMpc's pursuit of the waypoints) in its passages.
  /// `scene` must outlive the object.
  PathTiming(const Scene& scene, SchedulePath path, double radius, double speed, const PathTimingOptions& o);
  /// The cost's waypoint for a robot at y at time t whose MPC aims at `waypoint`.
  struct Target {
    Vec2 waypoint;
    std::optional<Vec2> facing;  ///< MpcInstance::facing: set where the schedule holds the robot
  };
  /// `waypoint` itself while the schedule walks on at its speed over the next lead_time, or when its point
  /// lead_time ahead is at least as far along the path; else y moved along the path to that point's arc length
  /// (y + p(s_ahead) - p(s_y)), facing `waypoint`: the robot stands facing the way, or steps back when it has
  /// walked past. Anchored along the path, so that the robot's sway does not creep it forward into the passage it
  /// waits before; free across it, so that the cost does not pull it back against a barrier that pushes it
  /// aside. Re-plans first when due.
  Target waypoint(const Vec2& y, double t, const Vec2& waypoint);
  /// True after waypoint() when the schedule arrives and makes the robot wait or walk slowly now: no progress is
  /// then expected of it (the stall and stuck rules).
  bool holding() const { return holding_; }
  /// True when the last schedule searched arrives at the end of its window, or no moving obstacle comes near the
  /// path (nothing to schedule); false when the robot is left to the barriers (the longest-clear fallback, or
  /// nothing to choose).
  bool arrives() const { return !active_ || schedule_.arrives; }

 private:
  const Scene& scene_;
  SchedulePath path_;
  double radius_, speed_;
  PathTimingOptions opt_;
  bool active_ = false;  // some moving obstacle comes within reach of the path (else nothing is ever held)
  bool holding_ = false;
  PathSchedule schedule_;
  double planned_at_ = -1e300, s_ = 0;  // when it was searched; the robot's arc length at the last call
};

}  // namespace stride
