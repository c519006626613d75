// Property tests of the corridor planner over the sample maps and generated maps: every check is exact (CGAL)
// where geometry is concerned (planner/exact/exact_checks.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <random>

#include "planner/core/input_error.h"
#include "planner/corridor/corridor_io.h"
#include "planner/corridor/pipeline.h"
#include "planner/corridor/rewire.h"
#include "planner/corridor/trace.h"
#include "planner/exact/exact_checks.h"
#include "planner/scene/map_generator.h"
#include "planner/scene/scene_io.h"

using namespace stride;

namespace {

const std::vector<Scene>& testScenes() {
  static std::vector<Scene> scenes = [] {
    std::vector<Scene> out;
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(STRIDE_SAMPLE_MAPS))
      if (e.path().extension() == ".json") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) out.push_back(loadScene(f));
    // Generated maps of every type, seeds independent of the sample maps.
    for (MapType t : {MapType::Rect, MapType::RotRect, MapType::Poly})
      for (int count : {30, 60}) out.push_back(generateMap(t, count, 0, 4242));
    return out;
  }();
  return scenes;
}

Scene doorScene() {
  // Two rooms joined by a 1 m door in a wall at x = 10: polytopes grown in either room do not intersect, so
  // Intersecting_Polytopes has to bridge through the door (paper Fig. 3).
  Scene s;
  s.name = "door";
  s.workspace = {{0, 0}, {20, 10}};
  s.robot_radius = 0.3;
  s.start = {5, 5};
  s.goal = {15, 5};
  s.static_obstacles.push_back(ConvexPolygon{{{9.8, 0}, {10.2, 0}, {10.2, 4.5}, {9.8, 4.5}}});
  s.static_obstacles.push_back(ConvexPolygon{{{9.8, 5.5}, {10.2, 5.5}, {10.2, 10}, {9.8, 10}}});
  return s;
}

}  // namespace

TEST(Corridor, ExactlyValidOnSampleAndGeneratedMaps) {
  int maps = 0;
  for (const Scene& s : testScenes()) {
    auto res = buildCorridorForScene(s, CorridorPipelineOptions{});
    ASSERT_TRUE(res.ok) << s.name << ": " << res.reason;
    const Corridor& c = res.corridor.corridor;
    auto chk = checkCorridorExact(c, res.obstacles.polygons, s.start);
    EXPECT_TRUE(chk.ok()) << s.name << ": " << chk.first_problem;
    // (6): w_i in H_{i-1} ∩ H_i, w_M = goal in H_{M-1}.
    ASSERT_EQ(c.waypoints.size(), c.polytopes.size());
    EXPECT_EQ(c.waypoints.back(), s.goal);
    for (int i = 0; i < c.size(); ++i) {
      // Inside the workspace shrunk by the robot radius: every vertex.
      for (const auto& v : vertices(c.polytopes[i].polytope))
        EXPECT_TRUE(s.freeBox().contains(v, -1e-9)) << s.name << " H_" << i;
      // The ellipse IRIS ended with is inside its polytope.
      const auto& e = c.polytopes[i].ellipse;
      for (int f = 0; f < c.polytopes[i].polytope.faces(); ++f) {
        Vec2 a = c.polytopes[i].polytope.P.row(f).transpose();
        EXPECT_LE((e.C * a).norm() + a.dot(e.d), c.polytopes[i].polytope.b(f) + 1e-9);
      }
    }
    for (double r : c.overlap_radius) EXPECT_GT(r, 0.0) << s.name;
    ++maps;
  }
  EXPECT_GE(maps, 30);
}

