#pragma once
// Seed points where the seed path is farthest from the obstacles (beyond the paper). Algorithm 1 (paper Sec. III-A,
// lines 5-16) seeds a new IRIS region at the first seed-path point outside the current polytope. A shortest path's
// points are the obstacle corners it bends around, so every new region starts beside an obstacle. Adding, on each
// segment, the points where the clearance (distance to the nearest obstacle or workspace wall) has a local maximum
// gives Algorithm 1 seeds in the open space between obstacles; the path's polyline stays the same set of points.
#include <vector>

#include "planner/corridor/obstacle_index.h"

namespace stride {

struct ClearanceSeedOptions {
  /// Add the clearance maxima to the seed path (SeedPathOptions::method thetastar; RRT*'s path is the paper's).
  bool enabled = true;
  /// Spacing (m) of the clearance samples along each segment: one Theta* cell of the default 0.2 m grid.
  double spacing = 0.2;
  /// A maximum is kept when its clearance exceeds the lowest clearance on each side of it (down to the segment's
  /// ends or the next higher sample) by at least this much (m): half the 0.5 m robot radius of the paper's maps, so
  /// that ripples of the sampling do not add points.
  double prominence = 0.25;
};

/// Distance from p to the nearest obstacle of `index` or to the boundary of its bounds (0 if p is not free).
double clearance(const ObstacleIndex& index, const Vec2& p);

/// `path` with the clearance maxima of each segment inserted between its ends, in order.
std::vector<Vec2> withClearanceMaxima(const std::vector<Vec2>& path, const ObstacleIndex& index,
                                      const ClearanceSeedOptions& options = {});

}  // namespace stride
