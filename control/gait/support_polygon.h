#pragma once
// A point kept a margin inside the support polygon of double support (the convex hull of the feet's sole corners,
// planner/geometry/polygon.h convexHull). Used by the stop (WalkingController's settle) to choose where the COM
// comes to rest.
#include <Eigen/Core>
#include <vector>

namespace stride::control {

/// `p` moved toward `centre` (which must lie inside the counter-clockwise convex `hull`) along the segment between
/// them, just enough to be `margin` inside every edge of the hull; `centre` itself when no point of the segment
/// is (the hull is narrower than 2 margin there).
Eigen::Vector2d keptInside(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& centre,
                           const Eigen::Vector2d& p, double margin);

}  // namespace stride::control
