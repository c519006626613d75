// IRIS with the obstacle index (planner/corridor/obstacle_index.h) gives bit for bit the polytope and ellipse of
// IRIS over every obstacle, and so polyFsGen the same corridor, on the sample maps and on random maps of several
// sizes and obstacle counts.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

#include "planner/corridor/box_tree.h"
#include "planner/corridor/iris.h"
#include "planner/corridor/obstacle_index.h"
#include "planner/corridor/poly_fs_gen.h"
#include "planner/corridor/seed_path.h"
#include "planner/scene/scene_io.h"
#include "tests/random_scenes.h"
#include "tests/sample_maps.h"

using namespace stride;

namespace {

// IRIS at `seed` with and without the index: the same outcome, faces, ellipse and iteration count, exactly.
void expectSameIris(const ObstacleSet& set, const ObstacleIndex& index, const Vec2& seed, const std::string& where) {
  std::string e1, e2;
  const auto plain = generatePolytope(set, seed, IrisOptions{}, nullptr, &e1);
  const auto indexed = generatePolytope(set, seed, IrisOptions{}, nullptr, &e2, &index);
  ASSERT_EQ(plain.has_value(), indexed.has_value()) << where;
  EXPECT_EQ(e1, e2) << where;
  if (!plain) return;
  EXPECT_EQ(plain->polytope.P, indexed->polytope.P) << where;
  EXPECT_EQ(plain->polytope.b, indexed->polytope.b) << where;
  EXPECT_EQ(plain->ellipse.C, indexed->ellipse.C) << where;
  EXPECT_EQ(plain->ellipse.d, indexed->ellipse.d) << where;
  EXPECT_EQ(plain->iterations, indexed->iterations) << where;
}

// Seeds: the seed path's points (`method`) and `random` uniform free points.
void expectSameIrisOn(const Scene& s, int random, SeedPathMethod method) {
  const ObstacleSet set = inflateObstacles(s);
  const ObstacleIndex index(set);
  SeedPathOptions opt;
  opt.method = method;
  const SeedPathResult path = planSeedPath(s, opt);
  for (const Vec2& p : path.path) expectSameIris(set, index, p, s.name + " seed path");
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(set.bounds.min.x(), set.bounds.max.x()),
      uy(set.bounds.min.y(), set.bounds.max.y());
  for (int k = 0; k < random; ++k) {
    const Vec2 p(ux(rng), uy(rng));
    if (set.pointFree(p)) expectSameIris(set, index, p, s.name + " random " + std::to_string(k));
  }
}

}  // namespace

TEST(ObstacleIndex, NearestComesInOrderOfDistance) {
  const Scene s = test::randomScene(3, 60, 200, 3);
  const ObstacleSet set = inflateObstacles(s);
  const ObstacleIndex index(set);
  const Vec2 p(21, 33);
  NearestObstacles near(index, p);
  double last = 0;
  std::vector<bool> seen(set.polygons.size(), false);
  while (!near.done()) {
    const double gap = near.gap();
    EXPECT_GE(gap, last);
    const int i = near.next();
    ASSERT_FALSE(seen[i]);
    seen[i] = true;
    // The bound holds for the circle itself.
    EXPECT_LE(gap, std::max(0.0, (set.circle_centers[i] - p).norm() - set.circle_radii[i]) + 1e-12);
    last = gap;
  }
  for (bool b : seen) EXPECT_TRUE(b);
}

TEST(ObstacleIndex, IrisUnchangedOnSampleMaps) {
  for (const std::string& f : test::sampleMaps()) expectSameIrisOn(loadScene(f), 10, SeedPathMethod::RrtStar);
}

TEST(ObstacleIndex, IrisUnchangedOnRandomMapsOfSeveralSizes) {
  for (unsigned seed = 1; seed <= 6; ++seed)
    for (const auto& [size, count] : {std::pair{20.0, 15}, std::pair{60.0, 150}, std::pair{150.0, 700}})
      expectSameIrisOn(test::randomScene(seed, size, count, 4), 20, SeedPathMethod::ThetaStar);
}

