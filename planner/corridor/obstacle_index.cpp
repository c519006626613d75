#include "planner/corridor/obstacle_index.h"

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <utility>
#include <vector>

#include "planner/corridor/box_tree.h"

namespace stride {
namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

using Point = bg::model::point<double, 2, bg::cs::cartesian>;
using Box = bg::model::box<Point>;
using Value = std::pair<Box, int>;

namespace {

std::vector<Box2> circleBoxes(const ObstacleSet& obstacles) {
  std::vector<Box2> out;
  for (size_t i = 0; i < obstacles.circle_centers.size(); ++i) {
    const Vec2 r = Vec2::Constant(obstacles.circle_radii[i]);
    out.push_back({obstacles.circle_centers[i] - r, obstacles.circle_centers[i] + r});
  }
  return out;
}

}  // namespace

struct ObstacleIndex::Tree {
  BoxTree circles;                          ///< the bounding circles' boxes (the nearest query of IRIS)
  bgi::rtree<Value, bgi::rstar<16>> boxes;  ///< the polygons' bounding boxes, grown by a rounding margin
};

ObstacleIndex::ObstacleIndex(const ObstacleSet& obstacles)
    : obstacles_(obstacles), tree_(new Tree{BoxTree(circleBoxes(obstacles)), {}}) {
  std::vector<Value> boxes;
  for (size_t i = 0; i < obstacles.boxes.size(); ++i) {
    // Grown so that no rounding in the tree's box tests can miss a polygon the exact tests would find.
    const Box2& b = obstacles.boxes[i];
    const double pad = 1e-9 * (1 + b.min.cwiseAbs().cwiseMax(b.max.cwiseAbs()).maxCoeff());
    boxes.push_back({Box(Point(b.min.x() - pad, b.min.y() - pad), Point(b.max.x() + pad, b.max.y() + pad)),
                     static_cast<int>(i)});
  }
  tree_->boxes = bgi::rtree<Value, bgi::rstar<16>>(boxes.begin(), boxes.end());  // bulk loading (packing)
}

ObstacleIndex::~ObstacleIndex() = default;

bool ObstacleIndex::pointFree(const Vec2& p) const {
  if (!obstacles_.bounds.contains(p)) return false;
  const Point pt(p.x(), p.y());
  for (auto it = tree_->boxes.qbegin(bgi::intersects(pt)); it != tree_->boxes.qend(); ++it)
    if (!obstacles_.polygonFree(it->second, p)) return false;
  return true;
}

bool ObstacleIndex::segmentFree(const Vec2& p, const Vec2& q) const {
  if (!obstacles_.bounds.contains(p) || !obstacles_.bounds.contains(q)) return false;
  const bg::model::segment<Point> seg(Point(p.x(), p.y()), Point(q.x(), q.y()));
  for (auto it = tree_->boxes.qbegin(bgi::intersects(seg)); it != tree_->boxes.qend(); ++it)
    if (segmentIntersects(obstacles_.polygons[it->second], obstacles_.boxes[it->second], p, q)) return false;
  return true;
}

std::vector<int> ObstacleIndex::boxesMeeting(const Box2& b) const {
  std::vector<int> out;
  const Box box(Point(b.min.x(), b.min.y()), Point(b.max.x(), b.max.y()));
  for (auto it = tree_->boxes.qbegin(bgi::intersects(box)); it != tree_->boxes.qend(); ++it)
    out.push_back(it->second);
  return out;
}

struct NearestObstacles::Query {
  BoxTree::Nearest nearest;
};

NearestObstacles::NearestObstacles(const ObstacleIndex& index, const Vec2& p)
    : query_(new Query{BoxTree::Nearest(index.tree().circles, p)}) {}

NearestObstacles::~NearestObstacles() = default;

bool NearestObstacles::done() const { return query_->nearest.done(); }

double NearestObstacles::gap() const { return query_->nearest.gap(); }

int NearestObstacles::next() { return query_->nearest.next(); }

}  // namespace stride
