#pragma once
// One map of `stride bench corridor` (its item, bench/items.h): the seed path, Algorithm 1 and, for the comparison
// of the paper's Fig. 4, the corridor of Liu et al. 2017 on the same seed path, timed, with the exact union areas
// and validity checks (CGAL). The CLI bench measures each map with it and assembles its tables from the rows; the
// Python module measures a map with it (stride.bench_corridor_map).
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "planner/corridor/pipeline.h"

namespace stride::bench {

/// A map's row (the item's JSON: these names; the bench's --csv prints them). Times in ms, lengths in m.
struct CorridorRow {
  std::string name;
  int obstacles = 0;
  bool ok = false;
  std::string reason;
  double seed_ms = 0, corridor_ms = 0;
  int seed_iterations = 0;  ///< RRT* iterations or Theta* cell expansions (SeedPathResult::iterations)
  double seed_length = 0;   ///< the seed path's length after shortcutting (m)
  int polytopes = 0, iris_calls = 0;
  double union_area = 0, min_overlap = 0;
  int thin_overlaps = 0;  ///< overlaps below CorridorOptions::min_overlap_radius (CorridorResult::thin_overlaps)
  bool exact_ok = false;
  std::string exact_problem;
  // Liu et al. 2017 on the same seed path (--methods ...,liu)
  bool seed_found = false, liu_run = false, liu_ok = false;
  std::string liu_reason;
  double liu_ms = 0, liu_cloud_ms = 0, liu_union_area = 0, liu_min_overlap = 0;
  int liu_polytopes = 0, liu_cloud_points = 0;
  int liu_leak_pairs = 0;         ///< (polytope, true inflated obstacle) pairs with exact overlap area > 0
  double liu_leak_depth = 0;      ///< max penetration depth (m) over those pairs
  double liu_leak_area = 0;       ///< max overlap area (m^2) over those pairs
  std::vector<double> liu_pair_depths;  ///< penetration depth (m) of every leaking pair
};

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(CorridorRow, name, obstacles, ok, reason, seed_ms, corridor_ms, seed_iterations,
                                   seed_length, polytopes, iris_calls, union_area, min_overlap, thin_overlaps,
                                   exact_ok, exact_problem, seed_found, liu_run, liu_ok, liu_reason, liu_ms,
                                   liu_cloud_ms, liu_union_area, liu_min_overlap, liu_polytopes, liu_cloud_points,
                                   liu_leak_pairs, liu_leak_depth, liu_leak_area, liu_pair_depths)

/// The row of the map file `path`: the seed path and (`iris`) Algorithm 1 with `options`, the corridor timed as the
/// median of `repeat` runs (at least 1) on the same seed path; with `liu` also Liu et al.'s corridor on that seed
/// path (its decomposition timed the same way); with `exact` the union areas, Algorithm 1's exact validity and Liu's
/// leaks into the true inflated obstacles. Throws InputError for a bad map file.
CorridorRow measureCorridor(const std::string& path, const CorridorPipelineOptions& options, int repeat, bool exact,
                            bool iris, const LiuOptions* liu);

}  // namespace stride::bench
