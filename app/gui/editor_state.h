#pragma once
// The edit state of `stride gui` that the mouse (gui_mouse.cpp), the edit panels and the script share: the tool a
// left click uses, the selection, the drag in progress and the fields the tools take their sizes from. Plain
// values; the Document holds the scene they refer to.
#include "planner/scene/scene.h"

namespace stride::app::gui {

/// What a left click in the view does (AddPolygon: a regular polygon at the click; DrawPolygon: the next vertex of
/// a polygon, polygon_tool.h).
enum class Tool { Select, AddRectangle, AddPolygon, SetStart, SetGoal, AddMoving, AddPathPoint, DrawPolygon };
/// What a left drag in the view moves (MovingPath: the whole path of a moving obstacle, grabbed by its ellipse;
/// Push: Ctrl + drag during a Digit run, a push of the torso whose force is the drag, DigitRunController::dragForce).
enum class DragKind { None, Obstacle, Vertex, PathPoint, MovingPath, Push };

/// The selected obstacle: a static one or a moving one (at most one of the two is >= 0).
struct Selection {
  int obstacle = -1;  ///< index of the static obstacle, -1: none
  int moving = -1;    ///< index of the moving obstacle, -1: none
  void clear() { obstacle = moving = -1; }
  /// Drops indices the scene no longer has.
  void clamp(const Scene& s) {
    if (obstacle >= static_cast<int>(s.static_obstacles.size())) obstacle = -1;
    if (moving >= static_cast<int>(s.moving_obstacles.size())) moving = -1;
  }
};

/// A left drag in the view, from the press to the release (the edit is made on release).
struct Drag {
  bool active = false;
  DragKind kind = DragKind::None;
  int index = -1;          ///< the dragged vertex / path point
  Vec2 from{0, 0}, to{0, 0};  ///< ground points of the press and of the mouse now
  bool moved() const { return active && (to - from).norm() > 1e-9; }
};

/// The tools' fields in the edit panels.
struct ToolFields {
  Vec2 rect_size{1, 1};        ///< m, AddRectangle's width and depth
  double rotate_degrees = 15;  ///< the Rotate buttons' step
  Vec2 moving_axes{0.4, 0.3};  ///< m, AddMoving's semi-axes
  double moving_speed = 0.5;   ///< m/s, a new moving obstacle's speed
};

}  // namespace stride::app::gui
