#pragma once
// The grid seed path (beyond the paper, for maps of any size): Theta* (A. Nash, K. Daniel, S. Koenig and A. Felner,
// "Theta*: Any-Angle Path Planning on Grids", AAAI 2007), in its lazy form (Nash, Koenig and Tovey 2010), over the
// free cells of planner/corridor/free_grid.h, entered from the start and left to the goal through free cells they
// see exactly, with a weighted heuristic (GridSearchOptions::heuristic_weight). Complete in this sense: if Theta*
// finds nothing, a flood fill over the non-solid cells either proves that the goal cannot be reached (the
// start's region of non-solid cells misses the goal) or the search is repeated on a grid of half the cell size,
// down to `min_grid_cell` and `max_grid_cells`, the bound reported when hit.
#include <string>
#include <vector>

#include "planner/core/progress_sink.h"
#include "planner/corridor/obstacle_index.h"

namespace stride {

struct GridSearchOptions {
  /// Cell side (m) of the first grid. 0.2 m resolves the passages of the paper's maps (a path with 0.3 m
  /// clearance from the radius-inflated obstacles exists, docs/corridor.md) on most maps at the first try.
  double grid_cell = 0.2;
  /// Finest cell side (m) tried before reporting that no path was found (passages narrower than about two
  /// cells may be missed; a proof of "no path" does not depend on it).
  double min_grid_cell = 0.025;
  /// Bound on a grid's cells: 2^25 cells = a 1 km square at 0.2 m (14 bytes for each cell in the tiles the search
  /// reaches, the grid's byte included; the memory is taken on first touch).
  long max_grid_cells = 1L << 25;
  /// Weight w of the distance-to-goal heuristic (weighted A*, I. Pohl, "Heuristic search viewed as path finding
  /// in a graph", Artificial Intelligence 1970): f = g + w h, so the path found is at most w times the shortest
  /// grid path. 1 gives the shortest. 1.5 expands 2-5x fewer cells on the 50 m and 200 m maps for a seed path 1 %
  /// longer (median; 2.5 % on 200 m maps) and a corridor as large (docs/RESULTS.md, "Seed path searches").
  double heuristic_weight = 1.5;
};

struct GridSearchResult {
  bool found = false;
  std::string reason;      ///< why not found: "the goal is unreachable ..." when proven, else the bound hit
  std::vector<Vec2> path;  ///< start, cell centres, goal (not yet shortcut)
  long expansions = 0;     ///< Theta* expansions over all grids
};

/// Theta* from start to goal (both free in the indexed obstacles) on successively finer grids. Reports
/// "corridor: seed path" to `progress` (the expansions so far, total unknown) after each grid is built and every
/// 4096 expansions; an exception of the sink ends the search.
GridSearchResult gridSearch(const ObstacleIndex& obstacles, const Vec2& start, const Vec2& goal,
                            const GridSearchOptions& options = {}, ProgressSink* progress = nullptr);

}  // namespace stride
