// The clearance seed points of the Theta* seed path (planner/corridor/seed_clearance.h): clearance against a
// brute-force distance over every obstacle edge and wall, the inserted points on the shortcut path's segments at
// maxima that an independent finer sampling confirms, and the corridors on them exactly valid (CGAL).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "planner/corridor/pipeline.h"
#include "planner/corridor/seed_clearance.h"
#include "planner/exact/exact_checks.h"
#include "planner/scene/scene_io.h"
#include "tests/random_scenes.h"
#include "tests/sample_maps.h"

using namespace stride;

namespace {

double segmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const double s = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (a + s * (b - a) - p).norm();
}

// Distance to the nearest obstacle edge or wall of the box, 0 inside an obstacle or outside the box: every
// obstacle and every edge looked at.
double bruteClearance(const ObstacleSet& obs, const Vec2& p) {
  if (!obs.bounds.contains(p)) return 0;
  double best = std::min({p.x() - obs.bounds.min.x(), obs.bounds.max.x() - p.x(), p.y() - obs.bounds.min.y(),
                          obs.bounds.max.y() - p.y()});
  for (const ConvexPolygon& poly : obs.polygons) {
    bool inside = true;
    const auto& v = poly.vertices;
    for (size_t k = 0; k < v.size(); ++k) {
      const Vec2 &a = v[k], &b = v[(k + 1) % v.size()];
      if (cross(b - a, p - a) < 0) inside = false;
      best = std::min(best, segmentDistance(p, a, b));
    }
    if (inside) return 0;
  }
  return best;
}

SeedPathOptions thetaStar(bool clearance_seeds) {
  SeedPathOptions o;
  o.method = SeedPathMethod::ThetaStar;
  o.clearance_seeds.enabled = clearance_seeds;
  return o;
}

}  // namespace

TEST(SeedClearance, ClearanceIsTheDistanceToTheNearestObstacleOrWall) {
  std::mt19937_64 rng(5);
  int free_points = 0;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const Scene s = test::randomScene(seed, 20 + 5 * seed, 10 + 10 * seed, 3);
    const ObstacleSet obs = inflateObstacles(s, 0.1);
    const ObstacleIndex index(obs);
    std::uniform_real_distribution<double> x(obs.bounds.min.x() - 1, obs.bounds.max.x() + 1);
    for (int k = 0; k < 300; ++k) {
      const Vec2 p(x(rng), x(rng));
      const double ours = clearance(index, p), ref = bruteClearance(obs, p);
      EXPECT_NEAR(ours, ref, 1e-9) << "scene " << seed << " point " << p.transpose();
      free_points += ref > 0;
    }
  }
  EXPECT_GT(free_points, 1000);
}

// With the clearance seeds the path is the shortcut path with points added on its segments, each where the
// clearance is a maximum standing at least `prominence` above the lowest clearance on both sides.
TEST(SeedClearance, AddedPointsLieOnTheSegmentsAtProminentMaxima) {
  const ClearanceSeedOptions opt;
  int added = 0;
  for (const std::string& f : test::sampleMaps()) {
    const Scene s = loadScene(f);
    const SeedPathResult with = planSeedPath(s, thetaStar(true)), without = planSeedPath(s, thetaStar(false));
    ASSERT_TRUE(with.found && without.found) << s.name;
    const ObstacleSet obs = inflateObstacles(s, with.clearance_used);
    size_t k = 0;  // index in `with`
    for (size_t i = 0; i + 1 < without.path.size(); ++i) {
      const Vec2 a = without.path[i], b = without.path[i + 1];
      ASSERT_EQ(with.path[k], a) << s.name;
      std::vector<Vec2> kept{a};
      for (++k; with.path[k] != b; ++k) kept.push_back(with.path[k]);
      kept.push_back(b);
      for (size_t m = 1; m + 1 < kept.size(); ++m) {
        const Vec2 p = kept[m];
        EXPECT_LT(std::abs(cross(b - a, p - a)) / (b - a).norm(), 1e-9) << s.name << ": off the segment";
        const double c = bruteClearance(obs, p);
        // The lowest clearance towards the previous and the next added point (or segment end), sampled finely.
        for (const Vec2& q : {kept[m - 1], kept[m + 1]}) {
          double lowest = c;
          for (int t = 0; t <= 200; ++t) lowest = std::min(lowest, bruteClearance(obs, p + (q - p) * (t / 200.0)));
          EXPECT_GE(c - lowest, opt.prominence - 1e-9) << s.name << " point " << p.transpose();
        }
        ++added;
      }
    }
    EXPECT_EQ(with.path.back(), s.goal);
  }
  EXPECT_GT(added, 24);  // several per map on the sample maps
}

TEST(SeedClearance, CorridorsOnTheClearanceSeedsAreExactlyValid) {
  for (const std::string& f : test::sampleMaps()) {
    const Scene s = loadScene(f);
    CorridorPipelineOptions opt;
    opt.seed_path = thetaStar(true);
    const CorridorPipelineResult r = buildCorridorForScene(s, opt);
    ASSERT_TRUE(r.ok) << s.name << ": " << r.reason;
    const CorridorCheck exact = checkCorridorExact(r.corridor.corridor, r.obstacles.polygons, s.start);
    EXPECT_TRUE(exact.ok()) << s.name << ": " << exact.first_problem;
  }
}
