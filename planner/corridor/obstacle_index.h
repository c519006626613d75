#pragma once
// A spatial index (Boost.Geometry's R-tree) over the bounding circles of an ObstacleSet's polygons, so that IRIS
// (planner/corridor/iris.h) visits only the obstacles near its ellipse: they come out in the order of distance,
// pulled one at a time, and the search stops pulling when the rest cannot matter.
#include <memory>

#include "planner/corridor/obstacle_set.h"

namespace stride {

class ObstacleIndex {
 public:
  /// Indexes the bounding circles (circle_centers, circle_radii) of `obstacles`, which must outlive the index.
  explicit ObstacleIndex(const ObstacleSet& obstacles);
  ~ObstacleIndex();
  const ObstacleSet& obstacles() const { return obstacles_; }

  struct Tree;
  const Tree& tree() const { return *tree_; }

 private:
  const ObstacleSet& obstacles_;
  std::unique_ptr<Tree> tree_;
};

/// The obstacles of an index in non-decreasing distance of their bounding circle's box to `p`.
class NearestObstacles {
 public:
  NearestObstacles(const ObstacleIndex& index, const Vec2& p);
  ~NearestObstacles();
  bool done() const;
  /// A lower bound on the distance from p to the bounding circle of every obstacle not yet returned by next().
  double gap() const;
  /// The next obstacle's index (requires !done()).
  int next();

 private:
  struct Query;
  std::unique_ptr<Query> query_;
};

}  // namespace stride
