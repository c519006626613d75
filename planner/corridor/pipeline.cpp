#include "planner/corridor/pipeline.h"

#include <chrono>

namespace stride {

CorridorPipelineResult buildCorridorForScene(const Scene& scene, const CorridorPipelineOptions& options,
                                             CorridorObserver* observer, ProgressSink* progress) {
  using clock = std::chrono::steady_clock;
  CorridorPipelineResult res;
  auto t0 = clock::now();
  res.seed_path = planSeedPath(scene, options.seed_path, options.safety_margin, progress);
  auto t1 = clock::now();
  res.timing.seed_path_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  res.obstacles = inflateObstacles(scene, options.safety_margin, options.inflate);
  if (!res.seed_path.found) {
    res.reason = "no seed path: " + res.seed_path.reason;
    return res;
  }
  auto t2 = clock::now();
  res.corridor = options.method == CorridorMethod::Liu
                     ? liuCorridor(res.obstacles, res.seed_path.path, options.liu, observer)
                     : polyFsGen(res.obstacles, res.seed_path.path, options.corridor, observer);
  res.timing.corridor_ms = std::chrono::duration<double, std::milli>(clock::now() - t2).count();
  if (!res.corridor.ok) {
    res.reason = "no corridor: " + res.corridor.reason;
    return res;
  }
  res.ok = true;
  return res;
}

}  // namespace stride
