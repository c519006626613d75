#pragma once
// The options and the outcome record of online re-planning (replanning.h), apart so that the sequential MPC's
// options can hold them.
#include <string>

#include "planner/geometry/vec2.h"

namespace stride {

struct ReplanOptions {
  /// Off by default: the paper's method plans the corridor once.
  bool enabled = false;
  /// Re-plan (Algorithm 1 from the robot's position, with withParkedObstacles) when a moving obstacle comes to rest
  /// for good (parkedFrom) where it reaches into a polytope still ahead, H_i .. H_M. The corridor was grown
  /// without it, so it may stand in a passage and leave the robot a gap its barriers (10) squeeze it through; the
  /// new corridor goes round it like any static obstacle. On whether or not `enabled` is set: the obstacle's rest
  /// is known in advance from its trajectory, nothing about the robot's motion triggers it. Beyond the paper.
  bool on_parked = true;
  /// m. Re-plan when the output is farther than this outside H_i. Small offsets are what the CBF (9) is for
  /// (h < 0 must grow back at rate gamma); 0.02 m is 1/5 of delta_max, the LIP's largest step-to-step travel.
  double outside_tolerance = 0.02;
  /// Bound on the re-plans of one run (each rebuild costs an RRT* and an IRIS chain: tens of ms); beyond it the
  /// corridor in force stays.
  int max_replans = 100;
};

enum class ReplanKind { Rewired, Rebuilt, Failed };
const char* toString(ReplanKind k);

struct ReplanEvent {
  double t = 0;        ///< s
  Vec2 from{0, 0};     ///< the output the new corridor starts from
  ReplanKind kind = ReplanKind::Failed;
  std::string cause;   ///< "left H_i" | "left the corridor" | "scene changed" | "stalled" | "obstacle j parked"
  std::string reason;  ///< why it failed (Failed only)
  bool no_path = false;  ///< failed because no seed path starts here (Failed only): the way to the goal is blocked
  int polytopes = 0;   ///< of the corridor now in force
  double ms = 0;       ///< wall clock of the re-plan
};

}  // namespace stride