TEST(Corridor, TheSafetyMarginKeepsEveryPolytopeThatFarFromTheObstacles) {
  // CorridorPipelineOptions::safety_margin: the seed path and every polytope keep robot_radius + margin from the
  // static obstacles (checked exactly against the obstacles inflated by that much), and the result is the corridor
  // of a scene whose robot radius is that much larger. Without the margin the same check fails on some map.
  constexpr double kMargin = 0.15;
  int violated_without = 0, maps = 0;
  for (size_t m = 0; m < testScenes().size(); m += 3) {
    const Scene& s = testScenes()[m];
    CorridorPipelineOptions opt;
    opt.safety_margin = kMargin;
    const CorridorPipelineResult res = buildCorridorForScene(s, opt);
    if (!res.ok) continue;  // a passage narrower than the margin: reported, not a defect
    ++maps;
    const std::vector<ConvexPolygon> grown = inflateObstacles(s, kMargin).polygons;
    const CorridorCheck chk = checkCorridorExact(res.corridor.corridor, grown, s.start);
    EXPECT_TRUE(chk.ok()) << s.name << ": " << chk.first_problem;
    const ObstacleSet grown_set = inflateObstacles(s, kMargin);
    for (size_t j = 1; j < res.seed_path.path.size(); ++j)
      EXPECT_TRUE(grown_set.segmentFree(res.seed_path.path[j - 1], res.seed_path.path[j])) << s.name << " " << j;
    Scene wider = s;
    wider.robot_radius += kMargin;
    const CorridorPipelineResult same = buildCorridorForScene(wider, CorridorPipelineOptions{});
    ASSERT_TRUE(same.ok) << s.name;
    ASSERT_EQ(same.corridor.corridor.size(), res.corridor.corridor.size()) << s.name;
    for (int i = 0; i < res.corridor.corridor.size(); ++i)
      EXPECT_EQ(same.corridor.corridor.polytopes[i].polytope.b, res.corridor.corridor.polytopes[i].polytope.b);
    const CorridorPipelineResult plain = buildCorridorForScene(s, CorridorPipelineOptions{});
    violated_without += plain.ok && !checkCorridorExact(plain.corridor.corridor, grown, s.start).ok();
  }
  EXPECT_GE(maps, 8);
  EXPECT_GE(violated_without, 1);
}

TEST(Corridor, ThinOverlapsAreWidenedOrReported) {
  // Every overlap below min_overlap_radius is listed in thin_overlaps and every listed one is below it; the extra
  // region at a thin overlap leaves no more maps with one than the paper's Algorithm 1, and the corridor stays
  // exactly valid (the test above runs with it on).
  int thin_paper = 0, thin_widened = 0;
  for (const Scene& s : testScenes()) {
    for (bool widen : {false, true}) {
      CorridorPipelineOptions o;
      o.corridor.widen_thin_overlaps = widen;
      o.corridor.min_overlap_radius = 0.15;  // many thin overlaps on these maps: the rule is exercised
      const auto res = buildCorridorForScene(s, o);
      ASSERT_TRUE(res.ok) << s.name << ": " << res.reason;
      const Corridor& c = res.corridor.corridor;
      const auto& thin = res.corridor.thin_overlaps;
      for (size_t i = 0; i < c.overlap_radius.size(); ++i)
        EXPECT_EQ(c.overlap_radius[i] < 0.15, std::count(thin.begin(), thin.end(), static_cast<int>(i)) == 1)
            << s.name << " overlap " << i;
      (widen ? thin_widened : thin_paper) += !thin.empty();
      if (widen) {
        auto chk = checkCorridorExact(c, res.obstacles.polygons, s.start);
        EXPECT_TRUE(chk.ok()) << s.name << ": " << chk.first_problem;
      }
    }
  }
  std::printf("maps with an overlap below 0.15 m: %d (Algorithm 1), %d (with the extra region)\n", thin_paper,
              thin_widened);
  EXPECT_GT(thin_paper, 0);
  EXPECT_LE(thin_widened, thin_paper);
}

TEST(Corridor, InflatedObstaclesContainTheExactMinkowskiSum) {
  for (const Scene& s : testScenes()) {
    ObstacleSet set = inflateObstacles(s);
    for (size_t i = 0; i < s.static_obstacles.size(); ++i)
      EXPECT_TRUE(containsMinkowskiSum(set.polygons[i], s.static_obstacles[i], s.robot_radius)) << s.name << " " << i;
  }
}

