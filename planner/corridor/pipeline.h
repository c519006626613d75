#pragma once
// Seed path + corridor for one scene, timed separately: what `stride corridor`, `stride bench corridor` and the
// planning runs share.
#include <string>

#include "planner/corridor/corridor_io.h"
#include "planner/corridor/poly_fs_gen.h"
#include "planner/corridor/seed_path.h"

namespace stride {

struct CorridorPipelineOptions {
  SeedPathOptions seed_path;
  CorridorOptions corridor;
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
