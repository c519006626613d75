#include "app/gui/scene_edits.h"

#include <algorithm>
#include <cmath>

#include "planner/core/input_error.h"
#include "planner/scene/scene_io.h"

namespace stride::gui {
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

std::vector<Vec2> convexHull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(), [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<Vec2> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {  // lower hull
    while (k >= 2 && cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i-- > 0;) {  // upper hull
    while (k >= t && cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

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

EditResult addPolygon(const Scene& s, const std::vector<Vec2>& vertices) {
  for (const Vec2& v : vertices)
    if (!std::isfinite(v.x()) || !std::isfinite(v.y())) throw EditRefused("polygon vertices must be finite");
  std::string note;
  std::vector<Vec2> v = vertices;
  if (auto problem = polygonProblem(v)) {
    if (problem->rfind("degenerate", 0) == 0) throw EditRefused("polygon refused: " + *problem);
    v = convexHull(v);
    if (v.size() < 3) throw EditRefused("polygon refused: fewer than 3 non-collinear points");
    note = "polygon replaced by its convex hull (" + std::to_string(v.size()) + " vertices; the outline was " +
           problem->substr(0, problem->find(':')) + ")";
  }
  Scene out = s;
  out.static_obstacles.push_back({v});
  return checked(std::move(out), std::move(note));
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

}  // namespace stride::gui
