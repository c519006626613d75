#pragma once
// Polygon construction helpers shared by the geometry tests.
#include <algorithm>
#include <vector>

#include "planner/geometry/hpolytope.h"

namespace stride::test {

/// Andrew's monotone chain; counter-clockwise, without collinear points.
inline std::vector<Vec2> convexHull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (p.size() < 3) return p;
  std::vector<Vec2> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

/// H-form of a CCW convex polygon: one face per edge, outward normal (e.y, -e.x).
inline HPolytope fromCcw(const std::vector<Vec2>& v) {
  HPolytope h;
  for (size_t i = 0, n = v.size(); i < n; ++i) {
    const Vec2 e = v[(i + 1) % n] - v[i];
    const Vec2 a(e.y(), -e.x());
    h.addFace(a, a.dot(v[i]));
  }
  return h;
}

}  // namespace stride::test
