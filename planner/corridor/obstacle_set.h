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
  /// p is not strictly inside polygon i (pointFree's test for one obstacle).
  bool polygonFree(size_t i, const Vec2& p) const;
  /// The closed segment stays in `bounds` and touches no inflated obstacle's interior or boundary.
  bool segmentFree(const Vec2& p, const Vec2& q) const;
};

/// The scene's static obstacles inflated by robot_radius + margin + clearance (paper Sec. III-A), in the workspace
/// shrunk by robot_radius + margin. `margin`: the planner's safety margin (CorridorPipelineOptions::safety_margin);
/// `clearance`: a further clearance from the obstacles alone (the seed path's, SeedPathOptions::clearance).
ObstacleSet inflateObstacles(const Scene& scene, double margin = 0.0, const InflateOptions& options = {},
                             double clearance = 0.0);

}  // namespace stride
