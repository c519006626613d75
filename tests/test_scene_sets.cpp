// Generated scene sets (`stride gen-maps`) and the Digit benchmark over a folder (`stride bench digit`), through the
// CLI: options are honoured, output is deterministic, bad input is reported by name.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "planner/geometry/ellipse_distance.h"
#include "planner/scene/crossing_scenes.h"
#include "planner/scene/map_generator.h"
#include "planner/scene/scene_io.h"
#include "planner/scene/traffic_scenes.h"

namespace fs = std::filesystem;
using namespace stride;

namespace {

int rc(const std::string& args) {
  return WEXITSTATUS(std::system((std::string(STRIDE_EXE) + " " + args + " 2>/dev/null >/dev/null").c_str()));
}

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("stride-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(GenMaps, OptionsShapeEverySceneAndTheOutputIsDeterministic) {
  const fs::path a = freshDir("genmaps-a"), b = freshDir("genmaps-b");
  const std::string opts = " --size 16 --count 9 --coverage 0.2 --per-type 2 --moving 2 --seed 5 -q";
  ASSERT_EQ(rc("gen-maps --out " + a.string() + opts), 0);
  ASSERT_EQ(rc("gen-maps --out " + b.string() + opts), 0);
  int files = 0;
  for (const auto& e : fs::directory_iterator(a)) {
    ++files;
    EXPECT_EQ(slurp(e.path()), slurp(b / e.path().filename())) << e.path();
    const Scene s = loadScene(e.path().string());
    EXPECT_TRUE(s.workspace.max == Vec2(16, 16));
    EXPECT_EQ(s.static_obstacles.size(), 9u);
    EXPECT_NEAR(coverageFraction(s), 0.2, 0.011) << s.name;
    EXPECT_TRUE(s.goal == Vec2(14, 14));
    EXPECT_LE(s.moving_obstacles.size(), 2u);
    EXPECT_GE(s.moving_obstacles.size(), 1u) << s.name;  // a disc is left out only where none fits
    for (const MovingObstacle& o : s.moving_obstacles) {
      const double speed = (o.path[1].p - o.path[0].p).norm() / (o.path[1].t - o.path[0].t);
      EXPECT_GE(speed, 0.2 - 1e-9);
      EXPECT_LE(speed, 0.4 + 1e-9);
    }
  }
  EXPECT_EQ(files, 6);  // 3 types x 1 count x 2
  fs::remove_all(a), fs::remove_all(b);
}

TEST(GenMaps, CrossingRoomsPerTypeWithFixedCountsAndDiscs) {
  const fs::path d = freshDir("genmaps-crossing");
  ASSERT_EQ(rc("gen-maps --family crossing --out " + d.string() + " --types rect,poly --per-type 2 --count 10 "
               "--moving 1 --seed 3 -q"), 0);
  int files = 0;
  for (const auto& e : fs::directory_iterator(d)) {
    ++files;
    const Scene s = loadScene(e.path().string());
    EXPECT_EQ(s.static_obstacles.size(), 10u) << s.name;
    EXPECT_EQ(s.moving_obstacles.size(), 1u) << s.name;
    EXPECT_GE(s.workspace.max.x(), 10);
    EXPECT_LE(s.workspace.max.x(), 15);
  }
  EXPECT_EQ(files, 4);
  // "random" draws each room's type: the rooms of generateCrossingScene with the default options.
  const fs::path r = freshDir("genmaps-random");
  ASSERT_EQ(rc("gen-maps --family crossing --out " + r.string() + " --types random --per-type 2 --seed 3 -q"), 0);
  for (int i = 0; i < 2; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "crossing-%03d.json", i);
    EXPECT_TRUE(loadScene((r / name).string()) == generateCrossingScene(i, 3)) << name;
  }
  fs::remove_all(r);
  EXPECT_EQ(rc("gen-maps --out " + d.string() + " --types random"), 2);
  EXPECT_EQ(rc("gen-maps --family crossing --out " + d.string() + " --counts 3"), 2);
  EXPECT_EQ(rc("gen-maps --out " + d.string() + " --coverage 0.9"), 2);
  EXPECT_EQ(rc("gen-maps --out " + d.string() + " --types hexagon"), 2);
  fs::remove_all(d);
}

