// The grid seed path (Theta*, planner/corridor/grid_seed_path.h) and its grid (free_grid.h), against independent
// references: the map generator's passability flood fill, RRT*'s path length, exact segment checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "planner/corridor/free_grid.h"
#include "planner/corridor/seed_path.h"
#include "planner/scene/map_generator.h"
#include "planner/scene/scene_io.h"
#include "tests/random_scenes.h"
#include "tests/sample_maps.h"

using namespace stride;

namespace {

SeedPathOptions thetaStar() {
  SeedPathOptions o;
  o.method = SeedPathMethod::ThetaStar;
  return o;
}

// Every segment of `path` misses every obstacle grown by `clearance` (segmentFree with its own floating-point
// test on independently inflated polygons), from start to goal.
void expectFreePath(const Scene& s, const std::vector<Vec2>& path, double clearance) {
  ASSERT_GE(path.size(), 2u);
  EXPECT_EQ(path.front(), s.start);
  EXPECT_EQ(path.back(), s.goal);
  const ObstacleSet set = inflateObstacles(s, clearance);
  for (size_t i = 1; i < path.size(); ++i) EXPECT_TRUE(set.segmentFree(path[i - 1], path[i])) << s.name << " " << i;
}

}  // namespace

TEST(FreeGrid, FreeCellsMissAndSolidCellsLieInTheObstacles) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const Scene s = test::randomScene(seed, 15, 25, 3);
    const ObstacleSet set = inflateObstacles(s, 0.1);
    const ObstacleIndex index(set);
    const FreeGrid grid(index, 0.15);
    int free = 0, solid = 0;
    for (int j = 0; j < grid.ny(); ++j)
      for (int i = 0; i < grid.nx(); ++i) {
        const Vec2 c = grid.center(grid.index(i, j)), h(0.5 * grid.cell(), 0.5 * grid.cell());
        const Vec2 corners[4] = {c - h, c + Vec2(h.x(), -h.y()), c + h, c + Vec2(-h.x(), h.y())};
        if (grid.free(i, j)) {
          ++free;
          for (int k = 0; k < 4; ++k) EXPECT_TRUE(set.segmentFree(corners[k], corners[(k + 1) % 4]));
          for (const auto& o : set.polygons) EXPECT_FALSE(contains(o, c));
        }
        if (grid.solid(i, j)) {
          ++solid;
          bool inside_one = false;
          for (const auto& o : set.polygons) {
            bool all = true;
            for (const Vec2& v : corners) all = all && contains(o, v, -1e-9);
            inside_one = inside_one || all;
          }
          EXPECT_TRUE(inside_one) << i << " " << j;
        }
      }
    EXPECT_GT(free, grid.nx() * grid.ny() / 4);
    EXPECT_GT(solid, 0);
  }
}

// Tiles are rasterized when first asked about, from the obstacles the index finds near them: a grid asked cell by
// cell from the far corner, or in a random order, has the same states as one asked row by row, and a new grid has
// filled nothing.
TEST(FreeGrid, TilesFilledWhenFirstAskedInAnyOrderGiveTheSameCells) {
  std::mt19937 rng(5);
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const Scene s = test::randomScene(seed, 30 + 10 * seed, 40, 3);
    const ObstacleSet set = inflateObstacles(s, 0.1);
    const ObstacleIndex index(set);
    const FreeGrid rows(index, 0.15), back(index, 0.15), shuffled(index, 0.15);
    EXPECT_EQ(rows.tilesFilled(), 0);
    std::vector<std::pair<int, int>> cells;
    for (int j = 0; j < rows.ny(); ++j)
      for (int i = 0; i < rows.nx(); ++i) cells.push_back({i, j});
    auto state = [](const FreeGrid& g, int i, int j) { return g.free(i, j) ? 0 : g.solid(i, j) ? 2 : 1; };
    std::vector<int> a, b(cells.size()), c(cells.size());
    for (const auto& [i, j] : cells) a.push_back(state(rows, i, j));
    for (size_t k = cells.size(); k-- > 0;) b[k] = state(back, cells[k].first, cells[k].second);
    std::vector<size_t> order(cells.size());
    for (size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::shuffle(order.begin(), order.end(), rng);
    for (size_t k : order) c[k] = state(shuffled, cells[k].first, cells[k].second);
    EXPECT_EQ(a, b) << s.name;
    EXPECT_EQ(a, c) << s.name;
    EXPECT_EQ(std::count(a.begin(), a.end(), 2) > 0, true) << s.name;
  }
}

