#pragma once
// What one frame shows, beyond the scene model: a read-only snapshot taken from the simulation loop (the renderer
// never reaches into the planner or controller).
#include <array>
#include <string>
#include <vector>

#include "planner/geometry/vec2.h"

namespace stride::render {

struct Footprint {
  Vec2 position{0, 0};
  double yaw = 0;
  bool left = true;
};

/// A generic overlay: a polyline of capsules at height z (closed: the last point joins the first). `tag` names
/// what it shows (for tests and tools; the renderer ignores it).
struct OverlayPolyline {
  std::vector<Vec2> points;
  bool closed = false;
  std::array<float, 4> rgba{0, 0, 0, 1};
  double width = 0.02;  ///< m, capsule radius
  double z = 0.05;      ///< m
  std::string tag;
};

/// A generic marker: a sphere of `radius` centred at height z, or (flat) a thin disc lying at height z.
struct OverlayDisc {
  Vec2 center{0, 0};
  double radius = 0.1;  ///< m
  bool flat = false;
  std::array<float, 4> rgba{0, 0, 0, 1};
  double z = 0.1;       ///< m
  std::string tag;
};

struct FrameSnapshot {
  double t = 0;                         ///< s, scene time (moving obstacles are drawn at their pose at t)
  Vec2 com{0, 0};                       ///< robot COM (ground projection)
  bool show_robot = true;
  /// qpos of the robot model given to FrameRenderer::setRobotModel (Digit); empty: the LIP marker is drawn.
  std::vector<double> robot_qpos;
  bool has_stance = false;
  Vec2 stance_foot{0, 0};               ///< the leg line runs from the COM to here
  std::vector<Footprint> footsteps;     ///< executed and planned footprints
  std::vector<Vec2> executed_path;      ///< COM path so far
  std::vector<Vec2> predicted_path;     ///< the MPC's prediction over its horizon
  std::vector<std::vector<Vec2>> moving_predictions;  ///< per moving obstacle, centres over the horizon
  int active_polytope = -1;             ///< the polytope of the running MPC(i)
  std::vector<std::string> hud_left;    ///< HUD lines: labels
  std::vector<std::string> hud_right;   ///< HUD lines: values
  std::vector<float> tracking_error_t;  ///< strip chart: times (s) ...
  std::vector<float> tracking_error;    ///< ... and COM tracking error (m)
  std::vector<OverlayPolyline> polylines;  ///< generic overlays (drawn in order, before the robot's)
  std::vector<OverlayDisc> discs;
};

}  // namespace stride::render
