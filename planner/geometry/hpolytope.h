#pragma once
// 2-D H-polytopes H = {y | P y <= b} (the paper's H_i, Sec. III-B-1). Rows of P are unit normals, so b - P y is the
// Euclidean distance of y to each face line.
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "planner/geometry/vec2.h"

namespace stride {

struct HPolytope {
  Eigen::Matrix<double, Eigen::Dynamic, 2> P;  ///< l x 2, unit rows
  Eigen::VectorXd b;                           ///< l

  int faces() const { return static_cast<int>(b.size()); }
  /// Adds the face a.y <= c (a need not be unit; it is normalized).
  void addFace(const Vec2& a, double c);
  /// addFace for each (a, c), in order, with one allocation.
  void addFaces(const std::vector<std::pair<Vec2, double>>& faces);
  /// Appends the row {y : a . y <= c} as given; `a` must already be a unit normal (e.g. read back from a file).
  void addUnitFace(const Vec2& a, double c);
  /// min_j (b_j - P_j y): positive inside, the distance to the nearest face line.
  double margin(const Vec2& y) const;
  bool contains(const Vec2& y, double tol = 0.0) const { return margin(y) >= -tol; }
};

/// The polytope of an axis-aligned box.
HPolytope boxPolytope(const Box2& box);

/// The vertices (counter-clockwise) of a bounded polytope, by clipping a box of half-size `extent` around the
/// origin; empty if the polytope is empty (or of zero area).
std::vector<Vec2> vertices(const HPolytope& h, double extent = 1e6);

/// The polytope without redundant faces: a face is kept iff it supports an edge of positive length of the
/// polygon `vertices(h)`. The set {P y <= b} is unchanged.
HPolytope withoutRedundantFaces(const HPolytope& h, double extent = 1e6);

/// Area of a polygon given by its vertices.
double polygonArea(const std::vector<Vec2>& v);

/// Parameter s in [0, 1] where the segment p1 + s (p2 - p1) leaves H (p1 must be in H); 1 if it never leaves.
/// Poly_Line_Intersect of the paper is p1 + s (p2 - p1).
double exitParameter(const HPolytope& h, const Vec2& p1, const Vec2& p2);

}  // namespace stride
