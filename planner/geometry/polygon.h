#pragma once
// Convex polygons given by their vertices in counter-clockwise order (the scene's static obstacles).
#include <optional>
#include <string>
#include <vector>

#include "planner/geometry/vec2.h"

namespace stride {

struct ConvexPolygon {
  std::vector<Vec2> vertices;  ///< counter-clockwise, convex, at least 3 non-collinear points
};

/// Why `vertices` is not a valid convex counter-clockwise polygon, or nullopt if it is. Checked in this order:
/// "degenerate" (fewer than 3 distinct non-collinear points), "self-intersecting", "clockwise", "non-convex".
/// Repeated consecutive points and collinear vertices are allowed (they occur when maps are clipped).
/// Up to 64 vertices every pair of edges is tested (O(n^2)); above, the test is linear (every turn to the left
/// and one full turn in all), and a failing polygon of up to 2048 vertices is then diagnosed by pairs.
std::optional<std::string> polygonProblem(const std::vector<Vec2>& vertices);

/// Signed area (positive for counter-clockwise).
double signedArea(const std::vector<Vec2>& vertices);

/// The polygon without repeated and collinear vertices (relative tolerance 1e-12).
ConvexPolygon simplified(const ConvexPolygon& poly);

/// Convex hull (Andrew's monotone chain), counter-clockwise, without repeated or collinear points.
std::vector<Vec2> convexHull(std::vector<Vec2> points);

/// Axis-aligned bounding box.
Box2 boundingBox(const std::vector<Vec2>& points);

/// True if p is inside or on the boundary of the convex polygon (within `tol`).
bool contains(const ConvexPolygon& poly, const Vec2& p, double tol = 0.0);

/// Closest point of the convex polygon to p (p itself if inside).
Vec2 closestPoint(const ConvexPolygon& poly, const Vec2& p);

/// True if the closed segment [p, q] and the convex polygon share a point (separating-axis test).
bool segmentIntersects(const ConvexPolygon& poly, const Box2& poly_box, const Vec2& p, const Vec2& q);

/// The part of a convex polygon inside the half-plane a.x <= b (Sutherland-Hodgman step).
std::vector<Vec2> clipByHalfPlane(const std::vector<Vec2>& poly, const Vec2& a, double b);

}  // namespace stride
