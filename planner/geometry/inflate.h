#pragma once
// Obstacle inflation by the robot radius (paper Sec. III-A: Digit enclosed in a disc of radius 0.5 m).
#include "planner/geometry/polygon.h"

namespace stride {

struct InflateOptions {
  /// Largest angle (rad) covered by one polygon edge around a vertex's arc. Each arc of the exact Minkowski sum
  /// is replaced by tangent lines at most this far apart, so the outer polygon lies at most
  /// r (1 / cos(max_arc_step / 2) - 1) outside the exact sum: 1.96 % of r for the default pi/8 (22.5 degrees).
  double max_arc_step = M_PI / 8;
  /// Extra outward offset (m) so that containment of the exact sum also holds for the rounded vertex
  /// coordinates (coordinates of tens of metres round at ~1e-14 m); checked in exact arithmetic by the tests.
  double rounding_margin = 1e-9;
};

/// An outer polygonal approximation of poly ⊕ disc(r): every edge is tangent to the exact Minkowski sum, so the
/// result contains it. `poly` must be convex and counter-clockwise; the result is too.
ConvexPolygon inflate(const ConvexPolygon& poly, double r, const InflateOptions& options = {});

}  // namespace stride
