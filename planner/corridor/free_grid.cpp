#include "planner/corridor/free_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace stride {
namespace {

struct Interval {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  bool empty() const { return lo > hi; }
};

// The x-extent of the convex polygon's part with y in [ya, yb] (ya <= yb; ya == yb gives a horizontal cut).
Interval xExtent(const ConvexPolygon& poly, double ya, double yb) {
  Interval out;
  const auto& v = poly.vertices;
  for (size_t k = 0, n = v.size(); k < n; ++k) {
    const Vec2& p = v[k];
    const Vec2& q = v[(k + 1) % n];
    const double lo = std::min(p.y(), q.y()), hi = std::max(p.y(), q.y());
    if (hi < ya || lo > yb) continue;
    if (hi == lo) {  // horizontal edge inside the strip
      out.lo = std::min({out.lo, p.x(), q.x()});
      out.hi = std::max({out.hi, p.x(), q.x()});
      continue;
    }
    for (double y : {std::max(lo, ya), std::min(hi, yb)}) {
      const double x = p.x() + (y - p.y()) / (q.y() - p.y()) * (q.x() - p.x());
      out.lo = std::min(out.lo, x);
      out.hi = std::max(out.hi, x);
    }
  }
  return out;
}

int cellsAlong(double length, double cell) { return std::max(1, static_cast<int>(std::ceil(length / cell))); }

// The smallest b with 2^b >= n.
int bitsFor(int n) {
  int b = 0;
  while ((1 << b) < n) ++b;
  return b;
}

}  // namespace

FreeGrid::FreeGrid(const ObstacleIndex& obstacles, double cell, double margin)
    : obstacles_(obstacles),
      origin_(obstacles.obstacles().bounds.min),
      cell_(cell),
      margin_(margin),
      nx_(cellsAlong(obstacles.obstacles().bounds.size().x(), cell)),
      ny_(cellsAlong(obstacles.obstacles().bounds.size().y(), cell)),
      tiles_y_((ny_ + kTile - 1) / kTile),
      row_bits_(bitsFor((nx_ + kTile - 1) / kTile)),
      cells_(ids()),
      filled_(static_cast<size_t>(tiles_y_) << row_bits_, 0) {}

// The tile's cells not entirely inside the workspace (with the margin) are touched; then every obstacle whose box
// meets the tile grown by the margin is rasterized into the tile's rows and columns.
void FreeGrid::fill(int tile) const {
  filled_[tile] = 1;
  ++tiles_filled_;
  const int i0 = (tile & ((1 << row_bits_) - 1)) * kTile, j0 = (tile >> row_bits_) * kTile;
  const int i1 = std::min(nx_, i0 + kTile) - 1, j1 = std::min(ny_, j0 + kTile) - 1;
  const Box2& b = obstacles_.obstacles().bounds;
  const auto outside = [&](const Vec2& lo, const Vec2& hi) {
    return lo.x() < b.min.x() + margin_ || lo.y() < b.min.y() + margin_ || hi.x() > b.max.x() - margin_ ||
           hi.y() > b.max.y() - margin_;
  };
  const Box2 tile_box{origin_ + cell_ * Vec2(i0, j0), origin_ + cell_ * Vec2(i1 + 1, j1 + 1)};
  if (outside(tile_box.min, tile_box.max))  // a tile on the workspace's border
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const Vec2 lo = origin_ + cell_ * Vec2(i, j);
        if (outside(lo, lo + Vec2(cell_, cell_))) cells_[index(i, j)] = kTouched;
      }
  // A polygon changes a cell only if it meets the cell grown by the margin (rasterize); the index's boxes are
  // padded for rounding.
  const Vec2 grow = Vec2::Constant(margin_);
  for (int k : obstacles_.boxesMeeting({tile_box.min - grow, tile_box.max + grow}))
    rasterize(obstacles_.obstacles().polygons[k], i0, i1, j0, j1);
}

// Per row of cells: the cells meeting the polygon grown by the margin are touched (the polygon's part in the row's
// strip is convex, so its x-extent decides), and those whose square grown by the margin has its four corners in
// the polygon are solid (convexity: the corners decide). Only the cells of columns i0..i1 and rows j0..j1 are
// written; each row's extents are those of the whole polygon, so a cell's state does not depend on the tiling.
void FreeGrid::rasterize(const ConvexPolygon& poly, int ci0, int ci1, int cj0, int cj1) const {
  const double margin = margin_;
  const Box2 box = boundingBox(poly.vertices);
  const int j0 = std::max(cj0, static_cast<int>(std::floor((box.min.y() - margin - origin_.y()) / cell_)));
  const int j1 = std::min(cj1, static_cast<int>(std::floor((box.max.y() + margin - origin_.y()) / cell_)));
  for (int j = j0; j <= j1; ++j) {
    const double ya = origin_.y() + j * cell_, yb = ya + cell_;
    const Interval touch = xExtent(poly, ya - margin, yb + margin);
    if (touch.empty()) continue;
    const Interval bottom = xExtent(poly, ya - margin, ya - margin), top = xExtent(poly, yb + margin, yb + margin);
    const double in_lo = std::max(bottom.lo, top.lo), in_hi = std::min(bottom.hi, top.hi);
    const int i0 = std::max(ci0, static_cast<int>(std::floor((touch.lo - margin - origin_.x()) / cell_)));
    const int i1 = std::min(ci1, static_cast<int>(std::floor((touch.hi + margin - origin_.x()) / cell_)));
    for (int i = i0; i <= i1; ++i) {
      const double xa = origin_.x() + i * cell_, xb = xa + cell_;
      State& s = cells_[index(i, j)];
      if (xa - margin >= in_lo && xb + margin <= in_hi) s = kSolid;
      else if (s != kSolid && xb >= touch.lo - margin && xa <= touch.hi + margin) s = kTouched;
    }
  }
}

int FreeGrid::cellOf(const Vec2& p) const {
  const int i = std::clamp(static_cast<int>(std::floor((p.x() - origin_.x()) / cell_)), 0, nx_ - 1);
  const int j = std::clamp(static_cast<int>(std::floor((p.y() - origin_.y()) / cell_)), 0, ny_ - 1);
  return index(i, j);
}

bool FreeGrid::cellContains(int id, const Vec2& p) const {
  const Vec2 lo = origin_ + cell_ * Vec2(col(id), row(id));
  return p.x() >= lo.x() && p.y() >= lo.y() && p.x() <= lo.x() + cell_ && p.y() <= lo.y() + cell_;
}

// The cells met by the segment between two cell centres (J. Amanatides and A. Woo's walk in integers); through a
// grid corner it steps diagonally, the segment touching the two other cells only at that corner, which belongs
// to the free cells on either side.
bool FreeGrid::lineOfSight(int a, int b) const {
  int x = col(a), y = row(a);
  const int x1 = col(b), y1 = row(b);
  int dx = std::abs(x1 - x), dy = std::abs(y1 - y);
  const int sx = x1 > x ? 1 : -1, sy = y1 > y ? 1 : -1;
  int err = dx - dy;
  dx *= 2, dy *= 2;
  for (int n = (dx + dy) / 2; n > 0;) {
    if (!free(x, y)) return false;
    if (err > 0) {
      x += sx, err -= dy, --n;
    } else if (err < 0) {
      y += sy, err += dx, --n;
    } else {
      x += sx, y += sy, err += dx - dy, n -= 2;
    }
  }
  return free(x1, y1);
}

}  // namespace stride
