// Bad or big input at scale, generated here: obstacles of many vertices are checked and simplified in (near)
// linear time, refused with the field and the problem when invalid, a map of 100,000 obstacles gets its seed
// path and corridor in seconds, and scenes above the size limits (SceneLimits) are refused naming the limit.
// Each test has a wall-clock bound that a quadratic stage would exceed by far.
#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "planner/core/input_error.h"
#include "planner/corridor/pipeline.h"
#include "planner/exact/exact_checks.h"
#include "planner/geometry/polygon.h"
#include "planner/scene/scene_io.h"
#include "tests/run_stride.h"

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

namespace {

std::string sceneText(int obstacles) {
  nlohmann::ordered_json j = sceneToJson([&] {
    Scene s;
    s.name = "squares";
    s.workspace = {{0, 0}, {100, 100}};
    s.robot_radius = 0.5;
    s.start = {1, 1}, s.goal = {99, 99};
    for (int i = 0; i < obstacles; ++i) {
      const Vec2 c(10 + 8 * (i % 10), 10 + 8 * (i / 10));
      s.static_obstacles.push_back(ConvexPolygon{{c, c + Vec2(1, 0), c + Vec2(1, 1), c + Vec2(0, 1)}});
    }
    return s;
  }());
  return j.dump();
}

}  // namespace

// The vertex bound counts all static obstacles together, is checked while reading (before the polygons are
// built) and by validateScene, and names the obstacle that crosses it and the limit; at the bound it is accepted.
TEST(InputScale, TheTotalVertexLimitNamesTheFieldAndTheLimit) {
  const std::string text = sceneText(5);  // 20 vertices
  EXPECT_EQ(parseScene(text, "a.json", SceneLimits{1u << 20, 20}).static_obstacles.size(), 5u);
  for (size_t limit : {19, 13, 3}) {
    try {
      parseScene(text, "a.json", SceneLimits{1u << 20, limit});
      ADD_FAILURE() << "accepted with max_total_vertices = " << limit;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "a.json");
      EXPECT_EQ(e.field(), "static_obstacles[" + std::to_string(limit / 4) + "].vertices");
      EXPECT_NE(e.problem().find("more than " + std::to_string(limit) + " vertices"), std::string::npos) << e.what();
      EXPECT_NE(e.problem().find("SceneLimits::max_total_vertices"), std::string::npos) << e.what();
    }
  }
  const Scene s = parseScene(text, "a.json");
  EXPECT_THROW(validateScene(s, "a.json", SceneLimits{1u << 20, 19}), InputError);
  EXPECT_NO_THROW(validateScene(s, "a.json", SceneLimits{1u << 20, 20}));
}

// A file above the byte limit is refused while it is read: by the library at a given limit, and by the CLI at the
// default 64 MiB (exit code 2, the file and the limit named, no output written).
TEST(InputScale, AFileAboveTheByteLimitIsRefusedWithExitCode2) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("stride_input_scale_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string small = (dir / "small.json").string(), big = (dir / "big.json").string();
  const std::string text = sceneText(5);
  {
    std::ofstream(small) << text;
  }
  EXPECT_EQ(loadScene(small, SceneLimits{text.size(), 1000}).static_obstacles.size(), 5u);
  try {
    loadScene(small, SceneLimits{text.size() - 1, 1000});
    ADD_FAILURE() << "accepted above max_file_bytes";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), small);
    EXPECT_NE(e.problem().find("more than " + std::to_string(text.size() - 1) + " bytes"), std::string::npos);
    EXPECT_NE(e.problem().find("SceneLimits::max_file_bytes"), std::string::npos);
  }
  {
    std::ofstream out(big);
    out << text;
    const std::string spaces(1 << 20, ' ');  // JSON whitespace: a valid scene, only too long
    for (int k = 0; k < 64; ++k) out << spaces;
  }
  const std::string output = (dir / "corridor.json").string();
  const test::StrideResult r = test::runStride("corridor '" + big + "' -q -o '" + output + "'");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(big), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("more than 67108864 bytes"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("SceneLimits::max_file_bytes"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(output));
  std::filesystem::remove_all(dir);
}
