#pragma once
// The scene edits of the GUI as pure functions: each takes a scene and returns the edited scene, or throws
// EditRefused with a message for the user (the scene is then unchanged). Results are checked with validateScene, so
// an edit can never produce a scene that would not save (e.g. an obstacle covering the start).
#include <optional>
#include <stdexcept>
#include <string>

#include "planner/scene/scene.h"

namespace stride::app::gui {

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
/// Moves vertex `vertex` of static obstacle `obstacle` to `to`. A result that is not convex (or turned clockwise,
/// or self-intersecting) is replaced by its convex hull, with a note (as addPolygon); a degenerate result is refused.
EditResult dragVertex(const Scene& s, int obstacle, int vertex, const Vec2& to);
/// Rotates static obstacle `index` by `degrees` (counter-clockwise) about its area centroid.
EditResult rotateObstacle(const Scene& s, int index, double degrees);
/// Area centroid of a polygon (the vertex mean for a degenerate one).
Vec2 centroid(const std::vector<Vec2>& vertices);

// Moving obstacles (ellipses with a timed path; docs/scene-format.md).
/// Path times for a constant `speed` (m/s, > 0) along `points`, starting at `t0`: t_k = t0 + length(0..k) / speed.
/// Refused if two consecutive points coincide (times must increase).
std::vector<double> timesForSpeed(const std::vector<Vec2>& points, double speed, double t0 = 0);
/// A moving obstacle with `semi_axes` along `points` (at least one) at constant `speed` from t = 0, loop once.
EditResult addMoving(const Scene& s, const Vec2& semi_axes, const std::vector<Vec2>& points, double speed);
EditResult deleteMoving(const Scene& s, int index);
EditResult setMovingLoop(const Scene& s, int index, LoopMode mode);
EditResult setMovingSemiAxes(const Scene& s, int index, const Vec2& semi_axes);
/// Recomputes the path times of moving obstacle `index` for a constant speed (the first time is kept).
EditResult setMovingSpeed(const Scene& s, int index, double speed);
/// Sets the path times (one per path point, strictly increasing).
EditResult setMovingTimes(const Scene& s, int index, const std::vector<double>& times);
/// Appends a path point, reached at `speed` (m/s, > 0) from the last one; its yaw is the last one's.
EditResult addMovingPoint(const Scene& s, int index, const Vec2& p, double speed);
/// Inserts a path point before point `before` (1 .. points - 1): between its neighbours in time, in proportion to
/// the distances from them (the other points keep their times); its yaw is the previous point's.
EditResult insertMovingPoint(const Scene& s, int index, int before, const Vec2& p);
/// Sets the yaw (rad, counter-clockwise from +x) of path point `point`.
EditResult setMovingYaw(const Scene& s, int index, int point, double yaw);
/// Translates the whole path of moving obstacle `index` by `delta` (the times are kept).
EditResult moveMoving(const Scene& s, int index, const Vec2& delta);
/// The path segment of moving obstacle `index` within `radius` (m) of p, away from its end points by more than
/// `radius` (where a click means the point itself): the index of the point it would be inserted before, or -1.
int movingSegmentAt(const Scene& s, int index, const Vec2& p, double radius);
/// Moves path point `point` (its time is kept).
EditResult moveMovingPoint(const Scene& s, int index, int point, const Vec2& to);
/// Deletes path point `point`; refused for the last remaining point.
EditResult deleteMovingPoint(const Scene& s, int index, int point);
/// The moving obstacle whose ellipse at time t contains p (highest index), or -1.
int movingAt(const Scene& s, const Vec2& p, double t);
/// Parses "once" / "repeat" / "pingpong"; nullopt otherwise.
std::optional<LoopMode> loopModeFromString(const std::string& name);

EditResult setStart(const Scene& s, const Vec2& p);
EditResult setGoal(const Scene& s, const Vec2& p);
EditResult setRobotRadius(const Scene& s, double radius);
EditResult setWorkspace(const Scene& s, const Box2& workspace);

/// The static obstacle containing p (the last one drawn, i.e. the highest index, if several), or -1.
int obstacleAt(const Scene& s, const Vec2& p);


}  // namespace stride::app::gui