TEST(ObstacleIndex, CorridorTheSameWithAndWithoutTheIndex) {
  std::vector<Scene> scenes;
  for (const std::string& f : test::sampleMaps()) scenes.push_back(loadScene(f));
  for (unsigned seed = 1; seed <= 3; ++seed) scenes.push_back(test::randomScene(seed, 80, 300, 4));
  SeedPathOptions theta;
  theta.method = SeedPathMethod::ThetaStar;
  for (const Scene& s : scenes) {
    const SeedPathResult path = planSeedPath(s, theta);
    if (!path.found) continue;
    const ObstacleSet set = inflateObstacles(s);
    CorridorOptions with, without;
    with.index_min_obstacles = 0;
    without.index_min_obstacles = std::numeric_limits<int>::max();
    const CorridorResult a = polyFsGen(set, path.path, with), b = polyFsGen(set, path.path, without);
    ASSERT_EQ(a.ok, b.ok) << s.name;
    ASSERT_EQ(a.corridor.size(), b.corridor.size()) << s.name;
    for (int i = 0; i < a.corridor.size(); ++i) {
      EXPECT_EQ(a.corridor.polytopes[i].polytope.P, b.corridor.polytopes[i].polytope.P) << s.name << " " << i;
      EXPECT_EQ(a.corridor.polytopes[i].polytope.b, b.corridor.polytopes[i].polytope.b) << s.name << " " << i;
    }
    EXPECT_EQ(a.corridor.waypoints, b.corridor.waypoints) << s.name;
  }
}

TEST(BoxTree, NearestReturnsEveryBoxInTheOrderOfABruteForceSort) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 100), s(0, 3);
  for (int n : {1, 15, 17, 300, 5000}) {
    std::vector<Box2> boxes;
    for (int i = 0; i < n; ++i) {
      const Vec2 lo(u(rng), u(rng));
      boxes.push_back({lo, lo + Vec2(s(rng), s(rng))});
    }
    boxes.push_back(boxes.front());  // an exact tie: the lower index comes first
    const BoxTree tree(boxes);
    const Vec2 p(u(rng), u(rng));
    std::vector<int> expected(boxes.size());
    for (size_t i = 0; i < expected.size(); ++i) expected[i] = static_cast<int>(i);
    std::sort(expected.begin(), expected.end(), [&](int a, int b) {
      const double da = BoxTree::distance(p, boxes[a]), db = BoxTree::distance(p, boxes[b]);
      return da != db ? da < db : a < b;
    });
    std::vector<int> got;
    for (BoxTree::Nearest near(tree, p); !near.done();) {
      const double gap = near.gap();
      const int i = near.next();
      EXPECT_EQ(gap, BoxTree::distance(p, boxes[i]));
      got.push_back(i);
    }
    EXPECT_EQ(got, expected) << n << " boxes";
  }
}

TEST(ObstacleIndex, PointAndSegmentTestsAgreeWithTheScan) {
  const Scene s = test::randomScene(4, 100, 400, 3);
  const ObstacleSet set = inflateObstacles(s);
  const ObstacleIndex index(set);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> ux(set.bounds.min.x() - 1, set.bounds.max.x() + 1),
      uy(set.bounds.min.y() - 1, set.bounds.max.y() + 1), step(-15, 15);
  int blocked = 0, free = 0;
  for (int k = 0; k < 4000; ++k) {
    const Vec2 p(ux(rng), uy(rng)), q = p + Vec2(step(rng), step(rng));
    ASSERT_EQ(index.pointFree(p), set.pointFree(p)) << k;
    const bool f = set.segmentFree(p, q);
    ASSERT_EQ(index.segmentFree(p, q), f) << k;
    (f ? free : blocked) += 1;
  }
  // Segments touching an obstacle at a vertex only: blocked (closed segments) through the index too.
  for (const auto& poly : set.polygons) {
    const Vec2 v = poly.vertices[0], out = v + 5 * (v - boundingBox(poly.vertices).min).normalized();
    EXPECT_EQ(index.segmentFree(v, out), set.segmentFree(v, out));
  }
  EXPECT_GT(blocked, 100);
  EXPECT_GT(free, 100);
}
