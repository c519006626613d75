#include "planner/scene/crossing_scenes.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/geometry/polyline.h"

namespace stride {
namespace {

/// A disc crossing the segment start-goal at a random fraction of it, or nothing after 100 tries.
std::optional<MovingObstacle> crossingDisc(const Scene& s, const CrossingSceneOptions& opt, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> U(0, 1);
  const Vec2 line = s.goal - s.start;
  const double L = line.norm();
  const Vec2 along = line / L, across(-along.y(), along.x());
  const double keep = opt.disc_radius + s.robot_radius + 1.0;  // from start and goal, and inside the room
  for (int tries = 0; tries < 100; ++tries) {
    const double f = 0.25 + 0.5 * U(rng), angle = (U(rng) - 0.5) * M_PI / 3, speed =
        opt.min_speed + (opt.max_speed - opt.min_speed) * U(rng);
    const Vec2 cross = s.start + f * line, dir = std::cos(angle) * across + std::sin(angle) * along;
    const double half = 3 + 2 * U(rng), sign = U(rng) < 0.5 ? 1 : -1;
    const Vec2 a = cross - sign * half * dir, b = cross + sign * half * dir;
    if (!s.workspace.contains(a, opt.disc_radius) || !s.workspace.contains(b, opt.disc_radius)) continue;
    if (segmentDistance(s.start, a, b) < keep || segmentDistance(s.goal, a, b) < keep) continue;
    const double meet = f * L / opt.robot_speed + (2 * U(rng) - 1) * opt.timing_jitter;  // at the crossing
    const double t0 = std::max(0.0, meet - half / speed), t1 = t0 + 2 * half / speed;
    MovingObstacle o;
    o.semi_axes = Vec2(opt.disc_radius, opt.disc_radius);
    o.path = {{t0, a, 0}, {t1, b, 0}};
    o.loop = U(rng) < opt.pingpong_share ? LoopMode::PingPong : LoopMode::Once;
    if (o.loop == LoopMode::Once) {  // at rest at b for good: the room must stay passable with every disc at rest
      Scene with = s;
      with.moving_obstacles.push_back(o);
      const double forever = std::numeric_limits<double>::infinity();
      if (!passable(withParkedObstacles(with, forever), MapGenOptions{}.passage_clearance)) continue;
    }
    return o;
  }
  return std::nullopt;
}

}  // namespace

Scene generateCrossingScene(int index, unsigned seed, const CrossingSceneOptions& opt) {
  RoomDraw d = drawRoom("crossing", 7u, index, seed, opt.room);
  std::uniform_real_distribution<double> U(0, 1);
  const int discs = opt.min_discs + static_cast<int>(U(d.rng) * (opt.max_discs - opt.min_discs + 1));
  addCrossingDiscs(d.scene, discs, opt, d.rng);
  return d.scene;
}

int addCrossingDiscs(Scene& s, int count, const CrossingSceneOptions& opt, std::mt19937_64& rng) {
  int added = 0;
  for (int q = 0; q < count; ++q)
    if (auto o = crossingDisc(s, opt, rng)) s.moving_obstacles.push_back(*o), ++added;
  return added;
}

}  // namespace stride
