#include "planner/mpc/moving_barrier.h"

#include <cmath>

namespace stride {

Vec2 inflatedSemiAxes(const Vec2& s, double r) {
  if (r <= 0) return s;
  double t = r / std::sqrt(s.x() * s.y());
  return Vec2(std::sqrt((1 + t) * s.x() * s.x() + (1 + 1 / t) * r * r),
              std::sqrt((1 + t) * s.y() * s.y() + (1 + 1 / t) * r * r));
}

BarrierEllipse barrierAt(const MovingObstacle& o, double robot_radius, double t) {
  ObstaclePose pose = o.poseAt(t);
  Vec2 ax = inflatedSemiAxes(o.semi_axes, robot_radius);
  Eigen::Matrix2d R;
  R << std::cos(pose.yaw), -std::sin(pose.yaw), std::sin(pose.yaw), std::cos(pose.yaw);
  BarrierEllipse e;
  e.center = pose.center;
  e.P = R * Eigen::Vector2d(1 / (ax.x() * ax.x()), 1 / (ax.y() * ax.y())).asDiagonal() * R.transpose();
  return e;
}

double barrierValue(const BarrierEllipse& e, const Vec2& y) {
  Vec2 d = y - e.center;
  return d.dot(e.P * d) - 1;  // (11)
}

}  // namespace stride
