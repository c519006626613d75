#include <gtest/gtest.h>

#include "planner/geometry/hpolytope.h"

using namespace stride;

TEST(HPolytope, BoxVertices) {
  auto v = vertices(boxPolytope(Box2{{0, 0}, {2, 1}}));
  EXPECT_NEAR(polygonArea(v), 2.0, 1e-12);
}
