#pragma once
// Chebyshev_Center of the paper (Sec. III-A, footnote 2): the centre of the largest disc inscribed in H_1 ∩ H_2,
// by the LP  max r  s.t.  P_j y + |P_j| r <= b_j  over the faces of both polytopes.
#include <optional>

#include "planner/geometry/hpolytope.h"

namespace stride {

struct ChebyshevBall {
  Vec2 center = Vec2::Zero();
  /// Radius of the largest inscribed disc. Negative when the polytopes are disjoint: then -radius is how far
  /// both would have to grow (every face pushed out) to touch.
  double radius = 0;
};

/// Largest disc in a single polytope; nullopt if the LP fails (unbounded polytope, iteration limit).
std::optional<ChebyshevBall> chebyshevBall(const HPolytope& h);

/// Largest disc in h1 ∩ h2 (radius < 0: disjoint); nullopt if the LP fails.
std::optional<ChebyshevBall> chebyshevBall(const HPolytope& h1, const HPolytope& h2);

}  // namespace stride
