// stride bench push SCENE.json [--trials 30] [--seed N] [--jobs 2] [--png paths.png] [-o results.json] [--replan]
//                              [--fixed-step-timing] [--keep-moving] [--discrete-moving-barriers] [--no-path-safety]
// Push recovery as in the paper's Fig. 7(c): Digit walks the scene's corridor (without its moving obstacles, as in
// the paper) while forces with x, y, z components uniform in [-50, 50] N push the torso for 100 ms at random
// instants at most 2 s apart; a trial succeeds if Digit reaches the goal without a fall or a collision.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli_common.h"
#include "app/commands.h"
#include "app/parallel_for.h"
#include "app/run_charts.h"
#include "app/safety_options.h"
#include "loop/corridor_run.h"
#include "loop/push_schedule.h"
#include "planner/core/atomic_file.h"
#include "planner/core/progress.h"
#include "planner/mpc/plan_io.h"
#include "planner/scene/scene_io.h"

namespace stride::app {

Runner addBenchPush(CLI::App& cmd) {
  struct Args {
    std::string scene, png, out, model;
    int trials = 30, jobs = 2;
    unsigned seed = 1;
    std::string seed_path = "rrtstar";
    double max_force = 50, duration = 0.1, max_gap = 2.0, safety_margin = loop::CorridorRunOptions{}.safety_margin;
    bool keep_moving = false, replan = false, quiet = false, fixed_step_timing = false;
    SafetyArgs safety;
  };
  auto args = std::make_shared<Args>();
  cmd.add_option("scene", args->scene, "scene file (sc-scene/1)")->required();
  cmd.add_option("--trials", args->trials, "number of trials")->check(CLI::Range(1, 10000));
  addSeedOption(cmd, args->seed, "the pushes");
  addSeedPathOption(cmd, args->seed_path);
  addJobsOption(cmd, args->jobs, "trials run in parallel (the results do not depend on it)");
  cmd.add_option("--png", args->png, "all COM paths over the map (PNG)")->check(writableOutput());
  cmd.add_option("-o,--out", args->out, "results JSON (sc-push-results/1)")->check(writableOutput());
  addDigitModelOption(cmd, args->model);
  cmd.add_option("--max-force", args->max_force, "N, each force component is uniform in [-F, F]");
  cmd.add_option("--safety-margin", args->safety_margin, "m added to the robot radius for planning");
  addReplanFlag(cmd, args->replan, "the COM leaves the current polytope");
  cmd.add_flag("--fixed-step-timing", args->fixed_step_timing, "every step lasts T, as in the paper");
  cmd.add_flag("--keep-moving", args->keep_moving, "keep the scene's moving obstacles (the paper removes them)");
  addSafetyOptions(cmd, args->safety);
  addQuietFlag(cmd, args->quiet);
  return [args]() {
    Scene scene = loadScene(args->scene);
    if (!args->keep_moving) scene.moving_obstacles.clear();
    parseSafetyMarginOption(args->safety_margin);
    auto cres =
        corridorOrReport(loop::planningScene(scene, args->safety_margin), args->scene, 1, args->seed_path);
    if (!cres) return static_cast<int>(kNoResult);
    const Corridor& corridor = cres->corridor.corridor;
    const control::DigitModel model = control::loadDigitModel(args->model.empty() ? control::defaultDigitModelPath() : args->model);
    loop::CorridorRunOptions base;
    base.mpc = loop::digitCorridorMpcOptions();
    applySafetyOptions(args->safety, base.mpc);
    base.safety_margin = args->safety_margin;
    base.mpc.replan.enabled = args->replan;
    base.step_timing.enabled = !args->fixed_step_timing;
    base.mpc.replan.pipeline = corridorPipelineOptions(1, args->seed_path);

    // The push schedules, drawn up front so that the results do not depend on --jobs.
    loop::PushScheduleOptions po;
    po.max_force = args->max_force, po.duration = args->duration, po.max_gap = args->max_gap;
    po.first_after = base.sim.stand_time + 1.0;
    const std::vector<std::vector<loop::Push>> schedules = loop::pushSchedules(args->seed, args->trials, po);

    std::vector<loop::CorridorRunResult> results(args->trials);
    Progress progress("bench push: trials", args->trials, args->quiet);
    parallelFor(args->trials, args->jobs, [&](size_t k) {
      loop::CorridorRunOptions o = base;
      o.pushes = schedules[k];
      results[k] = loop::runCorridor(model, scene, corridor, o);
      progress.advance();
    });
    progress.finish();

    int reached = 0, entered = 0;
    double deepest = 0;
    nlohmann::ordered_json trials = nlohmann::ordered_json::array();
    std::vector<std::vector<Vec2>> paths;
    for (int k = 0; k < args->trials; ++k) {
      const auto& r = results[k];
      reached += r.outcome == loop::RunOutcome::Reached;
      const double depth = r.clearance.smallest();
      if (depth < 0) ++entered, deepest = std::min(deepest, depth);
      int pushes_applied = 0;
      for (const auto& p : schedules[k]) pushes_applied += p.t < r.time;
      nlohmann::ordered_json t = {{"trial", k}, {"outcome", loop::toString(r.outcome)}, {"reason", r.reason},
                                  {"time", r.time}, {"steps", r.steps}, {"pushes", pushes_applied},
                                  {"max_tracking_error", r.metrics.max_error}};
      clearanceToJson(r.clearance, t);
      t.update({{"safest_steps", r.safest_steps}, {"capture_steps", r.capture_steps},
                {"shortened_steps", r.shortened_steps}, {"replans", r.replans.size()}});
      trials.push_back(t);
      std::vector<Vec2> p;
      for (size_t i = 0; i < r.trace.com.size(); i += 20) p.push_back(Vec2(r.trace.com[i].x(), r.trace.com[i].y()));
      paths.push_back(std::move(p));
    }
    nlohmann::ordered_json out = {{"format", "sc-push-results/1"}, {"scene", args->scene}, {"seed", args->seed},
                          {"max_force", args->max_force}, {"push_duration", args->duration},
                          {"max_gap", args->max_gap}, {"moving_obstacles", args->keep_moving}, {"replan", args->replan},
                          {"step_timing", !args->fixed_step_timing},
                          {"moving_barriers", toString(base.mpc.mpc.moving_barriers)},
                          {"path_safety", base.mpc.mpc.path_safety}, {"dcm_safety", base.mpc.mpc.dcm_safety},
                          {"trials", args->trials}, {"reached", reached},
                          {"entered", entered}, {"deepest_entry", -deepest}, {"runs", trials}};
    if (!args->out.empty()) writeFileAtomic(args->out, out.dump(2) + "\n");
    if (!args->png.empty()) writeComPathsPng(args->png, scene, &corridor, paths);
    if (!args->quiet)
      std::printf("push recovery on %s: %d of %d trials reached the goal; %d entered an obstacle (COM disc at every "
                  "physics step, bounded between them), deepest %.1f mm\n",
                  scene.name.c_str(), reached, args->trials, entered, -1000 * deepest);
    return static_cast<int>(kOk);
  };
}

}  // namespace stride::app
