#pragma once
// Fig. 7-class scenes for measuring the reactive loop on scenes it was not tuned on: a 10-15 m square room with
// 8-12 convex obstacles (the three map types of map_generator.h, ~15 % coverage), start and goal 1 m from opposite
// corners, and one or two discs crossing the start-goal line at 0.2-0.4 m/s, timed to meet the robot near the
// crossing (it walks at about 0.28 m/s), either once (then resting off the line, where the room stays passable:
// a disc at rest counts as a static obstacle in that check) or back and forth.
#include <optional>
#include <random>

#include "planner/scene/map_generator.h"

namespace stride {

struct CrossingSceneOptions {
  double min_size = 10, max_size = 15;  ///< m, the room's side, uniform
  int min_obstacles = 8, max_obstacles = 12;
  double coverage = 0.15;               ///< area fraction of the static obstacles (fig7: ~0.13)
  int min_discs = 1, max_discs = 2;
  double disc_radius = 0.5;             ///< m, the discs' semi-axes (fig7's)
  double min_speed = 0.2, max_speed = 0.4;  ///< m/s
  double robot_speed = 0.28;            ///< m/s, to time the crossing (the LIP's mean speed on fig7: 23 m in 77 s)
  double timing_jitter = 6;             ///< s, the crossing time is uniform within this of the robot's arrival
  double pingpong_share = 0.5;          ///< fraction of discs that go back and forth
  std::optional<MapType> type;          ///< the obstacles' type; unset: drawn per scene
};

/// Scene `index` of the family, deterministic in (seed, index); named "crossing-<index>". Throws
/// std::runtime_error if no passable room is found (generateMap's attempts).
Scene generateCrossingScene(int index, unsigned seed, const CrossingSceneOptions& options = {});

/// Adds `count` discs of the family (disc_radius, min_speed-max_speed, once or back and forth, timed for
/// robot_speed) crossing the start-goal line of any scene, deterministic in rng; a disc that finds no room clear of
/// start and goal after 100 tries is left out. Returns how many were added.
int addCrossingDiscs(Scene& scene, int count, const CrossingSceneOptions& options, std::mt19937_64& rng);

}  // namespace stride
