#pragma once
// Option parsing and steps shared by several subcommands.
#include <cstdio>
#include <optional>
#include <string>

#include "planner/core/input_error.h"
#include "planner/corridor/pipeline.h"
#include "planner/mpc/mpc_solver.h"
#include "render/view.h"

namespace stride::app {

inline CameraPreset parseCameraOption(const std::string& s) {
  try {
    return cameraFromString(s);
  } catch (const std::invalid_argument& e) {
    throw InputError("", "--camera", e.what());
  }
}

inline SolverKind parseSolverOption(const std::string& s) {
  try {
    return solverKindFromString(s);
  } catch (const std::invalid_argument& e) {
    throw InputError("", "--solver", e.what());
  }
}

/// Seed path and corridor for the scene read from `scene_path`; on failure prints the reason and returns nullopt
/// (the caller exits with code 3).
inline std::optional<CorridorPipelineResult> corridorOrReport(const Scene& scene, const std::string& scene_path,
                                                              unsigned seed,
                                                              CorridorMethod method = CorridorMethod::Iris) {
  CorridorPipelineOptions opt;
  opt.seed_path.seed = seed;
  opt.method = method;
  auto res = buildCorridorForScene(scene, opt);
  if (!res.ok) {
    std::fprintf(stderr, "%s: %s\n", scene_path.c_str(), res.reason.c_str());
    return std::nullopt;
  }
  return res;
}

}  // namespace stride::app
