#include "planner/corridor/box_tree.h"

#include <algorithm>
#include <cmath>

namespace stride {
namespace {

constexpr int kFanout = 16;

Vec2 centre(const Box2& b) { return 0.5 * (b.min + b.max); }

Box2 merged(const Box2& a, const Box2& b) { return {a.min.cwiseMin(b.min), a.max.cwiseMax(b.max)}; }

// Sort-Tile-Recursive order of `ids` (boxes given by box(id)): vertical slices of about sqrt(leaves) leaves each by
// centre x, each slice by centre y; ties by id, so the order is deterministic.
template <class BoxOf>
void strOrder(std::vector<int>& ids, BoxOf box) {
  const size_t leaves = (ids.size() + kFanout - 1) / kFanout;
  const size_t slice = kFanout * static_cast<size_t>(std::ceil(std::sqrt(static_cast<double>(leaves))));
  auto by = [&](int axis) {
    return [&, axis](int a, int b) {
      const double ca = centre(box(a))[axis], cb = centre(box(b))[axis];
      return ca != cb ? ca < cb : a < b;
    };
  };
  std::sort(ids.begin(), ids.end(), by(0));
  for (size_t s = 0; s < ids.size(); s += slice)
    std::sort(ids.begin() + s, ids.begin() + std::min(ids.size(), s + slice), by(1));
}

}  // namespace

BoxTree::BoxTree(std::vector<Box2> boxes) : boxes_(std::move(boxes)) {
  if (boxes_.empty()) return;
  order_.resize(boxes_.size());
  for (size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<int>(i);
  strOrder(order_, [&](int i) { return boxes_[i]; });
  // Each level: consecutive groups of kFanout of the level below (in STR order) under one node.
  auto group = [](size_t n, auto boxOf) {
    std::vector<Node> nodes;
    for (size_t f = 0; f < n; f += kFanout) {
      Node nd{boxOf(f), static_cast<int>(f), static_cast<int>(std::min<size_t>(kFanout, n - f))};
      for (int k = 1; k < nd.count; ++k) nd.box = merged(nd.box, boxOf(f + k));
      nodes.push_back(nd);
    }
    return nodes;
  };
  levels_.push_back(group(order_.size(), [&](size_t k) { return boxes_[order_[k]]; }));
  while (levels_.back().size() > 1) {
    std::vector<Node>& below = levels_.back();
    std::vector<int> ids(below.size());
    for (size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<int>(i);
    strOrder(ids, [&](int i) { return below[i].box; });
    std::vector<Node> permuted;
    for (int i : ids) permuted.push_back(below[i]);
    below = std::move(permuted);
    std::vector<Node> above = group(below.size(), [&](size_t k) { return below[k].box; });
    levels_.push_back(std::move(above));
  }
}

double BoxTree::distance(const Vec2& p, const Box2& b) {
  const double dx = std::max({0.0, b.min.x() - p.x(), p.x() - b.max.x()});
  const double dy = std::max({0.0, b.min.y() - p.y(), p.y() - b.max.y()});
  return std::sqrt(dx * dx + dy * dy);
}

BoxTree::Nearest::Nearest(const BoxTree& tree, const Vec2& p) : tree_(tree), p_(p) {
  if (tree.levels_.empty()) return;
  const int top = static_cast<int>(tree.levels_.size()) - 1;
  heap_.push({distance(p, tree.levels_[top][0].box), top, 0});
  settle();
}

int BoxTree::Nearest::next() {
  const int i = heap_.top().index;
  heap_.pop();
  settle();
  return i;
}

void BoxTree::Nearest::settle() {
  while (!heap_.empty() && heap_.top().level >= 0) {
    const Item it = heap_.top();
    heap_.pop();
    const Node& nd = tree_.levels_[it.level][it.index];
    for (int k = nd.first; k < nd.first + nd.count; ++k) {
      if (it.level == 0) {
        const int b = tree_.order_[k];
        heap_.push({distance(p_, tree_.boxes_[b]), -1, b});
      } else {
        heap_.push({distance(p_, tree_.levels_[it.level - 1][k].box), it.level - 1, k});
      }
    }
  }
}

}  // namespace stride
