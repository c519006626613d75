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
};

struct CorridorPipelineResult {
  bool ok = false;
  std::string reason;           ///< no path / no corridor, and why
  SeedPathResult seed_path;
  CorridorResult corridor;
  CorridorTiming timing;        ///< ms
  ObstacleSet obstacles;        ///< the inflated obstacles the corridor avoids
};

CorridorPipelineResult buildCorridorForScene(const Scene& scene, const CorridorPipelineOptions& options,
                                             CorridorObserver* observer = nullptr);

}  // namespace stride
