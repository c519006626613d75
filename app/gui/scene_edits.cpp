#include "app/gui/scene_edits.h"

#include <algorithm>
#include <cmath>

#include "planner/core/input_error.h"
#include "planner/geometry/polyline.h"
#include "planner/scene/scene_io.h"

namespace stride::app::gui {
namespace {

/// Validates the edited scene; the validation message (which names the field) becomes the refusal.
EditResult checked(Scene s, std::string note = {}) {
  try {
    validateScene(s, "scene");
  } catch (const InputError& e) {
    throw EditRefused(e.field().empty() ? e.problem() : e.field() + ": " + e.problem());
  }
  return {std::move(s), std::move(note)};
}

void checkIndex(const Scene& s, int index) {
  if (index < 0 || index >= static_cast<int>(s.static_obstacles.size()))
    throw EditRefused("no static obstacle " + std::to_string(index) + " (the scene has " +
                      std::to_string(s.static_obstacles.size()) + ")");
}

}  // namespace

EditResult addRectangle(const Scene& s, const Vec2& c, const Vec2& size) {
  if (!(size.x() > 0 && size.y() > 0) || !std::isfinite(size.x()) || !std::isfinite(size.y()))
    throw EditRefused("rectangle size must be finite and > 0");
  const Vec2 h = 0.5 * size;
  Scene out = s;
  out.static_obstacles.push_back({{c + Vec2(-h.x(), -h.y()), c + Vec2(h.x(), -h.y()), c + Vec2(h.x(), h.y()),
                                   c + Vec2(-h.x(), h.y())}});
  return checked(std::move(out));
}

EditResult addRegularPolygon(const Scene& s, const Vec2& c, double radius, int sides, double rotation) {
  if (sides < 3 || sides > 64) throw EditRefused("a regular polygon needs 3 to 64 sides");
  if (!(radius > 0) || !std::isfinite(radius)) throw EditRefused("polygon radius must be finite and > 0");
  ConvexPolygon poly;
  for (int i = 0; i < sides; ++i) {
    const double a = rotation + 2 * M_PI * i / sides;
    poly.vertices.push_back(c + radius * Vec2(std::cos(a), std::sin(a)));
  }
  Scene out = s;
  out.static_obstacles.push_back(std::move(poly));
  return checked(std::move(out));
}

namespace {

/// The outline as a valid convex counter-clockwise polygon: unchanged if it is one, else its convex hull and a note
/// saying so; refused if degenerate. `what` names the polygon in messages ("polygon", "obstacle 2").
std::vector<Vec2> convexOutline(const std::vector<Vec2>& vertices, const std::string& what, std::string& note) {
  for (const Vec2& v : vertices)
    if (!std::isfinite(v.x()) || !std::isfinite(v.y())) throw EditRefused(what + " vertices must be finite");
  std::vector<Vec2> v = vertices;
  if (auto problem = polygonProblem(v)) {
    if (problem->rfind("degenerate", 0) == 0) throw EditRefused(what + " refused: " + *problem);
    v = convexHull(v);
    if (v.size() < 3) throw EditRefused(what + " refused: fewer than 3 non-collinear points");
    note = what + " replaced by its convex hull (" + std::to_string(v.size()) + " vertices; the outline was " +
           problem->substr(0, problem->find(':')) + ")";
  }
  return v;
}

}  // namespace

EditResult addPolygon(const Scene& s, const std::vector<Vec2>& vertices) {
  std::string note;
  std::vector<Vec2> v = convexOutline(vertices, "polygon", note);
  Scene out = s;
  out.static_obstacles.push_back({v});
  return checked(std::move(out), std::move(note));
}

Vec2 centroid(const std::vector<Vec2>& v) {
  Vec2 mean(0, 0);
  for (const Vec2& p : v) mean += p;
  if (v.empty()) return mean;
  mean /= static_cast<double>(v.size());
  double a2 = 0;
  Vec2 c(0, 0);
  for (size_t i = 0; i < v.size(); ++i) {  // relative to the mean, for accuracy far from the origin
    const Vec2 p = v[i] - mean, q = v[(i + 1) % v.size()] - mean;
    const double w = cross(p, q);
    a2 += w;
    c += w * (p + q);
  }
  if (std::abs(a2) < 1e-15) return mean;
  return mean + c / (3 * a2);
}

EditResult dragVertex(const Scene& s, int obstacle, int vertex, const Vec2& to) {
  checkIndex(s, obstacle);
  const auto& v = s.static_obstacles[obstacle].vertices;
  if (vertex < 0 || vertex >= static_cast<int>(v.size()))
    throw EditRefused("obstacle " + std::to_string(obstacle) + " has no vertex " + std::to_string(vertex) +
                      " (it has " + std::to_string(v.size()) + ")");
  std::vector<Vec2> moved = v;
  moved[vertex] = to;
  std::string note;
  moved = convexOutline(moved, "obstacle " + std::to_string(obstacle), note);
  Scene out = s;
  out.static_obstacles[obstacle].vertices = std::move(moved);
  return checked(std::move(out), std::move(note));
}

EditResult rotateObstacle(const Scene& s, int index, double degrees) {
  checkIndex(s, index);
  if (!std::isfinite(degrees)) throw EditRefused("rotation must be finite");
  Scene out = s;
  auto& v = out.static_obstacles[index].vertices;
  const Vec2 c = centroid(v);
  const double a = degrees * M_PI / 180, ca = std::cos(a), sa = std::sin(a);
  for (Vec2& p : v) {
    const Vec2 d = p - c;
    p = c + Vec2(ca * d.x() - sa * d.y(), sa * d.x() + ca * d.y());
  }
  return checked(std::move(out));
}

// ---- moving obstacles

namespace {

void checkMoving(const Scene& s, int index) {
  if (index < 0 || index >= static_cast<int>(s.moving_obstacles.size()))
    throw EditRefused("no moving obstacle " + std::to_string(index) + " (the scene has " +
                      std::to_string(s.moving_obstacles.size()) + ")");
}

void checkPoint(const MovingObstacle& m, int index, int point) {
  if (point < 0 || point >= static_cast<int>(m.path.size()))
    throw EditRefused("moving obstacle " + std::to_string(index) + " has no path point " + std::to_string(point) +
                      " (it has " + std::to_string(m.path.size()) + ")");
}

void checkSemiAxes(const Vec2& a) {
  if (!(a.x() > 0 && a.y() > 0) || !std::isfinite(a.x()) || !std::isfinite(a.y()))
    throw EditRefused("semi-axes must be finite and > 0");
}

}  // namespace

std::vector<double> timesForSpeed(const std::vector<Vec2>& points, double speed, double t0) {
  if (!(speed > 0) || !std::isfinite(speed)) throw EditRefused("speed must be finite and > 0");
  std::vector<double> t;
  for (size_t k = 0; k < points.size(); ++k) {
    if (k == 0) {
      t.push_back(t0);
      continue;
    }
    const double d = (points[k] - points[k - 1]).norm();
    if (!(d > 0)) throw EditRefused("path points " + std::to_string(k - 1) + " and " + std::to_string(k) +
                                    " coincide (times must increase along the path)");
    t.push_back(t.back() + d / speed);
  }
  return t;
}

EditResult addMoving(const Scene& s, const Vec2& semi_axes, const std::vector<Vec2>& points, double speed) {
  checkSemiAxes(semi_axes);
  if (points.empty()) throw EditRefused("a moving obstacle needs at least one path point");
  MovingObstacle m;
  m.semi_axes = semi_axes;
  const std::vector<double> t = points.size() > 1 ? timesForSpeed(points, speed) : std::vector<double>{0.0};
  for (size_t k = 0; k < points.size(); ++k) m.path.push_back({t[k], points[k], 0.0});
  Scene out = s;
  out.moving_obstacles.push_back(std::move(m));
  return checked(std::move(out));
}

EditResult deleteMoving(const Scene& s, int index) {
  checkMoving(s, index);
  Scene out = s;
  out.moving_obstacles.erase(out.moving_obstacles.begin() + index);
  return checked(std::move(out));
}

EditResult setMovingLoop(const Scene& s, int index, LoopMode mode) {
  checkMoving(s, index);
  Scene out = s;
  out.moving_obstacles[index].loop = mode;
  return checked(std::move(out));
}

EditResult setMovingSemiAxes(const Scene& s, int index, const Vec2& semi_axes) {
  checkMoving(s, index);
  checkSemiAxes(semi_axes);
  Scene out = s;
  out.moving_obstacles[index].semi_axes = semi_axes;
  return checked(std::move(out));
}

EditResult setMovingSpeed(const Scene& s, int index, double speed) {
  checkMoving(s, index);
  Scene out = s;
  auto& path = out.moving_obstacles[index].path;
  std::vector<Vec2> pts;
  for (const PathPoint& p : path) pts.push_back(p.p);
  const std::vector<double> t = timesForSpeed(pts, speed, path.front().t);
  for (size_t k = 0; k < path.size(); ++k) path[k].t = t[k];
  return checked(std::move(out));
}

EditResult setMovingTimes(const Scene& s, int index, const std::vector<double>& times) {
  checkMoving(s, index);
  Scene out = s;
  auto& path = out.moving_obstacles[index].path;
  if (times.size() != path.size())
    throw EditRefused("moving obstacle " + std::to_string(index) + " has " + std::to_string(path.size()) +
                      " path points, got " + std::to_string(times.size()) + " times");
  for (size_t k = 0; k < path.size(); ++k) path[k].t = times[k];
  return checked(std::move(out));
}

EditResult addMovingPoint(const Scene& s, int index, const Vec2& p, double speed) {
  checkMoving(s, index);
  if (!(speed > 0) || !std::isfinite(speed)) throw EditRefused("the speed must be > 0 m/s");
  Scene out = s;
  auto& path = out.moving_obstacles[index].path;
  const double d = (p - path.back().p).norm();
  if (!(d > 0)) throw EditRefused("the new path point is the path's last point");
  path.push_back({path.back().t + d / speed, p, path.back().yaw});
  return checked(std::move(out));
}

EditResult insertMovingPoint(const Scene& s, int index, int before, const Vec2& p) {
  checkMoving(s, index);
  const auto& old = s.moving_obstacles[index].path;
  if (before < 1 || before >= static_cast<int>(old.size()))
    throw EditRefused("a point is inserted between two path points: before must be 1.." +
                      std::to_string(old.size() - 1) + ", got " + std::to_string(before));
  const PathPoint& a = old[before - 1];
  const PathPoint& b = old[before];
  const double da = (p - a.p).norm(), db = (b.p - p).norm();
  if (!(da > 0) || !(db > 0)) throw EditRefused("the new path point coincides with a neighbour");
  Scene out = s;
  auto& path = out.moving_obstacles[index].path;
  path.insert(path.begin() + before, PathPoint{a.t + (b.t - a.t) * da / (da + db), p, a.yaw});
  return checked(std::move(out));
}

EditResult setMovingYaw(const Scene& s, int index, int point, double yaw) {
  checkMoving(s, index);
  checkPoint(s.moving_obstacles[index], index, point);
  if (!std::isfinite(yaw)) throw EditRefused("the yaw must be a finite angle");
  Scene out = s;
  out.moving_obstacles[index].path[point].yaw = yaw;
  return checked(std::move(out));
}

EditResult moveMoving(const Scene& s, int index, const Vec2& delta) {
  checkMoving(s, index);
  Scene out = s;
  for (PathPoint& pp : out.moving_obstacles[index].path) pp.p += delta;
  return checked(std::move(out));
}

int movingSegmentAt(const Scene& s, int index, const Vec2& p, double radius) {
  if (index < 0 || index >= static_cast<int>(s.moving_obstacles.size())) return -1;
  const auto& path = s.moving_obstacles[index].path;
  for (size_t k = 1; k < path.size(); ++k) {
    const Vec2 a = path[k - 1].p, b = path[k].p;
    if (segmentDistance(p, a, b) <= radius && (p - a).norm() > radius && (p - b).norm() > radius)
      return static_cast<int>(k);
  }
  return -1;
}

EditResult moveMovingPoint(const Scene& s, int index, int point, const Vec2& to) {
  checkMoving(s, index);
  checkPoint(s.moving_obstacles[index], index, point);
  Scene out = s;
  out.moving_obstacles[index].path[point].p = to;
  return checked(std::move(out));
}

EditResult deleteMovingPoint(const Scene& s, int index, int point) {
  checkMoving(s, index);
  checkPoint(s.moving_obstacles[index], index, point);
  if (s.moving_obstacles[index].path.size() == 1)
    throw EditRefused("a moving obstacle needs at least one path point (delete the obstacle instead)");
  Scene out = s;
  auto& path = out.moving_obstacles[index].path;
  path.erase(path.begin() + point);
  return checked(std::move(out));
}

int movingAt(const Scene& s, const Vec2& p, double t) {
  for (int i = static_cast<int>(s.moving_obstacles.size()) - 1; i >= 0; --i) {
    const MovingObstacle& m = s.moving_obstacles[i];
    const ObstaclePose pose = m.poseAt(t);
    const Vec2 d = p - pose.center;
    const double c = std::cos(pose.yaw), sn = std::sin(pose.yaw);
    const double u = (c * d.x() + sn * d.y()) / m.semi_axes.x(), w = (-sn * d.x() + c * d.y()) / m.semi_axes.y();
    if (u * u + w * w <= 1) return i;
  }
  return -1;
}

std::optional<LoopMode> loopModeFromString(const std::string& name) {
  if (name == "once") return LoopMode::Once;
  if (name == "repeat") return LoopMode::Repeat;
  if (name == "pingpong") return LoopMode::PingPong;
  return std::nullopt;
}

EditResult moveObstacle(const Scene& s, int index, const Vec2& delta) {
  checkIndex(s, index);
  Scene out = s;
  for (Vec2& v : out.static_obstacles[index].vertices) v += delta;
  return checked(std::move(out));
}

EditResult deleteObstacle(const Scene& s, int index) {
  checkIndex(s, index);
  Scene out = s;
  out.static_obstacles.erase(out.static_obstacles.begin() + index);
  return checked(std::move(out));
}

EditResult duplicateObstacle(const Scene& s, int index, const Vec2& offset) {
  checkIndex(s, index);
  Scene out = s;
  ConvexPolygon copy = s.static_obstacles[index];
  for (Vec2& v : copy.vertices) v += offset;
  out.static_obstacles.push_back(std::move(copy));
  return checked(std::move(out));
}

EditResult setStart(const Scene& s, const Vec2& p) {
  Scene out = s;
  out.start = p;
  return checked(std::move(out));
}

EditResult setGoal(const Scene& s, const Vec2& p) {
  Scene out = s;
  out.goal = p;
  return checked(std::move(out));
}

EditResult setRobotRadius(const Scene& s, double radius) {
  Scene out = s;
  out.robot_radius = radius;
  return checked(std::move(out));
}

EditResult setWorkspace(const Scene& s, const Box2& workspace) {
  Scene out = s;
  out.workspace = workspace;
  return checked(std::move(out));
}

int obstacleAt(const Scene& s, const Vec2& p) {
  for (int i = static_cast<int>(s.static_obstacles.size()) - 1; i >= 0; --i)
    if (contains(s.static_obstacles[i], p)) return i;
  return -1;
}

}  // namespace stride::app::gui
