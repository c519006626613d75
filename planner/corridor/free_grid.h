#pragma once
// A square grid over the robot centre's workspace, rasterized from the inflated obstacles in two conservative
// senses, for the grid seed path (planner/corridor/grid_seed_path.h):
//   - free:  the closed cell lies inside the workspace and keeps `margin` from every obstacle, so any segment
//            inside free cells is collision-free;
//   - solid: the closed cell lies in the open interior of one obstacle, so no free point is in it and a region of
//            non-solid cells that holds the start but not the goal proves that no path exists.
// Every other cell is neither (it touches an obstacle or the workspace boundary).
#include <cstdint>
#include <vector>

#include "planner/corridor/obstacle_set.h"

namespace stride {

class FreeGrid {
 public:
  /// Cells of side `cell` (m) from obstacles.bounds.min, covering obstacles.bounds; `margin` (m) as above.
  FreeGrid(const ObstacleSet& obstacles, double cell, double margin = 1e-6);

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double cell() const { return cell_; }
  int index(int i, int j) const { return j * nx_ + i; }
  int col(int id) const { return id % nx_; }
  int row(int id) const { return id / nx_; }
  bool inside(int i, int j) const { return i >= 0 && j >= 0 && i < nx_ && j < ny_; }
  bool free(int i, int j) const { return inside(i, j) && state_[index(i, j)] == kFree; }
  bool solid(int i, int j) const { return inside(i, j) && state_[index(i, j)] == kSolid; }
  Vec2 center(int id) const { return center(col(id), row(id)); }
  Vec2 center(int i, int j) const { return origin_ + cell_ * Vec2(i + 0.5, j + 0.5); }
  /// The cell (i, j) whose half-open square holds p (clamped to the grid).
  int cellOf(const Vec2& p) const;
  /// Whether the closed square of cell id contains p.
  bool cellContains(int id, const Vec2& p) const;
  /// Every cell the segment between the centres of cells a and b passes through is free (supercover walk).
  bool lineOfSight(int a, int b) const;

 private:
  enum State : std::uint8_t { kFree, kTouched, kSolid };
  void rasterize(const ConvexPolygon& poly, double margin);

  Vec2 origin_;
  double cell_;
  int nx_, ny_;
  std::vector<State> state_;
};

}  // namespace stride
