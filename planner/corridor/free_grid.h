#pragma once
// A square grid over the robot centre's workspace, rasterized from the inflated obstacles in two conservative
// senses, for the grid seed path (planner/corridor/grid_seed_path.h):
//   - free:  the closed cell lies inside the workspace and keeps `margin` from every obstacle, so any segment
//            inside free cells is collision-free;
//   - solid: the closed cell lies in the open interior of one obstacle, so no free point is in it and a region of
//            non-solid cells that holds the start but not the goal proves that no path exists.
// Every other cell is neither (it touches an obstacle or the workspace boundary).
//
// The grid is stored in tiles of kTile x kTile cells, each rasterized when one of its cells is first asked about,
// from the obstacles whose boxes meet it (through the index): a search that visits a band of a big map pays for
// that band only, in time and in memory (the cells' memory is zero pages until touched). A cell's state does not
// depend on the order in which tiles are filled. Not thread-safe: one grid per search.
#include <cstdint>
#include <vector>

#include "planner/corridor/obstacle_index.h"
#include "planner/corridor/zeroed_array.h"

namespace stride {

class FreeGrid {
 public:
  /// Cells of side `cell` (m) from obstacles.bounds.min, covering obstacles.bounds; `margin` (m) as above.
  /// `obstacles` must outlive the grid.
  FreeGrid(const ObstacleIndex& obstacles, double cell, double margin = 1e-6);

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double cell() const { return cell_; }
  /// The size of an array indexed by cell ids (the tiles' cells, a little more than nx * ny).
  size_t ids() const { return static_cast<size_t>(tiles_y_) << (row_bits_ + 2 * kTileBits); }
  /// Cell ids run tile by tile (a row of tiles padded to a power of two), so that nearby cells have nearby ids.
  int index(int i, int j) const {
    return ((j >> kTileBits) << (row_bits_ + 2 * kTileBits)) | ((i >> kTileBits) << (2 * kTileBits)) |
           ((j & (kTile - 1)) << kTileBits) | (i & (kTile - 1));
  }
  int col(int id) const {
    return ((id >> (2 * kTileBits)) & ((1 << row_bits_) - 1)) << kTileBits | (id & (kTile - 1));
  }
  int row(int id) const {
    return (id >> (row_bits_ + 2 * kTileBits)) << kTileBits | ((id >> kTileBits) & (kTile - 1));
  }
  bool inside(int i, int j) const { return i >= 0 && j >= 0 && i < nx_ && j < ny_; }
  bool free(int i, int j) const { return inside(i, j) && state(index(i, j)) == kFree; }
  bool solid(int i, int j) const { return inside(i, j) && state(index(i, j)) == kSolid; }
  Vec2 center(int id) const { return center(col(id), row(id)); }
  Vec2 center(int i, int j) const { return origin_ + cell_ * Vec2(i + 0.5, j + 0.5); }
  /// The cell (i, j) whose half-open square holds p (clamped to the grid).
  int cellOf(const Vec2& p) const;
  /// Whether the closed square of cell id contains p.
  bool cellContains(int id, const Vec2& p) const;
  /// Every cell the segment between the centres of cells a and b passes through is free (supercover walk).
  bool lineOfSight(int a, int b) const;
  /// Tiles rasterized so far.
  long tilesFilled() const { return tiles_filled_; }

 private:
  static constexpr int kTileBits = 4, kTile = 1 << kTileBits;
  enum State : std::uint8_t { kFree = 0, kTouched, kSolid };  // kFree = 0: a fresh tile's zero memory
  State state(int id) const {
    const int tile = id >> (2 * kTileBits);  // the tile's index in filled_
    if (!filled_[tile]) fill(tile);
    return cells_[id];
  }
  void fill(int tile) const;
  void rasterize(const ConvexPolygon& poly, int i0, int i1, int j0, int j1) const;

  const ObstacleIndex& obstacles_;
  Vec2 origin_;
  double cell_, margin_;
  int nx_, ny_, tiles_y_;
  int row_bits_;  // a row of tiles holds 2^row_bits_ tiles
  ZeroedArray<State> cells_;  // zero pages until a tile is filled
  mutable std::vector<std::uint8_t> filled_;
  mutable long tiles_filled_ = 0;
};

}  // namespace stride
