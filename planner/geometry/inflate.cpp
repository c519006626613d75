#include "planner/geometry/inflate.h"

#include <cmath>

namespace stride {

ConvexPolygon inflate(const ConvexPolygon& poly_in, double r, const InflateOptions& options) {
  const ConvexPolygon poly = simplified(poly_in);
  const auto& v = poly.vertices;
  const size_t n = v.size();
  ConvexPolygon out;
  if (r <= 0) return poly;
  for (size_t i = 0; i < n; ++i) {
    // Outward normals of the edges before and after vertex i (CCW: outward normal of edge e is (e.y, -e.x)).
    Vec2 e0 = v[i] - v[(i + n - 1) % n], e1 = v[(i + 1) % n] - v[i];
    double a0 = std::atan2(-e0.x(), e0.y()), a1 = std::atan2(-e1.x(), e1.y());
    double turn = a1 - a0;
    while (turn < 0) turn += 2 * M_PI;
    while (turn >= 2 * M_PI) turn -= 2 * M_PI;
    // The arc at vertex i spans [a0, a0 + turn]; cut it into m equal pieces, one polygon vertex per piece where
    // the tangent lines at the piece's ends meet: at distance r / cos(step / 2) along the piece's mid direction.
    int m = std::max(1, static_cast<int>(std::ceil(turn / options.max_arc_step - 1e-9)));
    double step = turn / m;
    double reach = (r + options.rounding_margin) / std::cos(step / 2);
    for (int j = 0; j < m; ++j) {
      double a = a0 + (j + 0.5) * step;
      out.vertices.push_back(v[i] + reach * Vec2(std::cos(a), std::sin(a)));
    }
  }
  return out;
}

}  // namespace stride
