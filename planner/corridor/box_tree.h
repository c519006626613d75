#pragma once
// A static tree of axis-aligned boxes (Sort-Tile-Recursive packing, S. Leutenegger, M. Lopez and J. Edgington,
// ICDE 1997) and a best-first walk that returns the boxes in non-decreasing distance to a point, one at a time
// (G. Hjaltason and H. Samet, "Distance browsing in spatial databases", TODS 1999): the cost of the first k boxes
// grows with k and the tree's depth, not with the number of boxes.
#include <queue>
#include <vector>

#include "planner/geometry/vec2.h"

namespace stride {

class BoxTree {
 public:
  explicit BoxTree(std::vector<Box2> boxes);
  size_t size() const { return boxes_.size(); }

  /// Euclidean distance from p to box (0 inside).
  static double distance(const Vec2& p, const Box2& box);

  /// The boxes in non-decreasing distance to p; equal distances in increasing index.
  class Nearest {
   public:
    Nearest(const BoxTree& tree, const Vec2& p);
    bool done() const { return heap_.empty(); }
    /// The distance of the next box (requires !done()): no box not yet returned is closer.
    double gap() const { return heap_.top().d; }
    /// The next box's index (requires !done()).
    int next();

   private:
    struct Item {
      double d;
      int level;  // -1: a box (index = its index), else a node of that level
      int index;
      bool operator>(const Item& o) const {
        return d != o.d ? d > o.d : level != o.level ? level > o.level : index > o.index;
      }
    };
    void settle();  // expands nodes until the closest item is a box
    const BoxTree& tree_;
    Vec2 p_;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap_;
  };

 private:
  struct Node {
    Box2 box;
    int first, count;  // children: levels_[level - 1][first, first + count), or order_[...] at level 0
  };
  std::vector<Box2> boxes_;
  std::vector<int> order_;                 // box indices, leaf by leaf
  std::vector<std::vector<Node>> levels_;  // levels_[0]: leaves; levels_.back(): the root alone
};

}  // namespace stride
