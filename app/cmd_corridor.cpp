// stride corridor SCENE.json [-o corridor.json] [--seed N] [--trace trace.json]
#include <cstdio>

#include "app/commands.h"
#include "planner/core/atomic_file.h"
#include "planner/corridor/pipeline.h"
#include "planner/corridor/trace.h"
#include "planner/scene/scene_io.h"

namespace stride::app {

Runner addCorridor(CLI::App& cmd) {
  struct Args {
    std::string scene, out, trace;
    unsigned seed = 1;
    int iterations = SeedPathOptions{}.iterations;
    double min_overlap = CorridorOptions{}.min_overlap_radius;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  cmd.add_option("scene", args->scene, "scene file (sc-scene/1)")->required();
  cmd.add_option("-o,--output", args->out, "write the corridor (sc-corridor/1) here");
  cmd.add_option("--seed", args->seed, "RRT* random seed");
  cmd.add_option("--trace", args->trace, "write the construction trace (sc-trace/1) here");
  cmd.add_option("--rrt-iterations", args->iterations, "RRT* iterations");
  cmd.add_option("--min-overlap", args->min_overlap, "minimum Chebyshev radius (m) of consecutive overlaps");
  cmd.add_flag("-q,--quiet", args->quiet, "no summary line");
  return [args]() {
    Scene scene = loadScene(args->scene);
    CorridorPipelineOptions opt;
    opt.seed_path.seed = args->seed;
    opt.seed_path.iterations = args->iterations;
    opt.corridor.min_overlap_radius = args->min_overlap;
    TraceRecorder trace;
    auto res = buildCorridorForScene(scene, opt, args->trace.empty() ? nullptr : &trace);
    if (!args->trace.empty()) writeFileAtomic(args->trace, trace.document(scene.name).dump(1) + "\n");
    if (!res.ok) {
      std::fprintf(stderr, "%s: %s\n", args->scene.c_str(), res.reason.c_str());
      return static_cast<int>(kNoResult);
    }
    const Corridor& c = res.corridor.corridor;
    if (!args->out.empty()) writeFileAtomic(args->out, corridorToJson(c, scene.name, res.timing).dump(1) + "\n");
    if (!args->quiet) {
      double min_r = 1e9;
      for (double r : c.overlap_radius) min_r = std::min(min_r, r);
      std::printf("%s: corridor of %d polytopes (%d IRIS calls), seed path %zu points %.2f m, min overlap radius "
                  "%.3f m; seed path %.2f ms, corridor %.3f ms\n",
                  scene.name.c_str(), c.size(), res.corridor.iris_calls, res.seed_path.path.size(),
                  res.seed_path.length(), c.overlap_radius.empty() ? 0.0 : min_r, res.timing.seed_path_ms,
                  res.timing.corridor_ms);
    }
    return static_cast<int>(kOk);
  };
}

}  // namespace stride::app
