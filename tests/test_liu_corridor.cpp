// The comparison corridor of Liu et al. 2017 (planner/corridor/liu_corridor.h) on the sample maps: exact (CGAL)
// checks against the point cloud it is built from, and measurements against the true inflated obstacles, which the
// cloud only samples.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "planner/corridor/liu_corridor.h"
#include "planner/corridor/seed_path.h"
#include "planner/exact/exact_checks.h"
#include "planner/geometry/chebyshev.h"
#include "planner/scene/scene_io.h"

using namespace stride;

namespace {

struct LiuCase {
  std::string name;
  ObstacleSet obstacles;
  std::vector<Vec2> path;
  std::vector<Vec2> cloud;
  CorridorResult liu;
};

const std::vector<LiuCase>& cases() {
  static std::vector<LiuCase> out = [] {
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(STRIDE_SAMPLE_MAPS))
      if (e.path().extension() == ".json") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    std::vector<LiuCase> cs;
    for (const auto& f : files) {
      Scene scene = loadScene(f);
      LiuCase c;
      c.name = scene.name;
      c.obstacles = inflateObstacles(scene);
      auto sp = planSeedPath(scene);
      if (!sp.found) continue;
      c.path = sp.path;
      c.cloud = liuPointCloud(c.obstacles);
      c.liu = liuCorridor(c.cloud, c.obstacles.bounds, c.path);
      cs.push_back(std::move(c));
    }
    return cs;
  }();
  return out;
}

}  // namespace

TEST(LiuCorridor, SucceedsOnEverySampleMap) {
  ASSERT_GE(cases().size(), 20u);
  for (const auto& c : cases()) {
    EXPECT_TRUE(c.liu.ok) << c.name << ": " << c.liu.reason;
    if (!c.liu.ok) continue;
    EXPECT_EQ(c.liu.corridor.size() + 1, static_cast<int>(c.path.size())) << c.name << ": one polytope per segment";
    EXPECT_EQ(c.liu.corridor.waypoints.size(), c.liu.corridor.polytopes.size());
    EXPECT_EQ(c.liu.corridor.waypoints.back(), c.path.back());
  }
}

TEST(LiuCorridor, NoCloudPointStrictlyInsideAnyPolytopeExactly) {
  for (const auto& c : cases()) {
    for (int i = 0; i < c.liu.corridor.size(); ++i) {
      const HPolytope& h = c.liu.corridor.polytopes[i].polytope;
      int bad = 0;
      for (const Vec2& q : c.cloud) {
        if (h.margin(q) < -1e-6) continue;  // surely outside: skip the exact test
        bad += exactContains(h, q, /*strict=*/true);
      }
      EXPECT_EQ(bad, 0) << c.name << " H_" << i;
    }
  }
}

TEST(LiuCorridor, ConsecutivePolytopesOverlapAndWaypointsInsideExactly) {
  for (const auto& c : cases()) {
    if (!c.liu.ok) continue;
    const Corridor& k = c.liu.corridor;
    EXPECT_TRUE(exactContains(k.polytopes.front().polytope, c.path.front(), true)) << c.name;
    EXPECT_TRUE(exactContains(k.polytopes.back().polytope, c.path.back(), true)) << c.name;
    for (int i = 0; i + 1 < k.size(); ++i) {
      bool positive = false;
      exactOverlapArea(k.polytopes[i].polytope, k.polytopes[i + 1].polytope, &positive);
      EXPECT_TRUE(positive) << c.name << " H_" << i << " ∩ H_" << i + 1;
      EXPECT_GT(k.overlap_radius[i], 0.0);
      EXPECT_TRUE(exactContains(k.polytopes[i].polytope, k.waypoints[i], true)) << c.name << " w_" << i + 1;
      EXPECT_TRUE(exactContains(k.polytopes[i + 1].polytope, k.waypoints[i], true)) << c.name << " w_" << i + 1;
    }
    // Each segment of the seed path lies in its polytope (the ellipse around it is inside, up to the 1e-9 m shift).
    for (int i = 0; i < k.size(); ++i) {
      EXPECT_GT(k.polytopes[i].polytope.margin(c.path[i]), -1e-6) << c.name << " H_" << i;
      EXPECT_GT(k.polytopes[i].polytope.margin(c.path[i + 1]), -1e-6) << c.name << " H_" << i;
    }
  }
}

