#pragma once
// Polyline simplification (Ramer-Douglas-Peucker, Ramer 1972 / Douglas & Peucker 1973): the fewest-vertex subset
// found by recursive splitting at the farthest point, such that every input point lies within `tolerance` of the
// output polyline. Used where long paths are drawn (a Digit run's COM path: thousands of control-tick samples).
#include <vector>

#include "planner/geometry/vec2.h"

namespace stride {

/// A subsequence of `points` that keeps the first and the last point and every point farther than `tolerance` (m)
/// from the chord of its recursion interval; every input point is within `tolerance` of the result.
std::vector<Vec2> simplifyPolyline(const std::vector<Vec2>& points, double tolerance);

/// Distance from p to the segment [a, b].
double segmentDistance(const Vec2& p, const Vec2& a, const Vec2& b);

}  // namespace stride
