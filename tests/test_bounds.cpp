// Bounded work (docs/RELIABILITY.md): the corridor pipeline with its default options on an unreachable goal and on
// a map with 2000 obstacles returns a reported outcome within a stated time bound, never hangs; `stride corridor`
// on the unreachable scene exits with code 3.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <random>

#include "planner/corridor/pipeline.h"
#include "planner/exact/exact_checks.h"
#include "planner/scene/scene_io.h"

namespace stride {
namespace {

namespace fs = std::filesystem;

ConvexPolygon rect(double x0, double y0, double x1, double y1) { return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}}; }

/// 10 m x 10 m, the goal in the top-right corner walled in by an L of two walls that reach the workspace edge.
Scene unreachableScene() {
  Scene s;
  s.name = "walled-in-goal";
  s.workspace = {{0, 0}, {10, 10}};
  s.robot_radius = 0.5;
  s.start = {1, 1};
  s.goal = {9, 9};
  s.static_obstacles = {rect(7.0, 6.5, 7.4, 10.0), rect(7.0, 6.5, 10.0, 6.9)};
  return s;
}

/// 100 m x 100 m with 2000 small squares at seeded random places (none near the start or the goal).
Scene clutter2000() {
  Scene s;
  s.name = "clutter2000";
  s.workspace = {{0, 0}, {100, 100}};
  s.robot_radius = 0.25;
  s.start = {2, 2};
  s.goal = {98, 98};
  std::mt19937 rng(2000);
  std::uniform_real_distribution<double> u(0.0, 99.7);
  while (s.static_obstacles.size() < 2000) {
    const Vec2 c(u(rng), u(rng));
    if ((c - s.start).norm() < 2 || (c - s.goal).norm() < 2) continue;
    s.static_obstacles.push_back(rect(c.x(), c.y(), c.x() + 0.3, c.y() + 0.3));
  }
  return s;
}

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The stated bounds are iteration counts (RRT* max_iterations, max_polytopes x IRIS max_iterations), no wall clock
// by default; a generous time that a hang would exceed.
constexpr double kBoundSeconds = 15.0;

TEST(Bounds, UnreachableGoalIsAReportedFailureWithinTheIterationBound) {
  const Scene s = unreachableScene();
  validateScene(s, "unreachable");
  for (const SeedPathMethod method : {SeedPathMethod::RrtStar, SeedPathMethod::ThetaStar}) {
    CorridorPipelineOptions opt;  // default bounds
    opt.seed_path.method = method;
    const auto t0 = std::chrono::steady_clock::now();
    auto res = buildCorridorForScene(s, opt);
    const double t = seconds(t0);
    EXPECT_FALSE(res.ok);
    EXPECT_FALSE(res.seed_path.found);
    EXPECT_NE(res.reason.find("no seed path"), std::string::npos) << res.reason;
    if (method == SeedPathMethod::RrtStar) {
      EXPECT_LE(res.seed_path.iterations, opt.seed_path.max_iterations);
      EXPECT_NE(res.reason.find("the Theta* seed path searches its grid to the end"), std::string::npos) << res.reason;
    } else {
      EXPECT_NE(res.reason.find("the goal is unreachable"), std::string::npos) << res.reason;
    }
    EXPECT_LT(t, kBoundSeconds) << "took " << t << " s";
    std::printf("[ bounds ] unreachable goal, %s: %.3f s, %d iterations: %s\n", toString(method), t,
                res.seed_path.iterations, res.reason.c_str());
  }
}

TEST(Bounds, UnreachableGoalHitsTheWallClockLimitWhenIterationsAreUnbounded) {
  // The opt-in wall-clock bound: with an iteration budget that cannot be used up in time, time_limit stops RRT*.
  const Scene s = unreachableScene();
  CorridorPipelineOptions opt;
  opt.seed_path.method = SeedPathMethod::RrtStar;
  opt.seed_path.iterations = 1 << 30;
  opt.seed_path.max_iterations = 1 << 30;
  opt.seed_path.time_limit = 0.5;
  const auto t0 = std::chrono::steady_clock::now();
  auto res = buildCorridorForScene(s, opt);
  const double t = seconds(t0);
  EXPECT_FALSE(res.ok);
  EXPECT_NE(res.reason.find("time limit"), std::string::npos) << res.reason;
  EXPECT_GE(t, 0.5);
  EXPECT_LT(t, 0.5 + 2.0) << "took " << t << " s";
}

TEST(Bounds, TwoThousandObstaclesReturnWithinTheBound) {
  const Scene s = clutter2000();
  validateScene(s, "clutter2000");
  const CorridorPipelineOptions opt;  // default bounds
  const auto t0 = std::chrono::steady_clock::now();
  auto res = buildCorridorForScene(s, opt);
  const double t = seconds(t0);
  EXPECT_LT(t, kBoundSeconds) << "took " << t << " s";
  if (res.ok) {
    auto chk = checkCorridorExact(res.corridor.corridor, res.obstacles.polygons, s.start);
    EXPECT_TRUE(chk.ok()) << chk.first_problem;
    EXPECT_LE(res.corridor.corridor.size(), opt.corridor.max_polytopes);
  } else {
    EXPECT_FALSE(res.reason.empty());
  }
  std::printf("[ bounds ] 2000 obstacles: %s in %.3f s (seed path %.0f ms, corridor %.0f ms, %d polytopes, %d IRIS "
              "calls)%s%s\n",
              res.ok ? "corridor" : "failure", t, res.timing.seed_path_ms, res.timing.corridor_ms,
              res.corridor.corridor.size(), res.corridor.iris_calls, res.ok ? "" : ": ", res.reason.c_str());
}

TEST(Bounds, CliCorridorOnAnUnreachableGoalExitsWith3) {
  const fs::path dir = fs::temp_directory_path() / ("stride-bounds-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string scene = (dir / "unreachable.json").string(), out = (dir / "corridor.json").string();
  saveScene(unreachableScene(), scene);
  const std::string cmd = std::string("'") + STRIDE_EXE + "' corridor '" + scene + "' -o '" + out + "' -q 2>/dev/null";
  const auto t0 = std::chrono::steady_clock::now();
  const int status = std::system(cmd.c_str());
  const double t = seconds(t0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  EXPECT_FALSE(fs::exists(out));  // no corridor file on failure
  EXPECT_LT(t, kBoundSeconds);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace stride
