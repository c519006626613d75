// The support polygon of the stop: the hull (planner/geometry/polygon.h) against a brute-force check on random
// point sets, and the kept-inside point (control/gait/support_polygon.h) against bisection on the distance to the
// hull's boundary.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "control/gait/support_polygon.h"
#include "planner/geometry/polygon.h"

namespace stride::control {
namespace {

double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d e = b - a;
  const double s = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
  return (a + s * e - p).norm();
}

// Brute force: inside the hull (left of every counter-clockwise edge) and the distance to its boundary.
bool inside(const std::vector<Eigen::Vector2d>& h, const Eigen::Vector2d& p) {
  for (size_t i = 0; i < h.size(); ++i) {
    const Eigen::Vector2d e = h[(i + 1) % h.size()] - h[i], q = p - h[i];
    if (e.x() * q.y() - e.y() * q.x() < -1e-12) return false;
  }
  return true;
}
double depth(const std::vector<Eigen::Vector2d>& h, const Eigen::Vector2d& p) {
  double d = 1e9;
  for (size_t i = 0; i < h.size(); ++i) d = std::min(d, distanceToSegment(p, h[i], h[(i + 1) % h.size()]));
  return inside(h, p) ? d : -d;
}

TEST(ControlSupportPolygon, HullContainsEveryPointAndIsConvex) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Eigen::Vector2d> pts(3 + trial % 20);
    for (auto& p : pts) p = Eigen::Vector2d(u(rng), u(rng));
    const auto h = convexHull(pts);
    ASSERT_GE(h.size(), 3u);
    for (const auto& p : pts) EXPECT_TRUE(inside(h, p)) << "trial " << trial;
    for (size_t i = 0; i < h.size(); ++i) {  // strictly convex, counter-clockwise
      const Eigen::Vector2d a = h[(i + 1) % h.size()] - h[i], b = h[(i + 2) % h.size()] - h[(i + 1) % h.size()];
      EXPECT_GT(a.x() * b.y() - a.y() * b.x(), 0) << "trial " << trial;
    }
  }
}

TEST(ControlSupportPolygon, KeptInsideIsTheFarthestPointOfTheSegmentAtTheMargin) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1), m(0.0, 0.3);
  int moved = 0;
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<Eigen::Vector2d> pts(8);
    for (auto& p : pts) p = Eigen::Vector2d(u(rng), 0.5 * u(rng));
    const auto h = convexHull(pts);
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (const auto& v : h) centre += v / h.size();
    const Eigen::Vector2d p(2 * u(rng), 2 * u(rng));
    const double margin = m(rng);
    const Eigen::Vector2d k = keptInside(h, centre, p, margin);
    if (depth(h, centre) < margin) {
      EXPECT_EQ(k, centre);
      continue;
    }
    // Reference: bisection on s for the last point of centre + s (p - centre) at least `margin` deep.
    double lo = 0, hi = 1;
    if (depth(h, p) >= margin) lo = 1;
    for (int it = 0; it < 60 && lo < 1; ++it) {
      const double mid = 0.5 * (lo + hi);
      (depth(h, centre + mid * (p - centre)) >= margin ? lo : hi) = mid;
    }
    EXPECT_LT((k - (centre + lo * (p - centre))).norm(), 1e-9) << "trial " << trial;
    EXPECT_GE(depth(h, k), margin - 1e-9) << "trial " << trial;
    moved += lo < 1;
  }
  EXPECT_GT(moved, 100);  // the sample moves points, not only keeps them
}

}  // namespace
}  // namespace stride::control
