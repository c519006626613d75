#pragma once
// The static obstacles W^s as the planner sees them: each scene polygon inflated by the robot radius (plus an
// optional clearance), with bounding boxes, and the box in which the robot's centre must stay.
#include <vector>

#include "planner/geometry/inflate.h"
#include "planner/scene/scene.h"

namespace stride {

struct ObstacleSet {
  Box2 bounds;                           ///< the workspace shrunk by the robot radius
  std::vector<ConvexPolygon> polygons;   ///< inflated obstacles (convex, CCW)
  std::vector<Box2> boxes;               ///< their bounding boxes
  std::vector<Vec2> circle_centers;      ///< bounding circles (centre of the box, radius to the farthest vertex)
  std::vector<double> circle_radii;

  /// p is inside `bounds` and outside every inflated obstacle (boundary counts as free).
  bool pointFree(const Vec2& p) const;
  /// The closed segment stays in `bounds` and touches no inflated obstacle's interior or boundary.
  bool segmentFree(const Vec2& p, const Vec2& q) const;
};

/// Inflates the scene's static obstacles by robot_radius + clearance (paper Sec. III-A).
ObstacleSet inflateObstacles(const Scene& scene, double clearance = 0.0, const InflateOptions& options = {});

}  // namespace stride
