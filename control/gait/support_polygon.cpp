#include "control/gait/support_polygon.h"

#include <algorithm>

namespace stride::control {
namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

}  // namespace

std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(),
            [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (points.size() < 3) return points;
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  size_t k = 0;
  for (const auto& p : points) {  // lower chain
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {  // upper chain
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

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
