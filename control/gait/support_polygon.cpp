#include "control/gait/support_polygon.h"

#include <algorithm>

namespace stride::control {
Eigen::Vector2d keptInside(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& centre,
                           const Eigen::Vector2d& p, double margin) {
  // The largest s in [0, 1] with centre + s (p - centre) at least `margin` inside each edge: n.x <= n.a - margin
  // for the outward unit normal n of the edge a -> b.
  double s = 1;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d& a = hull[i];
    const Eigen::Vector2d e = hull[(i + 1) % hull.size()] - a;
    if (e.norm() == 0) continue;
    const Eigen::Vector2d n = Eigen::Vector2d(e.y(), -e.x()).normalized();
    const double room = n.dot(a - centre) - margin;  // how far centre may move along n
    if (room <= 0) return centre;
    const double along = n.dot(p - centre);
    if (along > room) s = std::min(s, room / along);
  }
  return centre + s * (p - centre);
}

}  // namespace stride::control
