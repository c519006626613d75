#pragma once
// 2-D points and vectors of the planning plane (metres, world frame).
#include <Eigen/Core>

namespace stride {

using Vec2 = Eigen::Vector2d;

/// z-component of the cross product a x b.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Axis-aligned box [min, max].
struct Box2 {
  Vec2 min{0, 0}, max{0, 0};
  bool contains(const Vec2& p, double margin = 0) const {
    return p.x() >= min.x() + margin && p.x() <= max.x() - margin && p.y() >= min.y() + margin &&
           p.y() <= max.y() - margin;
  }
  Vec2 size() const { return max - min; }
};

}  // namespace stride