TEST(BenchDigit, ABadSceneIsReportedByNameAndTheOthersRun) {
  const fs::path d = freshDir("bench-digit"), out = d / "out" / "results.json";
  Scene s;
  s.name = "short-walk";
  s.workspace = Box2{{0, 0}, {5, 3}};
  s.start = Vec2(1, 1.5);
  s.goal = Vec2(2.6, 1.5);
  saveScene(s, (d / "a.json").string());
  std::ofstream(d / "b.json") << "{\"format\": \"sc-scene/1\", \"name\": 3}";
  fs::create_directories(out.parent_path());
  EXPECT_EQ(rc("bench digit --maps " + d.string() + " -o " + out.string() + " --png " + (d / "out" / "p.png").string() +
               " --jobs 2 -q"),
            2);
  const nlohmann::json j = nlohmann::json::parse(slurp(out)), single = j;
  ASSERT_EQ(j["runs"].size(), 2u);
  EXPECT_EQ(j["bad_scenes"], 1);
  EXPECT_EQ(j["runs"][0]["scene"], "short-walk");
  EXPECT_EQ(j["runs"][0]["digit"]["outcome"], "reached");
  EXPECT_GT(j["runs"][0]["digit"]["mean_speed"].get<double>(), 0.05);
  EXPECT_GT(j["runs"][0]["digit"]["max_tracking_error_startup"].get<double>(), 0);
  EXPECT_NE(j["runs"][1]["error"].get<std::string>().find("b.json"), std::string::npos) << j["runs"][1];
  EXPECT_TRUE(fs::exists(d / "out" / "p.png"));
  // Shards: the second of two holds only b.json; an empty folder and a bad shard are input errors.
  EXPECT_EQ(rc("bench digit --maps " + d.string() + " --shard 2/2 -o " + out.string() + " -q"), 2);
  EXPECT_EQ(nlohmann::json::parse(slurp(out))["runs"].size(), 1u);
  // The two shards' --items merged: the single run's JSON (but the wall times)
  const std::string items = (d / "items").string(), merged = (d / "out" / "merged.json").string();
  EXPECT_EQ(rc("bench digit --maps " + d.string() + " --shard 1/2 --items " + items + " -q"), 0);
  EXPECT_EQ(rc("bench digit --maps " + d.string() + " --shard 2/2 --items " + items + " -q"), 2);
  EXPECT_EQ(rc("bench merge " + items + " -q -o " + merged), 2);  // the bad scene, as the bench
  nlohmann::json a = single, b = nlohmann::json::parse(slurp(merged));
  a["runs"][0]["digit"].erase("wall_time"), b["runs"][0]["digit"].erase("wall_time");
  EXPECT_EQ(b, a);
  EXPECT_EQ(rc("bench digit --maps " + d.string() + " --shard 3/2 -q"), 2);
  fs::create_directories(d / "empty");
  EXPECT_EQ(rc("bench digit --maps " + (d / "empty").string() + " -q"), 2);
  fs::remove_all(d);
}

