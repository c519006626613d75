#pragma once
// Remark 1 of the paper: when a new start y0 and goal w_g both lie in the union of an existing corridor, the chain
// is "rewired" to H_m..H_n (or H_m, H_m-1, .., H_n) without running Algorithm 1 again.
#include <optional>

#include "planner/corridor/corridor.h"

namespace stride {

/// The sub-chain from the polytope containing y0 to the one containing goal (the pair with the fewest polytopes
/// between them), with the original waypoints between them and `goal` last; nullopt if y0 or goal lies outside
/// every polytope. `tol` is the containment tolerance (m).
std::optional<Corridor> rewire(const Corridor& corridor, const Vec2& y0, const Vec2& goal, double tol = 0.0);

}  // namespace stride
