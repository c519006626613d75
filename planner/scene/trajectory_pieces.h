#pragma once
// A moving obstacle's known trajectory (MovingObstacle::poseAt) cut into the pieces along which its pose is affine
// in time: between two path points, a restart of a "repeat" loop (a jump back to the first point) and a turn of a
// "pingpong" loop. Over one piece the centre runs along a segment and the yaw through an interval, which is what a
// bound of the swept obstacle needs (planner/mpc/swept_barrier.h, the continuous-time clearance).
#include <vector>

#include "planner/scene/scene.h"

namespace stride {

struct TrajectoryPiece {
  double t0 = 0, t1 = 0;  ///< s, t0 < t1 (a piece of zero length is not listed)
  ObstaclePose a, b;  ///< poses at t0 and t1 (limits from inside the piece); yaw unwrapped: b.yaw - a.yaw is the turn
  /// The pose at t in [t0, t1] (affine between a and b).
  ObstaclePose at(double t) const;
  double speed() const;     ///< m/s of the centre
  double yawRate() const;   ///< |rad/s|
};

/// The pieces covering [t0, t1] (t0 < t1), in time order. poseAt(t) equals the piece's at(t) inside every piece.
std::vector<TrajectoryPiece> trajectoryPieces(const MovingObstacle& o, double t0, double t1);

}  // namespace stride
