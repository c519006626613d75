#include "planner/scene/scene.h"

#include "planner/geometry/ellipse_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stride {

const char* toString(LoopMode m) {
  switch (m) {
    case LoopMode::Once: return "once";
    case LoopMode::Repeat: return "repeat";
    case LoopMode::PingPong: return "pingpong";
  }
  return "once";
}

Box2 Scene::freeBox(double margin) const {
  const double r = robot_radius + margin;
  return Box2{workspace.min + Vec2::Constant(r), workspace.max - Vec2::Constant(r)};
}

ObstaclePose MovingObstacle::poseAt(double t) const {
  if (path.empty()) return {};
  if (path.size() == 1) return {path[0].p, path[0].yaw};
  const double t0 = path.front().t, t1 = path.back().t, period = t1 - t0;
  double s = t;
  if (s > t1 && period > 0) {
    if (loop == LoopMode::Repeat) {
      s = t0 + std::fmod(s - t0, period);
    } else if (loop == LoopMode::PingPong) {
      double k = std::fmod(s - t0, 2 * period);
      s = k <= period ? t0 + k : t1 - (k - period);
    }
  }
  if (s <= t0) return {path.front().p, path.front().yaw};
  if (s >= t1) return {path.back().p, path.back().yaw};
  size_t i = 1;
  while (path[i].t < s) ++i;
  const PathPoint &a = path[i - 1], &b = path[i];
  double u = (s - a.t) / (b.t - a.t);
  double dyaw = std::remainder(b.yaw - a.yaw, 2 * M_PI);
  return {a.p + u * (b.p - a.p), a.yaw + u * dyaw};
}

double staticClearance(const Scene& scene, int j, const Vec2& y) {
  return polygonSignedDistance(scene.static_obstacles[j], y) - scene.robot_radius;
}

double movingClearance(const MovingObstacle& o, const ObstaclePose& q, double radius, const Vec2& y) {
  return ellipseSignedDistance(o.semi_axes, q.center, q.yaw, y) - radius;
}

double movingClearance(const Scene& scene, int j, const Vec2& y, double t) {
  const MovingObstacle& o = scene.moving_obstacles[j];
  return movingClearance(o, o.poseAt(t), scene.robot_radius, y);
}

double staticClearance(const Scene& scene, const Vec2& y) {
  double d = std::numeric_limits<double>::infinity();
  for (size_t j = 0; j < scene.static_obstacles.size(); ++j)
    d = std::min(d, staticClearance(scene, static_cast<int>(j), y));
  return d;
}

bool parkedFrom(const MovingObstacle& o, double t) {
  if (o.path.size() == 1) return true;
  return !o.path.empty() && o.loop == LoopMode::Once && t >= o.path.back().t;
}

ConvexPolygon enclosingPolygon(const MovingObstacle& o, const ObstaclePose& q, int sides) {
  sides = std::max(sides, 3);
  const double grow = 1.0 / std::cos(M_PI / sides);  // a regular n-gon with inradius 1
  const double c = std::cos(q.yaw), s = std::sin(q.yaw);
  ConvexPolygon p;
  for (int k = 0; k < sides; ++k) {
    const double a = 2 * M_PI * (k + 0.5) / sides;
    const double ex = o.semi_axes.x() * grow * std::cos(a), ey = o.semi_axes.y() * grow * std::sin(a);
    p.vertices.push_back(q.center + Vec2(c * ex - s * ey, s * ex + c * ey));
  }
  return p;
}

Scene withParkedObstacles(const Scene& scene, double t) {
  Scene out = scene;
  for (const MovingObstacle& o : scene.moving_obstacles)
    if (parkedFrom(o, t)) out.static_obstacles.push_back(enclosingPolygon(o, o.poseAt(t)));
  return out;
}

}  // namespace stride
