#pragma once
// A free room for MPC tests: one polytope, the box [0, 10] x [0, 6], toward (9, 3), with a moving obstacle in it.
#include "planner/corridor/corridor.h"
#include "planner/geometry/hpolytope.h"
#include "planner/scene/scene.h"

namespace stride {

struct FreeBox {
  Corridor corridor;  ///< H_0 = the box, w_1 = (9, 3)
  Scene scene;        ///< the box's workspace plus 1 m, robot radius 0.5 m, `o` its only moving obstacle
};

inline FreeBox freeBoxWith(const MovingObstacle& o) {
  FreeBox b;
  b.corridor.polytopes.resize(1);
  b.corridor.polytopes[0].polytope = boxPolytope(Box2{{0, 0}, {10, 6}});
  b.corridor.waypoints = {Vec2(9, 3)};
  b.scene.workspace = Box2{{-1, -1}, {11, 7}};
  b.scene.robot_radius = 0.5;
  b.scene.moving_obstacles.push_back(o);
  return b;
}

}  // namespace stride
