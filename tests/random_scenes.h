#pragma once
// Random scenes of rotated rectangles in squares of several sizes, for property tests (independent of the map
// generator, whose maps are passable by construction).
#include <cmath>
#include <random>
#include <string>

#include "planner/scene/scene.h"

namespace stride::test {

/// `count` rotated rectangles (sides in [0.3, max_side] m) in a `size` m square, none within 1 m of the start
/// (size/10, size/10) or the goal (size - 4, size - 4); with `fence`, walls around the goal as well, with a door
/// of random width in [0, 2] m.
inline Scene randomScene(unsigned seed, double size, int count, double max_side, bool fence = false) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  Scene s;
  s.name = "random-" + std::to_string(seed);
  s.workspace = {{0, 0}, {size, size}};
  s.robot_radius = 0.3;
  s.start = {0.1 * size, 0.1 * size};
  s.goal = {size - 4, size - 4};
  auto rect = [](const Vec2& c, double w, double h, double yaw) {
    const Vec2 ax(std::cos(yaw), std::sin(yaw)), ay(-std::sin(yaw), std::cos(yaw));
    return ConvexPolygon{{c - w * ax - h * ay, c + w * ax - h * ay, c + w * ax + h * ay, c - w * ax + h * ay}};
  };
  while (static_cast<int>(s.static_obstacles.size()) < count) {
    const Vec2 c(size * u(rng), size * u(rng));
    const double w = 0.15 + 0.5 * (max_side - 0.3) * u(rng), h = 0.15 + 0.5 * (max_side - 0.3) * u(rng);
    if ((c - s.start).norm() < std::hypot(w, h) + 1 + s.robot_radius ||
        (c - s.goal).norm() < std::hypot(w, h) + 1 + s.robot_radius)
      continue;
    s.static_obstacles.push_back(rect(c, w, h, M_PI * u(rng)));
  }
  if (fence) {  // walls of thickness t around the goal, the right one with a door of width `door` (maybe closed)
    auto box = [](double x0, double y0, double x1, double y1) {
      return ConvexPolygon{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
    };
    const double x = s.goal.x(), y = s.goal.y(), r = 1.5, t = 0.2, door = 2.0 * u(rng);
    s.static_obstacles.push_back(box(x - r - t, y - r - t, x + r + t, y - r));
    s.static_obstacles.push_back(box(x - r - t, y + r, x + r + t, y + r + t));
    s.static_obstacles.push_back(box(x - r - t, y - r, x - r, y + r));
    s.static_obstacles.push_back(box(x + r, y - r, x + r + t, y - door / 2));
    s.static_obstacles.push_back(box(x + r, y + door / 2, x + r + t, y + r));
  }
  return s;
}

}  // namespace stride::test
