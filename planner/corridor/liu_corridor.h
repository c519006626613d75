#pragma once
// The comparison corridor of the paper's Sec. III-C-1 / Fig. 4: the safe flight corridor of Liu et al.,
// "Planning dynamically feasible trajectories for quadrotors using safe flight corridors in 3-D complex
// environments", RA-L 2(3), 2017 (the paper's ref. [22]; implementation DecompUtil, ref. [29]), in 2-D.
//
// For each segment p_i p_{i+1} of the seed path (Liu et al. Sec. III-A, "convex decomposition"):
//   1. the ellipse is the circle with the segment as diameter; while cloud points lie strictly inside it, its minor
//      semi-axis is shrunk so that the point closest in the ellipse metric lies on it (major axis = the segment);
//   2. half-planes: repeatedly take the remaining cloud point closest in the ellipse metric, add the half-plane
//      through it tangent to the scaled ellipse, drop every point it cuts off, until no point is left;
//   3. intersect with the local bounding box (oriented along the segment) and the workspace box.
// Only cloud points inside the local box are considered (as DecompUtil does). The polytopes are those of the
// segments, in order; nothing is bridged: consecutive polytopes that do not overlap are a reported failure.
#include <string>
#include <vector>

#include "planner/corridor/obstacle_set.h"
#include "planner/corridor/poly_fs_gen.h"
#include "planner/corridor/trace.h"

namespace stride {

struct LiuOptions {
  /// Spacing (m) of the point cloud along the boundaries of the inflated obstacles. The paper (Sec. III-C-1):
  /// "we discretize the randomly generated maps with a resolution of 0.25m".
  double cloud_resolution = 0.25;
  /// Also put the points of a global grid of this resolution inside the inflated obstacles into the cloud (the
  /// paper discretizes the maps, i.e. the occupied cells count, not only the outlines). With boundary samples
  /// only, thin polytope corners slip between two samples and reach far into obstacles; the interior grid bounds
  /// every such leak to a sliver without an inscribed disc of radius resolution/sqrt(2) (docs/corridor.md).
  bool cloud_interior = true;
  /// DecompUtil's local_bbox (set_local_bbox): the box around each segment extends this far (m) beyond each end
  /// along the segment (x) and to each side of it (y). The paper: "a bounding box set at (5m x 5m) to limit
  /// collision checking as in [22]"; we read (5, 5) as DecompUtil's parameter, i.e. a box of (L + 10) x 10 m.
  Vec2 local_bbox{5.0, 5.0};
  /// Intersect every polytope with the workspace box the robot's centre must stay in (DecompUtil's global bbox).
  bool clip_to_workspace = true;
  /// Half-planes are moved this far (m) towards the segment so that the cloud point defining one is exactly
  /// outside the stored (rounded) polytope, as in our IRIS.
  double plane_shift = 1e-9;
  /// Consecutive polytopes count as overlapping when the largest disc in their intersection has a radius above
  /// this (m). Liu et al. need only a non-empty intersection; 0 keeps that. Not overlapping is a failure.
  double min_overlap_radius = 0.0;
};

/// The point cloud the method sees: boundary samples of the inflated obstacles (every vertex, and each edge split
/// into equal pieces of at most `cloud_resolution`), plus the interior grid points if `cloud_interior`.
std::vector<Vec2> liuPointCloud(const ObstacleSet& obstacles, const LiuOptions& options = {});

/// The corridor of Liu et al. along `seed_path` (y0, p_1, ..., goal; at least two points) against a given cloud.
/// Result as polyFsGen's: polytopes H_0..H_{K-1} (one per segment), waypoints[i] = Chebyshev centre of
/// H_i ∩ H_{i+1}, last = goal; iris_calls counts the segment decompositions. Trace events: seedPath, per segment
/// seedChosen (segment midpoint), irisIteration (0, the final ellipse and polytope), polytopeGenerated,
/// chebyshevCenter, chainAppended; finished.
CorridorResult liuCorridor(const std::vector<Vec2>& cloud, const Box2& workspace, const std::vector<Vec2>& seed_path,
                           const LiuOptions& options = {}, CorridorObserver* observer = nullptr);

/// Same, sampling the cloud from `obstacles` first (liuPointCloud) and using obstacles.bounds as workspace.
CorridorResult liuCorridor(const ObstacleSet& obstacles, const std::vector<Vec2>& seed_path,
                           const LiuOptions& options = {}, CorridorObserver* observer = nullptr);

/// How far polytope h reaches into the convex polygon: max over y in h ∩ poly of the distance from y to the
/// polygon's boundary (0 if they do not overlap). A small LP; double precision.
double penetrationDepth(const HPolytope& h, const ConvexPolygon& poly);

}  // namespace stride
