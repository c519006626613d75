#pragma once
// Ellipses E = {C u + d : |u| <= 1} with C symmetric positive definite (the IRIS parametrization of Deits & Tedrake
// 2015, eq. (2)); area = pi det C.
#include <Eigen/Core>
#include <cmath>

#include "planner/geometry/vec2.h"

namespace stride {

struct Ellipse {
  Eigen::Matrix2d C = Eigen::Matrix2d::Identity();
  Vec2 d = Vec2::Zero();
  double area() const { return M_PI * C.determinant(); }
};

}  // namespace stride
