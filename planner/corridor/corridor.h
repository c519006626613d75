#pragma once
// A safe corridor (paper Sec. III-A, (6)): polytopes H_0..H_{M-1} that pairwise intersect in sequence, and
// waypoints w_1..w_M with w_i in H_{i-1} ∩ H_i (the Chebyshev centre of the intersection) and w_M = goal.
#include <string>
#include <vector>

#include "planner/geometry/ellipse.h"
#include "planner/geometry/hpolytope.h"

namespace stride {

struct CorridorPolytope {
  HPolytope polytope;
  Ellipse ellipse;   ///< the MVIE IRIS ended with
  Vec2 seed{0, 0};   ///< the seed point Generate_Polytopes grew it from
};

struct Corridor {
  std::vector<CorridorPolytope> polytopes;  ///< H_0 .. H_{M-1}
  std::vector<Vec2> waypoints;              ///< M entries: waypoints[i] = w_{i+1}; the last is the goal
  std::vector<double> overlap_radius;       ///< M-1 entries: Chebyshev radius of H_i ∩ H_{i+1}
  std::vector<Vec2> seed_path;              ///< y0, p_1..p_K, goal

  int size() const { return static_cast<int>(polytopes.size()); }
  bool empty() const { return polytopes.empty(); }
};

}  // namespace stride
