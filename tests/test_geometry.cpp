#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planner/geometry/hpolytope.h"
#include "planner/geometry/polyline.h"

using namespace stride;

TEST(HPolytope, BoxVertices) {
  auto v = vertices(boxPolytope(Box2{{0, 0}, {2, 1}}));
  EXPECT_NEAR(polygonArea(v), 2.0, 1e-12);
}

TEST(Polyline, SimplifiedPathsStayWithinTheToleranceAndDropMostPoints) {
  // A swaying walk (a Digit COM path: 0.3 m/s forward, +-3 cm lateral sway at 1.4 Hz, 50 Hz samples) and random
  // walks: every input point is within the tolerance of the result (brute force over its segments), the ends are
  // kept, and the sway path keeps far fewer points. A tolerance of 0 keeps every point that is not on a chord.
  std::mt19937_64 rng(5);
  std::normal_distribution<double> step(0, 0.02);
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<Vec2> pts;
    for (int i = 0; i < 2000; ++i) {
      const double t = i / 50.0;
      if (trial == 0) pts.push_back(Vec2(0.3 * t, 0.03 * std::sin(2 * M_PI * 1.4 * t)));
      else pts.push_back(pts.empty() ? Vec2(0, 0) : pts.back() + Vec2(0.005 + step(rng), step(rng)));
    }
    for (double tol : {0.0, 0.005, 0.02}) {
      const std::vector<Vec2> s = simplifyPolyline(pts, tol);
      ASSERT_GE(s.size(), 2u);
      EXPECT_EQ(s.front(), pts.front());
      EXPECT_EQ(s.back(), pts.back());
      for (const Vec2& p : pts) {
        double d = 1e9;
        for (size_t k = 1; k < s.size(); ++k) d = std::min(d, segmentDistance(p, s[k - 1], s[k]));
        EXPECT_LE(d, tol + 1e-12);
      }
      if (trial == 0 && tol == 0.005) EXPECT_LT(s.size(), pts.size() / 3) << s.size();
      if (tol == 0.0 && trial > 0) EXPECT_GT(s.size(), pts.size() * 9 / 10);  // random walks: few points on chords
    }
  }
}
