#pragma once
// `stride run SCENE --robot digit`: Digit through the scene on the safe corridor (loop/corridor_run.h),
// with the report JSON (sc-run-report/1), the Fig. 7-style PNG charts and CSV beside them, and the video through
// the one render path.
#include <string>

#include "app/safety_options.h"
#include "planner/corridor/corridor.h"
#include "planner/corridor/pipeline.h"
#include "planner/scene/scene.h"
#include "render/view.h"

namespace stride::app {

struct DigitRunArgs {
  std::string scene_path, video, report, plots, model;
  int width = 1280, height = 720, fps = 30;
  int jobs = 1;  ///< render threads of the video (--jobs; render/run_video.h)
  render::ViewOptions view;
  double qp_rate = 400, mpc_rate = 15;
  /// Online re-planning when the COM leaves H_i (--replan; ReplanOptions::enabled).
  bool replan = false;
  /// The options the corridor was built with, its safety margin (--safety-margin) included.
  CorridorPipelineOptions pipeline;
  /// Every step lasts T, as in the paper (--fixed-step-timing): loop::CorridorRunOptions::step_timing off.
  bool fixed_step_timing = false;
  SafetyArgs safety;  ///< --discrete-moving-barriers, --no-path-safety
  bool quiet = false;
};

/// Returns the process exit code: 0 reached, 3 any other outcome.
int runDigitScene(const Scene& scene, const Corridor& corridor, const DigitRunArgs& args);

}  // namespace stride::app
