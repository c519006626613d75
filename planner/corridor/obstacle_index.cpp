#include "planner/corridor/obstacle_index.h"

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <utility>
#include <vector>

namespace stride {
namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

using Point = bg::model::point<double, 2, bg::cs::cartesian>;
using Box = bg::model::box<Point>;
using Value = std::pair<Box, int>;

struct ObstacleIndex::Tree {
  bgi::rtree<Value, bgi::rstar<16>> rtree;
};

ObstacleIndex::ObstacleIndex(const ObstacleSet& obstacles) : obstacles_(obstacles), tree_(new Tree) {
  std::vector<Value> values;
  for (size_t i = 0; i < obstacles.circle_centers.size(); ++i) {
    const Vec2& c = obstacles.circle_centers[i];
    const double r = obstacles.circle_radii[i];
    values.push_back({Box(Point(c.x() - r, c.y() - r), Point(c.x() + r, c.y() + r)), static_cast<int>(i)});
  }
  tree_->rtree = bgi::rtree<Value, bgi::rstar<16>>(values.begin(), values.end());  // bulk loading (packing)
}

ObstacleIndex::~ObstacleIndex() = default;

struct NearestObstacles::Query {
  Point p;
  bgi::rtree<Value, bgi::rstar<16>>::const_query_iterator it, end;
};

NearestObstacles::NearestObstacles(const ObstacleIndex& index, const Vec2& p) : query_(new Query) {
  const auto& rtree = index.tree().rtree;
  query_->p = Point(p.x(), p.y());
  query_->end = rtree.qend();
  query_->it = rtree.empty() ? query_->end : rtree.qbegin(bgi::nearest(query_->p, static_cast<unsigned>(rtree.size())));
}

NearestObstacles::~NearestObstacles() = default;

bool NearestObstacles::done() const { return query_->it == query_->end; }

double NearestObstacles::gap() const { return bg::distance(query_->p, query_->it->first); }

int NearestObstacles::next() { return (query_->it++)->second; }

}  // namespace stride
