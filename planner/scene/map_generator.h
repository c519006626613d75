#pragma once
// The paper's random benchmark environments (Sec. III-C): 50 m x 50 m, 30/40/50/60 convex obstacles of three
// types, about 40% obstacle coverage, the same start and goal; 50 maps per type and count (600 in all).
// Each map is passable (a start-to-goal path keeping `passage_clearance` from obstacles and walls exists on a
// 0.1 m grid) and no obstacle comes within `keepout` of start or goal, as in ../shared/data/maps-sample.
#include <string>
#include <vector>

#include "planner/scene/scene.h"

namespace stride {

enum class MapType { Rect, RotRect, Poly };  ///< (i) axis-aligned rectangles, (ii) rotated rectangles, (iii) polygons

struct MapGenOptions {
  double size = 50;              ///< m, square workspace
  double coverage = 0.40;        ///< target area fraction of the union of raw obstacles (paper: "roughly 40%")
  double coverage_tolerance = 0.01;
  Vec2 start{2, 2}, goal{48, 48};
  double robot_radius = 0.5;     ///< m (paper: Digit in a 0.5 m disc)
  double keepout = 1.5;          ///< m, no obstacle this close to start or goal
  double passage_clearance = 0.8;///< m, a path with this clearance from obstacles and walls must exist
  int max_attempts = 200;        ///< bound on regenerations of one map
};

const char* toString(MapType t);

/// One map, deterministic in (seed, type, count, index). Throws std::runtime_error if max_attempts are used up.
Scene generateMap(MapType type, int count, int index, unsigned seed, const MapGenOptions& options = {});

/// Fraction of the workspace covered by the union of the obstacles, on a `cell` m grid (cell centres).
double coverageFraction(const Scene& scene, double cell = 0.1);

/// Whether a start-to-goal path with the given clearance from obstacles and walls exists on a `cell` m grid.
bool passable(const Scene& scene, double clearance, double cell = 0.1);

/// A shortest such path on the grid (4-connected, breadth first): start, the cell centres, goal; empty if none.
std::vector<Vec2> passageRoute(const Scene& scene, double clearance, double cell = 0.1);

}  // namespace stride
