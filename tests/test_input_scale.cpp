// Bad or big input at scale, generated here: obstacles of many vertices are checked and simplified in (near)
// linear time, refused with the field and the problem when invalid, and a map of 100,000 obstacles gets its seed
// path and corridor in seconds. Each test has a wall-clock bound that a quadratic stage would exceed by far.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "planner/core/input_error.h"
#include "planner/corridor/pipeline.h"
#include "planner/exact/exact_checks.h"
#include "planner/geometry/polygon.h"
#include "planner/scene/scene_io.h"

using namespace stride;

namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<Vec2> circle(const Vec2& c, double r, int n) {
  std::vector<Vec2> v;
  for (int k = 0; k < n; ++k) v.push_back(c + r * Vec2(std::cos(2 * M_PI * k / n), std::sin(2 * M_PI * k / n)));
  return v;
}

// A square of side 2 with `per_edge` collinear points on each edge.
std::vector<Vec2> denseSquare(int per_edge) {
  const Vec2 corners[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  std::vector<Vec2> v;
  for (int e = 0; e < 4; ++e)
    for (int k = 0; k < per_edge; ++k)
      v.push_back(corners[e] + (corners[(e + 1) % 4] - corners[e]) * (static_cast<double>(k) / per_edge));
  return v;
}

}  // namespace

TEST(InputScale, ConvexObstaclesOfManyVerticesAreAcceptedAndSimplifiedQuickly) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<Vec2> round = circle({0, 0}, 5, 200000);
  EXPECT_FALSE(polygonProblem(round).has_value());
  const std::vector<Vec2> square = denseSquare(50000);
  EXPECT_FALSE(polygonProblem(square).has_value());
  EXPECT_EQ(simplified(ConvexPolygon{square}).vertices.size(), 4u);  // 199,996 collinear vertices removed
  EXPECT_LT(secondsSince(t0), 5.0);
}

TEST(InputScale, InvalidObstaclesOfManyVerticesAreRefusedWithTheirFieldAndProblem) {
  std::vector<Vec2> dented = circle({20, 20}, 5, 100000);
  dented[500] *= 0.999;  // one reflex vertex
  const auto problem = polygonProblem(dented);
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->find("reflex vertex 500"), std::string::npos) << *problem;
  std::vector<Vec2> twice = circle({20, 20}, 5, 50000);
  const std::vector<Vec2> again = twice;
  twice.insert(twice.end(), again.begin(), again.end());  // around two times
  ASSERT_TRUE(polygonProblem(twice).has_value());
  EXPECT_NE(polygonProblem(twice)->find("turn 2 times"), std::string::npos) << *polygonProblem(twice);
  const std::vector<Vec2> round = circle({20, 20}, 5, 100000);
  const std::vector<Vec2> clockwise(round.rbegin(), round.rend());
  EXPECT_NE(polygonProblem(clockwise).value_or("").find("clockwise"), std::string::npos);

  Scene s;
  s.workspace = {{0, 0}, {50, 50}};
  s.robot_radius = 0.5;
  s.start = {2, 2}, s.goal = {48, 48};
  s.static_obstacles = {ConvexPolygon{circle({10, 30}, 2, 8)}, ConvexPolygon{dented}};
  const auto t0 = std::chrono::steady_clock::now();
  try {
    parseScene(sceneToJson(s).dump(), "big.json");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "big.json");
    EXPECT_EQ(e.field(), "static_obstacles[1].vertices");
    EXPECT_NE(e.problem().find("reflex vertex 500"), std::string::npos) << e.problem();
  }
  EXPECT_LT(secondsSince(t0), 5.0);
}

// 100,000 small squares on a 1 m lattice off the diagonal band |x - y| <= 6 of a 330 m map, and a wall across the
// band that leaves a 6 m gap on its lower side: Theta* on the 0.2 m grid, then Algorithm 1 through the obstacle index.
TEST(InputScale, AMapOf100000ObstaclesGetsItsSeedPathAndCorridorInSeconds) {
  Scene s;
  s.name = "lattice-100000";
  s.workspace = {{0, 0}, {330, 330}};
  s.robot_radius = 0.5;
  s.start = {3, 3}, s.goal = {327, 327};
  for (int i = 1; i < 330 && s.static_obstacles.size() < 100000; ++i)
    for (int j = 1; j < 330 && s.static_obstacles.size() < 100000; ++j)
      if (std::abs(i - j) > 6) {
        const Vec2 c(i, j);
        s.static_obstacles.push_back(ConvexPolygon{{c + Vec2(-0.1, -0.1), c + Vec2(0.1, -0.1), c + Vec2(0.1, 0.1),
                                                    c + Vec2(-0.1, 0.1)}});
      }
  ASSERT_EQ(s.static_obstacles.size(), 100000u);
  s.static_obstacles.push_back(ConvexPolygon{{{160, 161}, {161, 161}, {161, 175}, {160, 175}}});
  const auto t0 = std::chrono::steady_clock::now();
  validateScene(s, "generated");
  CorridorPipelineOptions opt;
  opt.seed_path.method = SeedPathMethod::ThetaStar;
  const CorridorPipelineResult res = buildCorridorForScene(s, opt);
  const double seconds = secondsSince(t0);
  ASSERT_TRUE(res.ok) << res.reason;
  EXPECT_GT(res.seed_path.path.size(), 2u);  // the straight line is blocked by the wall
  EXPECT_GE(res.corridor.corridor.size(), 2);
  EXPECT_LT(seconds, 10.0);
  const CorridorCheck exact = checkCorridorExact(res.corridor.corridor, res.obstacles.polygons, s.start);
  EXPECT_TRUE(exact.ok()) << exact.first_problem;
  std::printf("100,001 obstacles: seed path %.0f ms, corridor %.0f ms (%d polytopes), %.1f s in all\n",
              res.timing.seed_path_ms, res.timing.corridor_ms, res.corridor.corridor.size(), seconds);
}
