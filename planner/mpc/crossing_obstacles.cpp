#include "planner/mpc/crossing_obstacles.h"

#include <algorithm>
#include <cmath>

namespace stride {

void addCrossingObstacles(Scene& s, const std::vector<Vec2>& path, int K, std::mt19937& rng) {
  if (path.size() < 2) return;
  std::uniform_real_distribution<double> U(0, 1);
  for (int q = 0; q < K; ++q) {
    Vec2 p = path[0], dir(1, 0);
    for (int tries = 0; tries < 100; ++tries) {
      size_t j = std::min(path.size() - 1, 1 + static_cast<size_t>(U(rng) * (path.size() - 1)));
      p = path[j - 1] + U(rng) * (path[j] - path[j - 1]);
      if ((path[j] - path[j - 1]).norm() > 1e-9) dir = (path[j] - path[j - 1]).normalized();
      if ((p - s.start).norm() > 4 && (p - s.goal).norm() > 4) break;
    }
    Vec2 normal(-dir.y(), dir.x());
    MovingObstacle o;
    o.semi_axes = Vec2(0.3 + 0.4 * U(rng), 0.2 + 0.3 * U(rng));
    double speed = 0.1 + 0.15 * U(rng), half = 2.0 + 2 * U(rng), yaw = 2 * M_PI * U(rng);
    o.path = {{0, p - half * normal, yaw}, {2 * half / speed, p + half * normal, yaw}};
    o.loop = LoopMode::PingPong;
    s.moving_obstacles.push_back(o);
  }
}

}  // namespace stride
