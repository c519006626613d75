#pragma once
// Exact checks of corridor geometry with CGAL's exact kernel (Epeck). Every polytope is taken exactly as stored,
// {y | P y <= b} with the double coefficients read as exact rationals; every polygon by its double vertices read
// exactly. Nothing is rounded on the way, so "obstacle-free" here means exactly obstacle-free for the constraint
// rows the MPC uses.
#include <string>
#include <vector>

#include "planner/corridor/corridor.h"
#include "planner/geometry/polygon.h"

namespace stride {

/// Area of the intersection of a polytope with a convex polygon (exact, returned rounded to double).
/// `positive` is set to whether the exact area is > 0.
double exactOverlapArea(const HPolytope& h, const ConvexPolygon& poly, bool* positive = nullptr);

/// Area of the intersection of two polytopes (exact, rounded); `positive` as above.
double exactOverlapArea(const HPolytope& a, const HPolytope& b, bool* positive = nullptr);

/// Exact test y ∈ {P y <= b} with margin 0 (closed set) or strictly inside (strict = true).
bool exactContains(const HPolytope& h, const Vec2& y, bool strict);

/// Exact test that `outer` contains the Minkowski sum raw ⊕ disc(r): for each edge line of the convex `outer`,
/// every vertex of `raw` lies on the inner side at distance >= r.
bool containsMinkowskiSum(const ConvexPolygon& outer, const ConvexPolygon& raw, double r);

/// Area of the union of the polytopes, by CGAL Boolean operations on their exact polygons.
double exactUnionArea(const std::vector<HPolytope>& polytopes);

/// The checks of a corridor against inflated obstacles, all exact.
struct CorridorCheck {
  bool obstacle_free = true;      ///< no polytope overlaps an inflated obstacle in positive area
  bool connected = true;          ///< consecutive polytopes overlap in positive area
  bool waypoints_inside = true;   ///< w_{i+1} strictly inside H_i and H_{i+1}; goal inside the last
  bool start_inside = true;       ///< y0 strictly inside H_0
  bool seeds_inside = true;       ///< each polytope's seed strictly inside it
  double worst_obstacle_overlap = 0;  ///< m^2, largest overlap area found
  std::string first_problem;          ///< human-readable description of the first failure
  bool ok() const { return obstacle_free && connected && waypoints_inside && start_inside && seeds_inside; }
};

CorridorCheck checkCorridorExact(const Corridor& corridor, const std::vector<ConvexPolygon>& inflated_obstacles,
                                 const Vec2& start);

}  // namespace stride
