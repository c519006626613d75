#include "planner/scene/room.h"

#include <cmath>
#include <cstdio>

namespace stride {

RoomDraw drawRoom(const std::string& family, unsigned salt, int index, unsigned seed, const RoomOptions& opt) {
  std::seed_seq seq{seed, salt, static_cast<unsigned>(index)};
  RoomDraw d{Scene{}, std::mt19937_64(seq)};
  std::uniform_real_distribution<double> U(0, 1);
  MapGenOptions m;
  m.size = std::round(10 * (opt.min_size + (opt.max_size - opt.min_size) * U(d.rng))) / 10;
  m.coverage = opt.coverage;
  m.start = Vec2(1, 1);
  m.goal = Vec2(m.size - 1, m.size - 1);
  const int count = opt.min_obstacles + static_cast<int>(U(d.rng) * (opt.max_obstacles - opt.min_obstacles + 1));
  const MapType drawn = static_cast<MapType>(static_cast<int>(U(d.rng) * 3) % 3);
  d.scene = generateMap(opt.type.value_or(drawn), count, index, seed, m);
  char name[64];
  std::snprintf(name, sizeof name, "%s-%03d", family.c_str(), index);
  d.scene.name = name;
  return d;
}

}  // namespace stride