TEST(ParkedObstacles, TheEnclosingPolygonContainsTheEllipseAndOnlyRestingDiscsCount) {
  MovingObstacle o;
  o.semi_axes = Vec2(0.7, 0.3);
  o.path = {{2, Vec2(1, 1), 0.3}, {6, Vec2(4, 2), 1.1}};
  for (int sides : {3, 8, 16}) {
    const ConvexPolygon p = enclosingPolygon(o, o.poseAt(6), sides);
    ASSERT_EQ(static_cast<int>(p.vertices.size()), sides);
    EXPECT_FALSE(polygonProblem(p.vertices)) << *polygonProblem(p.vertices);
    const ObstaclePose q = o.poseAt(6);
    double worst = -1;
    for (int k = 0; k < 720; ++k) {  // the ellipse's boundary, inside the polygon (signed distance <= 0)
      const double a = 2 * M_PI * k / 720;
      const Vec2 e(o.semi_axes.x() * std::cos(a), o.semi_axes.y() * std::sin(a));
      const Vec2 y = q.center + Vec2(std::cos(q.yaw) * e.x() - std::sin(q.yaw) * e.y(),
                                     std::sin(q.yaw) * e.x() + std::cos(q.yaw) * e.y());
      worst = std::max(worst, polygonSignedDistance(p, y));
    }
    EXPECT_LE(worst, 1e-12) << sides << " sides";
    if (sides == 16) {
      EXPECT_GT(worst, -0.02);  // and hugs it: 16 sides overshoot a 0.7 m axis by 1.4 %
    }
  }
  EXPECT_FALSE(parkedFrom(o, 5.9));
  EXPECT_TRUE(parkedFrom(o, 6));
  Scene s;
  s.moving_obstacles = {o};
  EXPECT_EQ(withParkedObstacles(s, 5).static_obstacles.size(), 0u);
  EXPECT_EQ(withParkedObstacles(s, 7).static_obstacles.size(), 1u);
  EXPECT_EQ(withParkedObstacles(s, 7).moving_obstacles.size(), 1u);
  o.loop = LoopMode::PingPong;  // never at rest
  s.moving_obstacles = {o};
  EXPECT_EQ(withParkedObstacles(s, 100).static_obstacles.size(), 0u);
}

TEST(GenMaps, ADiscThatPassesOnceComesToRestWhereTheRoomStaysPassable) {
  // Over 60 crossing rooms: with every disc that passes once counted, at rest, as a static obstacle, a start-to-goal
  // path with the generator's clearance still exists (the robot is never walled in by a disc that parked).
  int once = 0;
  for (int i = 0; i < 60; ++i) {
    const Scene s = generateCrossingScene(i, 31);
    double end = 0;
    for (const MovingObstacle& o : s.moving_obstacles)
      if (o.loop == LoopMode::Once) ++once, end = std::max(end, o.path.back().t);
    EXPECT_TRUE(passable(withParkedObstacles(s, end), MapGenOptions{}.passage_clearance)) << s.name;
  }
  EXPECT_GE(once, 20);
}

namespace {

/// Points on the boundary of o's ellipse at pose q.
std::vector<Vec2> ellipseBoundary(const MovingObstacle& o, const ObstaclePose& q, int n = 48) {
  std::vector<Vec2> pts;
  const Vec2 ex(std::cos(q.yaw), std::sin(q.yaw)), ey(-ex.y(), ex.x());
  for (int k = 0; k < n; ++k) {
    const double a = 2 * M_PI * k / n;
    pts.push_back(q.center + o.semi_axes.x() * std::cos(a) * ex + o.semi_axes.y() * std::sin(a) * ey);
  }
  return pts;
}

}  // namespace

