#pragma once
// Polygon construction helpers shared by the geometry tests.
#include <algorithm>
#include <vector>

#include "planner/geometry/hpolytope.h"
#include "planner/geometry/polygon.h"

namespace stride::test {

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
