#pragma once
// The seed path Π = {p_1, ..., p_K} of Algorithm 1 (paper Sec. III-A) in the robot centre's free space, then
// shortened by greedy shortcutting, every segment checked exactly against the inflated obstacles. Two searches:
//   - RRT* (Karaman & Frazzoli 2011, OMPL's ompl::geometric::RRTstar), the paper's. Deterministic for a given
//     seed: sampling uses an RNG seeded from `seed` only, and the planner runs for a fixed number of iterations
//     rather than a wall-clock time. Gives up after max_iterations.
//   - Theta* on a grid (beyond the paper, planner/corridor/grid_seed_path.h): deterministic, its cost grows with
//     the map's area at the grid's resolution, and an unreachable goal is proven so.
#include <string>
#include <vector>

#include "planner/corridor/grid_seed_path.h"
#include "planner/corridor/obstacle_index.h"
#include "planner/corridor/obstacle_set.h"
#include "planner/corridor/seed_clearance.h"

namespace stride {

enum class SeedPathMethod { RrtStar, ThetaStar };

/// "rrtstar" / "thetastar" (the CLI's --seed-path); throws std::invalid_argument for anything else.
SeedPathMethod seedPathMethodFromString(const std::string& s);
const char* toString(SeedPathMethod m);

struct SeedPathOptions {
  /// RRT*, the paper's, by default. Theta* gives the larger corridor on the 600 paper maps (union area 1.021x,
  /// median per map) at a twentieth of the time, finds the paths of 200 m maps that RRT* gives up on, and proves
  /// an unreachable goal (docs/RESULTS.md, "Seed path searches"); but Digit does not do as well on its corridors
  /// among moving obstacles and pushes (docs/RESULTS.md, "Moving obstacles on crossing rooms"), so it is not the
  /// default (--seed-path thetastar).
  SeedPathMethod method = SeedPathMethod::RrtStar;
  /// Theta*'s grids.
  GridSearchOptions grid;
  /// Theta*: seed points at the clearance maxima of the shortcut path (planner/corridor/seed_clearance.h).
  ClearanceSeedOptions clearance_seeds;
  /// RRT* iterations (samples). The tree keeps improving after the first solution; 3000 iterations on the
  /// 50 m x 50 m benchmark maps give paths within a few percent of the best found with 20000 (docs/RESULTS.md).
  int iterations = 3000;
  /// If no path was found after `iterations`, continue up to this many in total before reporting "no path".
  int max_iterations = 30000;
  /// Wall-clock bound (s) on the whole RRT* search, for real-time use; hitting it is reported. 0 (default): none, so
  /// that the result depends on the seed alone and never on the machine's load; max_iterations bounds the search.
  double time_limit = 0;
  /// RRT* extension range (m); 0 lets OMPL choose (20% of the space's extent).
  double range = 0.0;
  /// Probability of sampling the goal (OMPL's RRT* default 0.05).
  double goal_bias = 0.05;
  /// Extra clearance (m) beyond the robot radius kept by the seed path, so that every seed point of IRIS lies
  /// strictly inside the free space. Dropped (set to 0) automatically if start or goal is closer than this.
  double clearance = 0.1;
  /// RNG seed.
  unsigned seed = 1;
};

struct SeedPathResult {
  bool found = false;
  std::string reason;        ///< why not found
  std::vector<Vec2> path;    ///< start, p_1..p_K, goal (simplified)
  std::vector<Vec2> raw_path;///< the search's path before shortcutting
  int iterations = 0;        ///< RRT* iterations, or Theta* cell expansions
  double clearance_used = 0;
  double length() const;
};

/// Plans the seed path in `scene`, its obstacles inflated here by robot_radius + safety_margin + options.clearance
/// (options.clearance is dropped when start or goal is closer than that, safety_margin never). Reports "corridor:
/// seed path" to `progress` during the search (RRT* iterations every 64, Theta* expansions every 4096; total
/// unknown); an exception of the sink stops the search and is rethrown (the way to cancel it).
SeedPathResult planSeedPath(const Scene& scene, const SeedPathOptions& options = {}, double safety_margin = 0,
                            ProgressSink* progress = nullptr);

/// Greedy shortcutting: from each kept point, the farthest later point of `path` it sees (segmentFree).
std::vector<Vec2> shortcut(const std::vector<Vec2>& path, const ObstacleIndex& obstacles);

}  // namespace stride