TEST(Corridor, InflationCheckCanFail) {
  // The exact check rejects an "inflation" that is too small.
  ConvexPolygon sq{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  EXPECT_FALSE(containsMinkowskiSum(inflate(sq, 0.49), sq, 0.5));
  EXPECT_TRUE(containsMinkowskiSum(inflate(sq, 0.5), sq, 0.5));
}

TEST(SeedPath, SegmentsCollisionFreeAndDeterministic) {
  for (const Scene& s : testScenes()) {
    SeedPathOptions opt;
    opt.seed = 7;
    auto a = planSeedPath(s, opt);
    ASSERT_TRUE(a.found) << s.name << ": " << a.reason;
    ObstacleSet set = inflateObstacles(s);
    ASSERT_GE(a.path.size(), 2u);
    EXPECT_EQ(a.path.front(), s.start);
    EXPECT_EQ(a.path.back(), s.goal);
    for (size_t i = 1; i < a.path.size(); ++i) EXPECT_TRUE(set.segmentFree(a.path[i - 1], a.path[i])) << s.name;
    auto b = planSeedPath(s, opt);
    EXPECT_EQ(a.path, b.path) << s.name << ": same seed, different path";
  }
}

TEST(SeedPath, UnreachableGoalIsReportedWithinTheBound) {
  Scene s;
  s.name = "walled";
  s.workspace = {{0, 0}, {10, 10}};
  s.robot_radius = 0.5;
  s.start = {1, 1};
  s.goal = {8, 8};
  // A box of four walls around the goal.
  s.static_obstacles = {ConvexPolygon{{{6, 6}, {10, 6}, {10, 6.3}, {6, 6.3}}},
                        ConvexPolygon{{{6, 6}, {6.3, 6}, {6.3, 10}, {6, 10}}}};
  SeedPathOptions opt;
  opt.method = SeedPathMethod::RrtStar;  // gives up after its iterations
  opt.iterations = 500;
  opt.max_iterations = 2000;
  auto res = planSeedPath(s, opt);
  EXPECT_FALSE(res.found);
  EXPECT_NE(res.reason.find("no path"), std::string::npos) << res.reason;
  EXPECT_LE(res.iterations, 2001);
  opt.method = SeedPathMethod::ThetaStar;  // proves it
  res = planSeedPath(s, opt);
  EXPECT_FALSE(res.found);
  EXPECT_NE(res.reason.find("the goal is unreachable"), std::string::npos) << res.reason;
}

TEST(Iris, SeedStrictlyInsideAndObstacleFree) {
  std::mt19937 rng(3);
  for (const Scene& s : testScenes()) {
    ObstacleSet set = inflateObstacles(s);
    std::uniform_real_distribution<double> ux(set.bounds.min.x(), set.bounds.max.x()),
        uy(set.bounds.min.y(), set.bounds.max.y());
    for (int k = 0; k < 5; ++k) {
      Vec2 p(ux(rng), uy(rng));
      if (!set.pointFree(p)) continue;
      std::string err;
      auto r = generatePolytope(set, p, IrisOptions{}, nullptr, &err);
      if (!r) {
        // Only seeds within the containment margin of an obstacle may fail.
        EXPECT_NE(err.find("too close"), std::string::npos) << err;
        continue;
      }
      EXPECT_GT(r->polytope.margin(p), IrisOptions{}.seed_margin);
      EXPECT_TRUE(exactContains(r->polytope, p, true));
      for (const auto& o : set.polygons) {
        bool pos = true;
        exactOverlapArea(r->polytope, o, &pos);
        EXPECT_FALSE(pos) << s.name;
      }
    }
  }
}

TEST(Corridor, BridgesDisjointPolytopesThroughADoor) {
  Scene s = doorScene();
  ObstacleSet set = inflateObstacles(s);
  TraceRecorder trace;
  auto res = polyFsGen(set, {s.start, s.goal}, CorridorOptions{}, &trace);
  ASSERT_TRUE(res.ok) << res.reason;
  EXPECT_GE(res.corridor.size(), 3);  // H_0, at least one bridge, the goal's polytope
  int line_intersects = 0;
  for (const auto& e : trace.events()) line_intersects += e["type"] == "line_intersect";
  EXPECT_GE(line_intersects, 1);
  auto chk = checkCorridorExact(res.corridor, set.polygons, s.start);
  EXPECT_TRUE(chk.ok()) << chk.first_problem;
}

TEST(Corridor, TraceMatchesTheResult) {
  const Scene& s = testScenes()[0];
  TraceRecorder trace;
  auto res = buildCorridorForScene(s, CorridorPipelineOptions{}, &trace);
  ASSERT_TRUE(res.ok);
  int polys = 0, chain = 0, seeds = 0, finished = 0, iris = 0;
  for (const auto& e : trace.events()) {
    polys += e["type"] == "polytope";
    chain += e["type"] == "chain";
    seeds += e["type"] == "seed";
    finished += e["type"] == "finished";
    iris += e["type"] == "iris_iteration";
    EXPECT_TRUE(e.contains("step"));
  }
  EXPECT_EQ(polys, res.corridor.iris_calls);
  EXPECT_EQ(seeds, res.corridor.iris_calls);
  EXPECT_EQ(chain, res.corridor.corridor.size());
  EXPECT_EQ(finished, 1);
  EXPECT_GE(iris, polys);
  EXPECT_EQ(trace.events().front()["type"], "seed_path");
}

TEST(Corridor, FileRoundTrip) {
  const Scene& s = testScenes()[5];
  auto res = buildCorridorForScene(s, CorridorPipelineOptions{});
  ASSERT_TRUE(res.ok);
  const Corridor& c = res.corridor.corridor;
  Corridor back = parseCorridor(corridorToJson(c, s.name, res.timing).dump(), "mem.json");
  ASSERT_EQ(back.size(), c.size());
  for (int i = 0; i < c.size(); ++i) {
    EXPECT_EQ(back.polytopes[i].polytope.b, c.polytopes[i].polytope.b);
    EXPECT_EQ(back.polytopes[i].polytope.P, c.polytopes[i].polytope.P);
  }
  EXPECT_EQ(back.waypoints, c.waypoints);
  EXPECT_THROW(parseCorridor("{\"format\": \"sc-corridor/1\", \"polytopes\": [{\"P\": [[1,0]], \"b\": [1, 2]}]}", "x"),
               InputError);
}

TEST(Rewire, SubChainsSatisfyTheCorridorInvariant) {
  std::mt19937 rng(11);
  int tested = 0;
  for (const Scene& s : testScenes()) {
    auto res = buildCorridorForScene(s, CorridorPipelineOptions{});
    ASSERT_TRUE(res.ok);
    const Corridor& c = res.corridor.corridor;
    std::uniform_int_distribution<int> pick(0, c.size() - 1);
    for (int k = 0; k < 10; ++k) {
      // New start and goal: seeds of random polytopes (strictly inside them).
      int m = pick(rng), n = pick(rng);
      Vec2 y0 = c.polytopes[m].seed, g = c.polytopes[n].seed;
      auto r = rewire(c, y0, g);
      ASSERT_TRUE(r.has_value());
      ASSERT_EQ(r->waypoints.size(), r->polytopes.size());
      EXPECT_LE(r->size(), std::abs(n - m) + 1);
      EXPECT_TRUE(r->polytopes.front().polytope.contains(y0));
      EXPECT_TRUE(r->polytopes.back().polytope.contains(g));
      EXPECT_EQ(r->waypoints.back(), g);
      for (int i = 0; i + 1 < r->size(); ++i) {
        EXPECT_TRUE(exactContains(r->polytopes[i].polytope, r->waypoints[i], true));
        EXPECT_TRUE(exactContains(r->polytopes[i + 1].polytope, r->waypoints[i], true));
      }
      ++tested;
    }
    EXPECT_FALSE(rewire(c, Vec2(-100, -100), s.goal).has_value());
  }
  EXPECT_GE(tested, 300);
}