// What holds against the TRUE inflated obstacles, which the cloud only samples (outlines at <= 0.25 m, interior
// on a 0.25 m grid): a polytope can reach into an obstacle between samples. Measured on the sample maps: leaks
// happen on every map, and they can be deep (thin corners of the polytope, up to ~1.5 m), but they are always thin:
// a leak H ∩ O contains no cloud point, so no disc of radius resolution/sqrt(2) fits in it (such a disc always holds
// a grid point). That bound is what the test asserts; depths are printed.
static HPolytope polygonAsPolytope(const ConvexPolygon& poly) {
  HPolytope h;
  const auto& v = poly.vertices;
  for (size_t i = 0; i < v.size(); ++i) {
    const Vec2 e = v[(i + 1) % v.size()] - v[i];
    if (e.norm() < 1e-12) continue;
    const Vec2 n = Vec2(e.y(), -e.x()).normalized();
    h.addFace(n, n.dot(v[i]));
  }
  return h;
}

TEST(LiuCorridor, LeaksIntoTrueObstaclesAreThin) {
  int maps = 0, leaking_maps = 0, pairs = 0;
  double max_depth = 0, max_area = 0, max_inscribed = 0;
  const double bound = LiuOptions{}.cloud_resolution / std::sqrt(2.0);
  for (const auto& c : cases()) {
    if (!c.liu.ok) continue;
    ++maps;
    bool leak = false;
    for (const auto& p : c.liu.corridor.polytopes) {
      for (const auto& poly : c.obstacles.polygons) {
        bool positive = false;
        const double area = exactOverlapArea(p.polytope, poly, &positive);
        if (!positive) continue;
        leak = true;
        ++pairs;
        max_area = std::max(max_area, area);
        max_depth = std::max(max_depth, penetrationDepth(p.polytope, poly));
        auto ball = chebyshevBall(p.polytope, polygonAsPolytope(poly));
        ASSERT_TRUE(ball.has_value());
        max_inscribed = std::max(max_inscribed, ball->radius);
        EXPECT_LT(ball->radius, bound) << c.name;
      }
    }
    leaking_maps += leak;
  }
  std::printf("Liu corridors: %d of %d sample maps leak into a true inflated obstacle (%d polytope-obstacle pairs); "
              "max penetration depth %.4f m, max overlap area %.5f m^2, max inscribed radius %.4f m (bound %.4f)\n",
              leaking_maps, maps, pairs, max_depth, max_area, max_inscribed, bound);
  EXPECT_GT(leaking_maps, 0) << "a 0.25 m cloud is expected to let some polytope reach into an obstacle";
}

TEST(LiuCorridor, BoundaryOnlyCloudIsStillFreeOfItsPoints) {
  // The outline-only cloud (cloud_interior = false) on one map: the polytopes avoid its points exactly too.
  const auto& c = cases().front();
  LiuOptions opt;
  opt.cloud_interior = false;
  const auto cloud = liuPointCloud(c.obstacles, opt);
  EXPECT_LT(cloud.size(), c.cloud.size());
  auto res = liuCorridor(cloud, c.obstacles.bounds, c.path, opt);
  ASSERT_TRUE(res.ok) << res.reason;
  for (const auto& p : res.corridor.polytopes)
    for (const Vec2& q : cloud) {
      if (p.polytope.margin(q) >= -1e-6) {
        EXPECT_FALSE(exactContains(p.polytope, q, true));
      }
    }
}