// The weighted heuristic's bound: the grid path found is at most w times as long as the shortest (w = 1), on the
// sample maps and random maps.
TEST(GridSeedPath, AWeightedSearchIsAtMostWTimesTheShortest) {
  std::vector<Scene> scenes;
  for (const std::string& f : test::sampleMaps()) scenes.push_back(loadScene(f));
  for (unsigned seed = 1; seed <= 12; ++seed) scenes.push_back(test::randomScene(seed, 30, 40, 3));
  int searched = 0;
  for (const Scene& s : scenes) {
    SeedPathOptions shortest = thetaStar(), weighted = thetaStar();
    shortest.grid.heuristic_weight = 1;
    const SeedPathResult a = planSeedPath(s, shortest), b = planSeedPath(s, weighted);
    ASSERT_EQ(a.found, b.found) << s.name;
    if (!a.found || a.raw_path.size() <= 2) continue;
    auto length = [](const std::vector<Vec2>& p) {
      double l = 0;
      for (size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
      return l;
    };
    EXPECT_LE(length(b.raw_path), weighted.grid.heuristic_weight * length(a.raw_path) + 1e-9) << s.name;
    EXPECT_GE(length(b.raw_path), length(a.raw_path) - 1e-9) << s.name;
    EXPECT_LE(b.iterations, a.iterations) << s.name;
    ++searched;
  }
  EXPECT_GE(searched, 30);
}

// The seed path keeps radius + clearance (c); the generator's flood fill (cell centres, 4-connected) with
// clearance c + cell finds a path only where one with clearance c exists, and any path with clearance c makes
// it succeed with clearance c - cell. So: passable(c + cell) => found, found => passable(c - cell), and
// !passable(c - cell) => the search proves the goal unreachable.
TEST(GridSeedPath, AgreesWithAFloodFillOnRandomFencedMaps) {
  const double cell = 0.05;
  int found = 0, proven = 0;
  for (unsigned seed = 1; seed <= 30; ++seed) {
    const Scene s = test::randomScene(seed, 20 + seed % 2 * 5, 15 + seed % 4 * 5, 2.5, true);
    const SeedPathResult r = planSeedPath(s, thetaStar());
    const double c = s.robot_radius + r.clearance_used;
    const bool wide = passable(s, c + cell, cell), some = passable(s, c - cell, cell);
    if (wide) {
      EXPECT_TRUE(r.found) << s.name << ": " << r.reason;
    }
    if (r.found) {
      EXPECT_TRUE(some) << s.name;
      expectFreePath(s, r.path, r.clearance_used);
      ++found;
    }
    if (!some) {
      EXPECT_NE(r.reason.find("unreachable"), std::string::npos) << s.name << ": " << r.reason;
    }
    proven += !r.found && r.reason.find("unreachable") != std::string::npos;
  }
  EXPECT_GE(found, 10);
  EXPECT_GE(proven, 5);
}

// On the sample maps Theta* + shortcutting is within 2% of RRT*'s shortcut path or shorter with the shortest grid
// path (w = 1), within 5% with the default weight, free, and exactly the same when run again.
TEST(GridSeedPath, ShortFreeAndDeterministicOnSampleMaps) {
  SeedPathOptions shortest = thetaStar();
  shortest.grid.heuristic_weight = 1;
  for (const std::string& f : test::sampleMaps()) {
    const Scene s = loadScene(f);
    const SeedPathResult theta = planSeedPath(s, thetaStar()), rrt = planSeedPath(s);
    ASSERT_TRUE(theta.found) << s.name << ": " << theta.reason;
    ASSERT_TRUE(rrt.found) << s.name;
    expectFreePath(s, theta.path, theta.clearance_used);
    EXPECT_LE(planSeedPath(s, shortest).length(), 1.02 * rrt.length()) << s.name;
    EXPECT_LE(theta.length(), 1.05 * rrt.length()) << s.name;
    EXPECT_EQ(planSeedPath(s, thetaStar()).path, theta.path) << s.name;
  }
}

TEST(GridSeedPath, ReportsTheGridBoundWhenHit) {
  Scene s = test::randomScene(7, 40, 60, 3);
  SeedPathOptions o = thetaStar();
  o.grid.max_grid_cells = 1000;  // fewer than the first grid's cells
  const SeedPathResult r = planSeedPath(s, o);
  EXPECT_FALSE(r.found);
  EXPECT_NE(r.reason.find("max_grid_cells = 1000"), std::string::npos) << r.reason;
}

TEST(GridSeedPath, MethodNames) {
  for (SeedPathMethod m : {SeedPathMethod::RrtStar, SeedPathMethod::ThetaStar})
    EXPECT_EQ(seedPathMethodFromString(toString(m)), m);
  EXPECT_THROW(seedPathMethodFromString("astar"), std::invalid_argument);
}
