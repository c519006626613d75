#pragma once
// Spatial indexes over an ObstacleSet's polygons. A packed tree over the boxes of their bounding circles
// (planner/corridor/box_tree.h), so that IRIS (planner/corridor/iris.h) visits only the obstacles near its ellipse:
// they come out in the order of distance, pulled one at a time, and the search stops pulling when the rest cannot
// matter. Boost.Geometry's R-tree over their bounding boxes for the point and segment tests of ObstacleSet, which
// then look only at the obstacles whose box meets the point or segment; the answers are ObstacleSet's, whose
// per-polygon tests they run.
#include <memory>
#include <vector>

#include "planner/corridor/obstacle_set.h"

namespace stride {

class ObstacleIndex {
 public:
  /// Indexes the bounding circles (circle_centers, circle_radii) of `obstacles`, which must outlive the index.
  explicit ObstacleIndex(const ObstacleSet& obstacles);
  ~ObstacleIndex();
  const ObstacleSet& obstacles() const { return obstacles_; }
  /// ObstacleSet::pointFree, through the index.
  bool pointFree(const Vec2& p) const;
  /// ObstacleSet::segmentFree, through the index.
  bool segmentFree(const Vec2& p, const Vec2& q) const;
  /// The obstacles whose bounding boxes meet `box` (and perhaps a few whose boxes are within rounding of it).
  std::vector<int> boxesMeeting(const Box2& box) const;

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
