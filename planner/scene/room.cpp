#include "planner/scene/room.h"

#include <cmath>

namespace stride {

Scene generateRoom(int index, unsigned seed, const RoomOptions& opt, std::mt19937_64& rng, const std::string& name) {
  std::uniform_real_distribution<double> U(0, 1);
  MapGenOptions m;
  m.size = std::round(10 * (opt.min_size + (opt.max_size - opt.min_size) * U(rng))) / 10;
  m.coverage = opt.coverage;
  m.start = Vec2(1, 1);
  m.goal = Vec2(m.size - 1, m.size - 1);
  const int count = opt.min_obstacles + static_cast<int>(U(rng) * (opt.max_obstacles - opt.min_obstacles + 1));
  const MapType drawn = static_cast<MapType>(static_cast<int>(U(rng) * 3) % 3);
  Scene s = generateMap(opt.type.value_or(drawn), count, index, seed, m);
  s.name = name;
  return s;
}

}  // namespace stride
