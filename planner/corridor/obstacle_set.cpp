#include "planner/corridor/obstacle_set.h"

namespace stride {

ObstacleSet inflateObstacles(const Scene& scene, double margin, const InflateOptions& options, double clearance) {
  ObstacleSet set;
  set.bounds = scene.freeBox(margin);
  for (const auto& o : scene.static_obstacles) {
    set.polygons.push_back(inflate(o, scene.robot_radius + margin + clearance, options));
    set.boxes.push_back(boundingBox(set.polygons.back().vertices));
    const Vec2 c = 0.5 * (set.boxes.back().min + set.boxes.back().max);
    double r = 0;
    for (const auto& v : set.polygons.back().vertices) r = std::max(r, (v - c).norm());
    set.circle_centers.push_back(c);
    set.circle_radii.push_back(r);
  }
  return set;
}

bool ObstacleSet::pointFree(const Vec2& p) const {
  if (!bounds.contains(p)) return false;
  for (size_t i = 0; i < polygons.size(); ++i)
    if (!polygonFree(i, p)) return false;
  return true;
}

bool ObstacleSet::polygonFree(size_t i, const Vec2& p) const {
  const Box2& b = boxes[i];
  if (p.x() < b.min.x() || p.x() > b.max.x() || p.y() < b.min.y() || p.y() > b.max.y()) return true;
  return !contains(polygons[i], p, -1e-12);  // strictly inside
}

bool ObstacleSet::segmentFree(const Vec2& p, const Vec2& q) const {
  if (!bounds.contains(p) || !bounds.contains(q)) return false;
  for (size_t i = 0; i < polygons.size(); ++i)
    if (segmentIntersects(polygons[i], boxes[i], p, q)) return false;
  return true;
}

}  // namespace stride
