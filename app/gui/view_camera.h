#pragma once
// Mouse control of the GUI's 3-D view: orbit, pan and zoom of MuJoCo's free camera, and the ground point under the
// mouse (for clicks in the view: placing start, goal and obstacles, selecting and dragging obstacles).
#include <optional>

#include "planner/geometry/vec2.h"
#include "render/view.h"

namespace stride::app::gui {

/// Rotates the camera by a mouse move of (dx, dy) pixels (0.3 degrees per pixel; elevation kept in [-90, -5]).
void orbit(render::OrbitCamera& cam, double dx, double dy);
/// Moves the look-at point in the ground plane so that the ground follows a mouse move of (dx, dy) pixels in a view
/// `height` pixels tall with vertical field of view `fovy` (degrees).
void pan(render::OrbitCamera& cam, double dx, double dy, int height, double fovy);
/// Scroll wheel: `clicks` > 0 moves closer (10 % per click).
void zoom(render::OrbitCamera& cam, double clicks);

/// The point of the ground plane z = 0 seen at pixel (px, py) (from the view's top left) of a width x height view,
/// or nullopt if that pixel looks above the horizon.
std::optional<Vec2> groundPoint(const render::OrbitCamera& cam, double fovy, int width, int height, double px,
                                double py);

}  // namespace stride::app::gui
