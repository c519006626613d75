#pragma once
// Seed path + corridor for one scene, timed separately: what `stride corridor`, `stride bench corridor` and the
// planning runs share.
#include <string>

#include "planner/corridor/corridor_io.h"
#include "planner/corridor/liu_corridor.h"
#include "planner/corridor/poly_fs_gen.h"
#include "planner/corridor/seed_path.h"

namespace stride {

/// Which corridor to build on the seed path: Algorithm 1 (IRIS, ours) or Liu et al. 2017 (the comparison, Fig. 4).
enum class CorridorMethod { Iris, Liu };

struct CorridorPipelineOptions {
  SeedPathOptions seed_path;
  CorridorMethod method = CorridorMethod::Iris;
  CorridorOptions corridor;  ///< Iris
  LiuOptions liu;            ///< Liu
  InflateOptions inflate;
  /// m added to Scene::robot_radius wherever the planner inflates obstacles: the static ones for the seed path and
  /// the corridor (Sec. III-A), and, through SequentialMpcOptions::pipeline, the moving ellipses of (10)-(11). The
  /// planner's one buffer beyond the robot's disc; every outcome is still checked with the true radius. 0 (the
  /// paper) by default; the Digit run's `--safety-margin` (docs/control.md).
  double safety_margin = 0;
};

struct CorridorPipelineResult {
  bool ok = false;
  std::string reason;           ///< no path / no corridor, and why
  SeedPathResult seed_path;
  CorridorResult corridor;
  CorridorTiming timing;        ///< ms
  ObstacleSet obstacles;        ///< the obstacles the corridor avoids, inflated by robot_radius + safety_margin
};

/// The seed path (reporting its search to `progress`, planSeedPath), then the corridor (its steps to `observer`).
CorridorPipelineResult buildCorridorForScene(const Scene& scene, const CorridorPipelineOptions& options,
                                             CorridorObserver* observer = nullptr, ProgressSink* progress = nullptr);

}  // namespace stride
