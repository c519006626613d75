#pragma once
// Moving obstacles as inflated ellipses (paper Sec. III-B-2, (11)): h^d(y) = (y - p)^T P (y - p) - 1 with
// P = R(phi) diag(1/a'^2, 1/b'^2) R(phi)^T. Inflation by the robot radius r: the Minkowski sum of the ellipse
// (a, b) and the disc r has support function sqrt(a^2 n1^2 + b^2 n2^2) + r, and (p + q)^2 <= (1+t) p^2 + (1+1/t) q^2
// for any t > 0, so the ellipse a'^2 = (1+t) a^2 + (1+1/t) r^2, b'^2 = (1+t) b^2 + (1+1/t) r^2 contains it. We take
// t = r / sqrt(a b), exact (a' = a + r) for a circle. (a + r, b + r) is NOT enough for an elongated ellipse.
#include <Eigen/Core>

#include "planner/scene/scene.h"

namespace stride {

struct BarrierEllipse {
  Vec2 center{0, 0};
  Eigen::Matrix2d P = Eigen::Matrix2d::Identity();  ///< shape matrix of the inflated ellipse
};

/// Inflated semi-axes (a', b') of an ellipse with semi-axes `semi_axes` for a robot of radius r.
Vec2 inflatedSemiAxes(const Vec2& semi_axes, double r);

/// The inflated ellipse of obstacle `o` at time t.
BarrierEllipse barrierAt(const MovingObstacle& o, double robot_radius, double t);

/// (11): h^d(y) >= 0 iff y is outside (or on) the inflated ellipse.
double barrierValue(const BarrierEllipse& e, const Vec2& y);

}  // namespace stride
