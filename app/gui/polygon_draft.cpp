#include "app/gui/polygon_draft.h"

#include <algorithm>

#include "planner/geometry/polygon.h"

namespace stride::app::gui {

PolygonDraft::Click PolygonDraft::click(const Vec2& p, double close_radius) {
  if (!vertices_.empty() && (vertices_.back() - p).norm() <= kSamePoint) return Click::Duplicate;  // a double click
  if (!vertices_.empty() && (vertices_.front() - p).norm() <= close_radius) return Click::Closes;
  for (const Vec2& v : vertices_)
    if ((v - p).norm() <= kSamePoint) return Click::Duplicate;
  vertices_.push_back(p);
  return Click::Added;
}

void PolygonDraft::removeLast() {
  if (!vertices_.empty()) vertices_.pop_back();
}

std::vector<Vec2> PolygonDraft::counterClockwise() const {
  std::vector<Vec2> v = vertices_;
  if (v.size() >= 3 && signedArea(v) < 0) std::reverse(v.begin(), v.end());
  return v;
}

bool PolygonDraft::convex() const { return vertices_.size() >= 3 && !polygonProblem(counterClockwise()); }

EditResult PolygonDraft::finish(const Scene& s) const {
  if (vertices_.size() < 3)
    throw EditRefused("a polygon needs at least 3 distinct points (it has " + std::to_string(vertices_.size()) + ")");
  const std::vector<Vec2> v = counterClockwise();
  if (const auto problem = polygonProblem(v); problem && problem->rfind("degenerate", 0) == 0)
    throw EditRefused("the " + std::to_string(v.size()) + " points are on one line");
  return addPolygon(s, v);
}

}  // namespace stride::app::gui
