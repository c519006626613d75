#pragma once
// The scene: the problem definition of one planning run (format sc-scene/1, documented in docs/scene-format.md).
// Pure data; the planner's algorithms take it by const reference.
#include <string>
#include <vector>

#include "planner/geometry/polygon.h"

namespace stride {

enum class LoopMode { Once, Repeat, PingPong };

/// A key pose of a moving obstacle's known trajectory.
struct PathPoint {
  double t = 0;      ///< s
  Vec2 p{0, 0};      ///< centre, m
  double yaw = 0;    ///< rad, orientation of the first semi-axis
};

/// Pose of a moving obstacle at one instant.
struct ObstaclePose {
  Vec2 center{0, 0};
  double yaw = 0;
};

/// An elliptical obstacle with a known trajectory (paper Sec. III-B-2), NOT inflated by the robot radius.
struct MovingObstacle {
  Vec2 semi_axes{0.5, 0.5};        ///< m, along the obstacle's own x and y axes
  std::vector<PathPoint> path;     ///< times strictly increasing
  LoopMode loop = LoopMode::Once;  ///< after the last point: stay (once), restart (repeat), run backwards (pingpong)

  /// Pose at time t: piecewise-linear in position and (shortest-way) yaw between path points.
  ObstaclePose poseAt(double t) const;
};

struct Scene {
  std::string name;
  Box2 workspace{{0, 0}, {10, 10}};
  double robot_radius = 0.5;  ///< m: Digit enclosed in a 0.5 m disc (paper Sec. III-A)
  Vec2 start{1, 1}, goal{9, 9};
  std::vector<ConvexPolygon> static_obstacles;  ///< convex, counter-clockwise, NOT inflated
  std::vector<MovingObstacle> moving_obstacles;

  /// The free box for the robot's centre: the workspace shrunk by the robot radius plus `margin`.
  Box2 freeBox(double margin = 0) const;
};

const char* toString(LoopMode m);

/// Clearance of the robot's disc centred at y from static obstacle j: the signed distance from y to the polygon
/// (negative inside) minus the robot radius; < 0 exactly when the disc overlaps the obstacle.
double staticClearance(const Scene& scene, int j, const Vec2& y);

/// Clearance of the robot's disc centred at y from moving obstacle j at time t: the signed distance from y to the
/// ellipse (exact, ellipse_distance.h) minus the robot radius; < 0 exactly when the disc overlaps the obstacle.
double movingClearance(const Scene& scene, int j, const Vec2& y, double t);
/// The same for a disc of radius r at y and obstacle o at pose q.
double movingClearance(const MovingObstacle& o, const ObstaclePose& q, double radius, const Vec2& y);

/// The smallest staticClearance over the static obstacles (+inf without any).
double staticClearance(const Scene& scene, const Vec2& y);

/// True when `o` stays at one pose from time t on: a single path point, or loop once and t at or after the last.
bool parkedFrom(const MovingObstacle& o, double t);

/// A convex polygon (counter-clockwise, `sides` vertices) that contains o's ellipse at pose q: the image of the
/// regular polygon circumscribed about the unit circle under the map of the unit circle onto the ellipse.
ConvexPolygon enclosingPolygon(const MovingObstacle& o, const ObstaclePose& q, int sides = 16);

/// The scene with every moving obstacle parked from time t on (parkedFrom) added to the static obstacles as its
/// enclosingPolygon at its resting pose (it stays a moving obstacle too). What a corridor planned at time t must
/// avoid for good: a disc that came to rest on the corridor's passage blocks it from then on.
Scene withParkedObstacles(const Scene& scene, double t);

}  // namespace stride