TEST(LiuCorridor, TraceHasTheCorridorEvents) {
  const auto& c = cases().front();
  TraceRecorder rec;
  auto res = liuCorridor(c.cloud, c.obstacles.bounds, c.path, {}, &rec);
  ASSERT_TRUE(res.ok) << res.reason;
  std::map<std::string, int> count;
  for (const auto& e : rec.events()) ++count[e.at("type").get<std::string>()];
  const int m = res.corridor.size();
  EXPECT_EQ(count["seed_path"], 1);
  EXPECT_EQ(count["polytope"], m);
  EXPECT_EQ(count["chebyshev"], m - 1);
  EXPECT_EQ(count["chain"], m);
  EXPECT_EQ(count["finished"], 1);
  EXPECT_EQ(rec.events().back().at("type").get<std::string>(), "finished");
}

TEST(LiuCorridor, NonOverlapIsReportedNotBridged) {
  const auto& c = cases().front();
  LiuOptions opt;
  opt.min_overlap_radius = 1e3;  // no two polytopes overlap that much
  TraceRecorder rec;
  auto res = liuCorridor(c.cloud, c.obstacles.bounds, c.path, opt, &rec);
  EXPECT_FALSE(res.ok);
  EXPECT_NE(res.reason.find("do not overlap"), std::string::npos) << res.reason;
  EXPECT_EQ(res.corridor.size(), 1);
  EXPECT_FALSE(rec.events().back().at("ok").get<bool>());
}

TEST(LiuCorridor, SingleObstacleBesideASegment) {
  // A square obstacle above the segment (0,0)-(4,0): the polytope stops at the square's samples, keeps the segment.
  ObstacleSet obs;
  obs.bounds = Box2{Vec2(-10, -10), Vec2(10, 10)};
  obs.polygons.push_back(ConvexPolygon{{Vec2(1, 1), Vec2(3, 1), Vec2(3, 3), Vec2(1, 3)}});
  obs.boxes.push_back(Box2{Vec2(1, 1), Vec2(3, 3)});
  auto res = liuCorridor(obs, {Vec2(0, 0), Vec2(4, 0)});
  ASSERT_TRUE(res.ok) << res.reason;
  const HPolytope& h = res.corridor.polytopes[0].polytope;
  EXPECT_GT(h.margin(Vec2(2, 0)), 0.9);        // clearance 1 m below the square
  EXPECT_FALSE(h.contains(Vec2(2, 1.01)));     // the square's bottom edge is cut off
  EXPECT_TRUE(h.contains(Vec2(2, -4.9)));      // the local box reaches 5 m to the side ...
  EXPECT_FALSE(h.contains(Vec2(2, -5.1)));     // ... and no further
  EXPECT_TRUE(h.contains(Vec2(8.9, -1)));      // 5 m beyond the end along the segment
  EXPECT_FALSE(h.contains(Vec2(9.1, -1)));
  const Ellipse& e = res.corridor.polytopes[0].ellipse;
  EXPECT_NEAR(e.d.x(), 2.0, 1e-12);
  EXPECT_NEAR(e.C(0, 0), 2.0, 1e-12);  // major semi-axis = half the segment
  EXPECT_NEAR(e.C(1, 1), 1.0, 1e-9);   // minor semi-axis shrunk to the sample (2, 1)
}

TEST(LiuCorridor, PenetrationDepth) {
  ConvexPolygon sq{{Vec2(0, 0), Vec2(2, 0), Vec2(2, 2), Vec2(0, 2)}};
  EXPECT_NEAR(penetrationDepth(boxPolytope(Box2{Vec2(-5, -5), Vec2(0.3, 5)}), sq), 0.3, 1e-9);
  EXPECT_NEAR(penetrationDepth(boxPolytope(Box2{Vec2(-5, -5), Vec2(5, 5)}), sq), 1.0, 1e-9);
  EXPECT_EQ(penetrationDepth(boxPolytope(Box2{Vec2(-5, -5), Vec2(-0.1, 5)}), sq), 0.0);
}
