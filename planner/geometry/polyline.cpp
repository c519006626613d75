#include "planner/geometry/polyline.h"

#include <algorithm>
#include <utility>

namespace stride {

double segmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  const double u = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + u * d)).norm();
}

std::vector<Vec2> simplifyPolyline(const std::vector<Vec2>& points, double tolerance) {
  if (points.size() <= 2) return points;
  std::vector<char> keep(points.size(), 0);
  keep.front() = keep.back() = 1;
  std::vector<std::pair<size_t, size_t>> stack{{0, points.size() - 1}};  // explicit: no recursion depth limit
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    double worst = -1;
    size_t k = i;
    for (size_t m = i + 1; m < j; ++m) {
      const double d = segmentDistance(points[m], points[i], points[j]);
      if (d > worst) worst = d, k = m;
    }
    if (worst <= tolerance) continue;
    keep[k] = 1;
    stack.push_back({i, k});
    stack.push_back({k, j});
  }
  std::vector<Vec2> out;
  for (size_t m = 0; m < points.size(); ++m)
    if (keep[m]) out.push_back(points[m]);
  return out;
}

}  // namespace stride
