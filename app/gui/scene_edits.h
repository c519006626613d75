#pragma once
// The scene edits of the GUI as pure functions: each takes a scene and returns the edited scene, or throws
// EditRefused with a message for the user (the scene is then unchanged). Results are checked with validateScene, so
// an edit can never produce a scene that would not save (e.g. an obstacle covering the start).
#include <stdexcept>
#include <string>

#include "planner/scene/scene.h"

namespace stride::gui {

/// An edit that was not applied; what() says why, in words for the status line.
class EditRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The result of an edit and, when the edit was changed to make it valid (a non-convex polygon replaced by its
/// convex hull), a note saying so.
struct EditResult {
  Scene scene;
  std::string note;
};

/// An axis-aligned rectangle of `size` (m, both > 0) centred at `center`.
EditResult addRectangle(const Scene& s, const Vec2& center, const Vec2& size);
/// A regular polygon of `sides` (3..64) with circumradius `radius` (m, > 0), its first vertex at angle `rotation`
/// (rad) from +x.
EditResult addRegularPolygon(const Scene& s, const Vec2& center, double radius, int sides, double rotation = 0);
/// A polygon from vertices in any order: a non-convex or clockwise outline is replaced by its convex hull (with a
/// note); fewer than 3 non-collinear points is refused.
EditResult addPolygon(const Scene& s, const std::vector<Vec2>& vertices);
/// Translates static obstacle `index` by `delta`.
EditResult moveObstacle(const Scene& s, int index, const Vec2& delta);
EditResult deleteObstacle(const Scene& s, int index);
/// Appends a copy of obstacle `index` shifted by `offset`.
EditResult duplicateObstacle(const Scene& s, int index, const Vec2& offset);
EditResult setStart(const Scene& s, const Vec2& p);
EditResult setGoal(const Scene& s, const Vec2& p);
EditResult setRobotRadius(const Scene& s, double radius);
EditResult setWorkspace(const Scene& s, const Box2& workspace);

/// The static obstacle containing p (the last one drawn, i.e. the highest index, if several), or -1.
int obstacleAt(const Scene& s, const Vec2& p);

/// Convex hull (Andrew's monotone chain), counter-clockwise, without collinear points.
std::vector<Vec2> convexHull(std::vector<Vec2> points);

}  // namespace stride::gui
