#include "planner/corridor/rewire.h"

#include <cstdlib>

namespace stride {

std::optional<Corridor> rewire(const Corridor& c, const Vec2& y0, const Vec2& goal, double tol) {
  int best_m = -1, best_n = -1;
  for (int m = 0; m < c.size(); ++m) {
    if (!c.polytopes[m].polytope.contains(y0, tol)) continue;
    for (int n = 0; n < c.size(); ++n) {
      if (!c.polytopes[n].polytope.contains(goal, tol)) continue;
      if (best_m < 0 || std::abs(n - m) < std::abs(best_n - best_m)) best_m = m, best_n = n;
    }
  }
  if (best_m < 0) return std::nullopt;
  Corridor out;
  const int step = best_n >= best_m ? 1 : -1;
  for (int k = best_m;; k += step) {
    out.polytopes.push_back(c.polytopes[k]);
    if (k == best_n) break;
    // The waypoint between H_k and H_{k+step}: w_{max(k, k+step)} = waypoints[min(k, k+step)].
    const int w = std::min(k, k + step);
    out.waypoints.push_back(c.waypoints[w]);
    out.overlap_radius.push_back(c.overlap_radius[w]);
  }
  out.waypoints.push_back(goal);
  out.seed_path.push_back(y0);
  for (const auto& w : out.waypoints) out.seed_path.push_back(w);
  return out;
}

}  // namespace stride
