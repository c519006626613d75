#pragma once
// Fig. 7-class rooms, the ground of the scene families that measure the reactive loop on scenes it was not tuned
// on (crossing_scenes.h, traffic_scenes.h): a 10-15 m square room with 8-12 convex obstacles of the three map types
// of map_generator.h at ~15 % coverage, start and goal 1 m from opposite corners, passable as generateMap checks.
#include <optional>
#include <random>
#include <string>

#include "planner/scene/map_generator.h"

namespace stride {

struct RoomOptions {
  double min_size = 10, max_size = 15;  ///< m, the room's side, uniform
  int min_obstacles = 8, max_obstacles = 12;
  double coverage = 0.15;               ///< area fraction of the static obstacles (fig7: ~0.13)
  std::optional<MapType> type;          ///< the obstacles' type; unset: drawn per room
};

/// A room of a scene family and the random engine that drew it, to draw the family's moving obstacles on.
struct RoomDraw {
  Scene scene;
  std::mt19937_64 rng;
};

/// Room `index` of the family `family` ("crossing", "traffic"), named "<family>-<index, 3 digits>": the engine is
/// seeded by (seed, salt, index), the family's own salt keeping the families' draws apart; the room's side,
/// obstacle count and (unset) type are drawn from it, its obstacles by generateMap(type, count, index, seed).
/// Throws std::runtime_error if no passable room is found.
RoomDraw drawRoom(const std::string& family, unsigned salt, int index, unsigned seed, const RoomOptions& options);

}  // namespace stride