TEST(GenMaps, TrafficObstaclesMoveSmoothlyClearOfWallsObstaclesStartAndGoal) {
  // 80 traffic rooms, 20 of each motion, every obstacle sampled every 0.05 s over two of its periods: its ellipse
  // stays inside the room and out of every static obstacle, never jumps (also where a repeated loop starts over),
  // faces its way of motion while it moves, starts clear of the robot at the start and never comes within 1 m of
  // the robot's disc at the goal; with those at rest that come to rest, the room stays passable.
  for (TrafficMotion motion : kTrafficMotions) {
    TrafficSceneOptions opt;
    opt.motion = motion;
    int placed = 0;
    for (int i = 0; i < 20; ++i) {
      const Scene s = generateTrafficScene(i, 61, opt);
      placed += !s.moving_obstacles.empty();
      for (size_t j = 0; j < s.moving_obstacles.size(); ++j) {
        const MovingObstacle& o = s.moving_obstacles[j];
        const std::string what = s.name + " obstacle " + std::to_string(j) + " (" + toString(motion) + ")";
        EXPECT_GE(o.semi_axes.x(), opt.min_semi_axis);
        EXPECT_LE(o.semi_axes.x(), opt.max_semi_axis);
        EXPECT_LE(o.semi_axes.y(), o.semi_axes.x());
        EXPECT_GT(movingClearance(s, static_cast<int>(j), s.start, 0), 1.0 - 1e-9) << what;
        const double t0 = o.path.front().t, period = o.path.back().t - t0, dt = 0.05;
        ObstaclePose last = o.poseAt(0);
        for (double t = dt; t < t0 + 2 * period + 1; t += dt) {
          const ObstaclePose q = o.poseAt(t);
          ASSERT_LE((q.center - last.center).norm(), opt.max_speed * dt + 1e-9) << what << " at " << t;
          ASSERT_LE(std::abs(std::remainder(q.yaw - last.yaw, M_PI)), 1.0 * dt + 1e-9) << what << " at " << t;
          if ((q.center - last.center).norm() > 1e-6 && std::abs(q.yaw - last.yaw) < 1e-9) {  // moved, no turn
            const Vec2 v = q.center - last.center;
            ASSERT_NEAR(std::remainder(std::atan2(v.y(), v.x()) - q.yaw, M_PI), 0, 1e-6) << what << " at " << t;
          }
          for (const Vec2& b : ellipseBoundary(o, q)) {
            ASSERT_TRUE(s.workspace.contains(b)) << what << " leaves the room at " << t;
            for (const auto& poly : s.static_obstacles)
              ASSERT_GT(polygonSignedDistance(poly, b), 0) << what << " enters a static obstacle at " << t;
          }
          ASSERT_GT(movingClearance(s, static_cast<int>(j), s.goal, t), 1.0 - 1e-9) << what << " at " << t;
          last = q;
        }
      }
      EXPECT_TRUE(passable(withParkedObstacles(s, std::numeric_limits<double>::infinity()),
                           MapGenOptions{}.passage_clearance)) << s.name;
    }
    EXPECT_GE(placed, 18) << toString(motion);
  }
}

TEST(GenMaps, TrafficRoomsThroughTheCliAreTheGeneratorsAndBadMotionsAreRefused) {
  const fs::path d = freshDir("genmaps-traffic");
  ASSERT_EQ(rc("gen-maps --family traffic --out " + d.string() + " --types random --per-type 3 --seed 5 -q"), 0);
  for (int i = 0; i < 3; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "traffic-%03d.json", i);
    EXPECT_TRUE(loadScene((d / name).string()) == generateTrafficScene(i, 5)) << name;
  }
  const fs::path p = freshDir("genmaps-patrol");
  ASSERT_EQ(rc("gen-maps --family traffic --out " + p.string() + " --motion patrol --moving 2 -q"), 0);
  int files = 0;
  for (const auto& e : fs::directory_iterator(p)) {
    const Scene s = loadScene(e.path().string());
    ++files;
    EXPECT_LE(s.moving_obstacles.size(), 2u);
    for (const auto& o : s.moving_obstacles) EXPECT_EQ(o.loop, LoopMode::Repeat) << s.name;
  }
  EXPECT_EQ(files, 3);  // one room per map type
  EXPECT_EQ(rc("gen-maps --family traffic --out " + d.string() + " --motion zigzag"), 2);
  EXPECT_EQ(rc("gen-maps --family crossing --out " + d.string() + " --motion patrol"), 2);
  fs::remove_all(d);
  fs::remove_all(p);
}
