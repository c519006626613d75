#pragma once
// Algorithm 1 of the paper (PolyFsGen) with its functions Intersecting_Polytopes, Poly_Line_Intersect and
// Chebyshev_Center: a chain of IRIS polytopes along a seed path, bridged where consecutive polytopes do not
// intersect (paper Fig. 3).
#include <string>
#include <vector>

#include "planner/corridor/corridor.h"
#include "planner/corridor/iris.h"

namespace stride {

struct CorridorOptions {
  IrisOptions iris;
  /// Two polytopes count as intersecting for Intersecting_Polytopes when the largest disc in their intersection
  /// has at least this radius (m). The paper uses "non-empty" (radius > 0); a small positive value keeps every
  /// waypoint inside a real overlap the LIP can pass through.
  double min_overlap_radius = 0.05;
  /// Beyond the paper: where Intersecting_Polytopes can only give a thinner overlap (a narrow passage between two
  /// regions, the last bridge), one more IRIS region seeded at that overlap's Chebyshev centre goes between the two
  /// when it overlaps both more widely. What stays thin is reported (CorridorResult::thin_overlaps).
  bool widen_thin_overlaps = true;
  /// Bound on the corridor's length; hitting it is a reported failure.
  int max_polytopes = 1000;
  /// Bound on the bridging polytopes of one Intersecting_Polytopes call.
  int max_bridge_polytopes = 200;
  /// IRIS takes the obstacles from the index (planner/corridor/obstacle_index.h) when there are at least this many,
  /// else it scans them all; the polytopes are the same either way. Measured (docs/RESULTS.md): the index costs
  /// 1.05x the scan's time at 60 obstacles and saves 20% at 240 and 48% at 960 (with the Boost R-tree nearest
  /// query the box tree replaced, which halves the corridor time at 960 again).
  int index_min_obstacles = 100;
};

struct CorridorResult {
  bool ok = false;
  std::string reason;  ///< why construction failed
  Corridor corridor;
  int iris_calls = 0;
  /// i for each overlap H_i ∩ H_{i+1} (Corridor::overlap_radius[i]) thinner than min_overlap_radius: where the
  /// corridor could not meet its own minimum (e.g. a passage narrower than that).
  std::vector<int> thin_overlaps;
};

/// PolyFsGen: `seed_path` is y0, p_1, ..., p_K, w_g (at least two points, each in the free space). Every
/// returned polytope is obstacle-free, consecutive ones intersect, waypoints satisfy (6), y0 is in H_0 and the goal
/// in H_{M-1}.
CorridorResult polyFsGen(const ObstacleSet& obstacles, const std::vector<Vec2>& seed_path,
                         const CorridorOptions& options = {}, CorridorObserver* observer = nullptr);

}  // namespace stride
