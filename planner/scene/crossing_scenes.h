#pragma once
// Fig. 7-class scenes for measuring the reactive loop on scenes it was not tuned on: a room (room.h) and one or two
// discs crossing the start-goal line at 0.2-0.4 m/s, timed to meet the robot near the
// crossing (it walks at about 0.28 m/s), either once (then resting off the line, where the room stays passable:
// a disc at rest counts as a static obstacle in that check) or back and forth.
#include <optional>
#include <random>

#include "planner/scene/room.h"

namespace stride {

struct CrossingSceneOptions {
  RoomOptions room;
  int min_discs = 1, max_discs = 2;
  double disc_radius = 0.5;             ///< m, the discs' semi-axes (fig7's)
  double min_speed = 0.2, max_speed = 0.4;  ///< m/s
  double robot_speed = 0.28;            ///< m/s, to time the crossing (the LIP's mean speed on fig7: 23 m in 77 s)
  double timing_jitter = 6;             ///< s, the crossing time is uniform within this of the robot's arrival
  double pingpong_share = 0.5;          ///< fraction of discs that go back and forth
};

/// Scene `index` of the family, deterministic in (seed, index); named "crossing-<index>". Throws
/// std::runtime_error if no passable room is found (generateMap's attempts).
Scene generateCrossingScene(int index, unsigned seed, const CrossingSceneOptions& options = {});

/// Adds `count` discs of the family (disc_radius, min_speed-max_speed, once or back and forth, timed for
/// robot_speed) crossing the start-goal line of any scene, deterministic in rng; a disc that finds no room clear of
/// start and goal after 100 tries is left out. Returns how many were added.
int addCrossingDiscs(Scene& scene, int count, const CrossingSceneOptions& options, std::mt19937_64& rng);

}  // namespace stride
