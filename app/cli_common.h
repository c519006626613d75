#pragma once
// Option parsing and steps shared by several subcommands.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/shared_options.h"
#include "planner/core/input_error.h"
#include "planner/corridor/pipeline.h"
#include "planner/mpc/lip_pushes.h"
#include "planner/mpc/mpc_solver.h"
#include "planner/mpc/plan_io.h"
#include "render/gl_backend.h"
#include "render/view.h"

namespace stride::app {

/// Chooses the process's OpenGL backend for `--gl` (before any offscreen context) and says which on stderr unless
/// quiet; throws render::GlUnavailable (exit 1) when `egl` was asked for and cannot be used.
inline render::GlChoice chooseGlOption(const std::string& gl, bool quiet) {
  const render::GlChoice c = render::selectGl(render::glRequestFromString(gl));
  if (!quiet) std::fprintf(stderr, "render: %s\n", c.description.c_str());
  return c;
}

inline render::CameraPreset parseCameraOption(const std::string& s) {
  try {
    return render::cameraFromString(s);
  } catch (const std::invalid_argument& e) {
    throw InputError("", "--camera", e.what());
  }
}

/// `--push DV` (m/s, in [0, 5]): the LIP kicks of lip_pushes.h with `seed`, nullopt for 0; throws InputError.
inline std::optional<LipPushOptions> parsePushOption(double dv, unsigned seed) {
  if (!(dv >= 0 && dv <= 5)) throw InputError("", "--push", "must be in [0, 5] m/s");
  if (dv == 0) return std::nullopt;
  LipPushOptions o;
  o.max_speed_change = dv;
  o.seed = seed;
  return o;
}

/// The .json files of the folder `dir` (given with `option`), sorted by name; throws InputError when it is not a
/// folder or holds none.
inline std::vector<std::string> jsonFilesIn(const std::string& dir, const std::string& option) {
  if (!std::filesystem::is_directory(dir)) throw InputError(dir, option, "not a folder");
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(dir, option, "no .json files in the folder");
  return files;
}

inline SolverKind parseSolverOption(const std::string& s) {
  try {
    return solverKindFromString(s);
  } catch (const std::invalid_argument& e) {
    throw InputError("", "--solver", e.what());
  }
}

/// The plan file `path` (--plan), which must have been made for `scene` (same name).
inline PlanFile loadPlanFor(const Scene& scene, const std::string& path) {
  PlanFile plan = loadPlan(path);
  if (plan.scene != scene.name)
    throw InputError(path, "scene", "the plan was made for scene '" + plan.scene + "', not '" + scene.name + "'");
  return plan;
}

/// `--seed-path rrtstar|thetastar`; throws InputError otherwise.
inline SeedPathMethod parseSeedPathOption(const std::string& s) {
  try {
    return seedPathMethodFromString(s);
  } catch (const std::invalid_argument& e) {
    throw InputError("", "--seed-path", e.what());
  }
}

/// The options of Algorithm 1 that the commands plan with: RRT* seed `seed`, seed path search `seed_path`
/// (--seed-path), corridor method `method`.
inline CorridorPipelineOptions corridorPipelineOptions(unsigned seed, const std::string& seed_path,
                                                       CorridorMethod method = CorridorMethod::Iris) {
  CorridorPipelineOptions opt;
  opt.seed_path.seed = seed;
  opt.seed_path.method = parseSeedPathOption(seed_path);
  opt.method = method;
  return opt;
}

/// Seed path and corridor for the scene read from `scene_path`; on failure prints the reason and returns nullopt
/// (the caller exits with code 3).
inline std::optional<CorridorPipelineResult> corridorOrReport(const Scene& scene, const std::string& scene_path,
                                                              const CorridorPipelineOptions& options) {
  auto res = buildCorridorForScene(scene, options);
  if (!res.ok) {
    std::fprintf(stderr, "%s: %s\n", scene_path.c_str(), res.reason.c_str());
    return std::nullopt;
  }
  return res;
}

}  // namespace stride::app
