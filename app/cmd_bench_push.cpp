// stride bench push SCENE.json [--trials 30] [--seed N] [--jobs 2] [--png paths.png] [-o results.json] [--replan]
//                              [--fixed-step-timing] [--keep-moving] [--discrete-moving-barriers] [--no-path-safety]
// Push recovery as in the paper's Fig. 7(c): Digit walks the scene's corridor (without its moving obstacles, as in
// the paper) while forces with x, y, z components uniform in [-50, 50] N push the torso for 100 ms at random
// instants at most 2 s apart; a trial succeeds if Digit reaches the goal without a fall or a collision.
#include <algorithm>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>

#include "bench/items.h"
#include "app/bench_merge.h"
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

namespace {

/// A trial's result as stored (bench::BenchItems) and reported: its row of the results JSON, the smallest clearance of the
/// COM disc (m, < 0: entered; null without obstacles) and its COM path at 20 Hz (for the PNG).
nlohmann::json trialJson(int k, const loop::CorridorRunResult& r, const std::vector<loop::Push>& schedule) {
  int pushes_applied = 0;
  for (const auto& p : schedule) pushes_applied += p.t < r.time;
  nlohmann::ordered_json t = {{"trial", k}, {"outcome", loop::toString(r.outcome)}, {"reason", r.reason},
                              {"time", r.time}, {"steps", r.steps}, {"pushes", pushes_applied},
                              {"max_tracking_error", r.metrics.max_error}};
  clearanceToJson(r.clearance, t);
  t.update({{"safest_steps", r.safest_steps}, {"capture_steps", r.capture_steps},
            {"shortened_steps", r.shortened_steps}, {"replans", r.replans.size()}});
  nlohmann::json path = nlohmann::json::array();
  for (size_t i = 0; i < r.trace.com.size(); i += 20) path.push_back({r.trace.com[i].x(), r.trace.com[i].y()});
  return {{"trial", t}, {"smallest_clearance", r.clearance.smallest()}, {"path", path}};
}

/// The pipeline options of the key (the corridor the trials walk: RRT* seed 1, as every Digit command).
CorridorPipelineOptions keyPipeline(const nlohmann::json& key) {
  CorridorPipelineOptions pipeline = corridorPipelineOptions(1, key["seed_path"].get<std::string>());
  pipeline.safety_margin = key["safety_margin"].get<double>();
  return pipeline;
}

/// The bench's report from its items: `scene` as the trials walked it, `corridor` drawn in the PNG.
int reportPush(const bench::BenchItemSet& set, const BenchOutputs& outputs, const Scene& scene, const Corridor* corridor) {
  const nlohmann::json& key = set.key;
  SequentialMpcOptions mpc = loop::digitCorridorMpcOptions();
  applySafetyOptions(safetyArgsFromKey(key["safety"]), mpc);
  int reached = 0, entered = 0, covered = 0;
  double deepest = 0;
  nlohmann::ordered_json trials = nlohmann::ordered_json::array();
  std::vector<std::vector<Vec2>> paths;
  for (const auto& done : set.results) {
    if (!done) continue;  // another shard's, not done yet
    const nlohmann::json& item = *done;
    ++covered;
    reached += item["trial"]["outcome"] == "reached";
    const nlohmann::json& smallest = item["smallest_clearance"];  // null: no obstacle (+inf)
    const double depth = smallest.is_number() ? smallest.get<double>() : std::numeric_limits<double>::infinity();
    if (depth < 0) ++entered, deepest = std::min(deepest, depth);
    trials.push_back(nlohmann::ordered_json(item["trial"]));
    std::vector<Vec2> p;
    for (const auto& q : item["path"]) p.push_back(Vec2(q[0].get<double>(), q[1].get<double>()));
    paths.push_back(std::move(p));
  }
  const int total = static_cast<int>(set.results.size());
  nlohmann::ordered_json out = {{"format", "sc-push-results/1"}, {"scene", scene.name}, {"seed", key["seed"]},
                                {"max_force", key["max_force"]}, {"push_duration", key["push_duration"]},
                                {"max_gap", key["max_gap"]}, {"moving_obstacles", key["keep_moving"]},
                                {"replan", key["replan"]}, {"step_timing", key["step_timing"]},
                                {"moving_barriers", toString(mpc.mpc.moving_barriers)},
                                {"path_safety", mpc.mpc.path_safety}, {"dcm_safety", mpc.mpc.dcm_safety},
                                {"trials", covered}, {"complete", covered == total}, {"reached", reached},
                                {"entered", entered}, {"deepest_entry", std::max(0.0, -deepest)}, {"runs", trials}};
  if (!outputs.json.empty()) writeFileAtomic(outputs.json, out.dump(2) + "\n");
  if (!outputs.png.empty()) writeComPathsPng(outputs.png, scene, corridor, paths);
  if (!outputs.quiet)
    std::printf("push recovery on %s: %d of %d trials reached the goal; %d entered an obstacle (COM disc at every "
                "physics step, bounded between them), deepest %.1f mm%s\n",
                scene.name.c_str(), reached, covered, entered, 1000 * std::max(0.0, -deepest),
                covered == total ? "" : (" (" + std::to_string(total - covered) +
                                         " trials of other shards not done yet)").c_str());
  return static_cast<int>(kOk);
}

}  // namespace

int assembleBenchPush(const bench::BenchItemSet& set, const BenchOutputs& outputs) {
  Scene scene = parseScene(set.key["scene"].get<std::string>(), "scene");
  if (!set.key["keep_moving"].get<bool>()) scene.moving_obstacles.clear();
  if (outputs.png.empty()) return reportPush(set, outputs, scene, nullptr);
  const auto cres = buildCorridorForScene(scene, keyPipeline(set.key));  // only the PNG draws it
  return reportPush(set, outputs, scene, cres.ok ? &cres.corridor.corridor : nullptr);
}

Runner addBenchPush(CLI::App& cmd) {
  struct Args {
    std::string scene, png, out, model, items, shard;
    int trials = 30, jobs = 2;
    unsigned seed = 1;
    std::string seed_path;  // addSeedPathOption sets the default
    double max_force = 50, duration = 0.1, max_gap = 2.0, safety_margin = CorridorPipelineOptions{}.safety_margin;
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
  addSafetyMarginOption(cmd, args->safety_margin, "");
  addReplanFlag(cmd, args->replan, "the COM leaves the current polytope");
  cmd.add_flag("--fixed-step-timing", args->fixed_step_timing, "every step lasts T, as in the paper");
  cmd.add_flag("--keep-moving", args->keep_moving, "keep the scene's moving obstacles (the paper removes them)");
  addSafetyOptions(cmd, args->safety);
  addQuietFlag(cmd, args->quiet);
  addShardOption(cmd, args->shard);
  addItemsOption(cmd, args->items, "trial");
  return [args]() {
    Scene scene = loadScene(args->scene);
    // What the stored trials depend on (the scene by what it holds, not where it is); the
    // folder is checked before any work.
    const nlohmann::json key = {{"bench", "push"}, {"items", args->trials}, {"scene", readFile(args->scene)},
                                {"seed", args->seed}, {"max_force", args->max_force},
                                {"push_duration", args->duration}, {"max_gap", args->max_gap},
                                {"keep_moving", args->keep_moving}, {"replan", args->replan},
                                {"step_timing", !args->fixed_step_timing}, {"safety_margin", args->safety_margin},
                                {"safety", safetyKey(args->safety)}, {"model", args->model},
                                {"seed_path", args->seed_path}};
    const bench::BenchItems items(args->items, key);
    if (!args->keep_moving) scene.moving_obstacles.clear();
    const CorridorPipelineOptions pipeline = keyPipeline(key);
    auto cres = corridorOrReport(scene, args->scene, pipeline);
    if (!cres) return static_cast<int>(kNoResult);
    const Corridor& corridor = cres->corridor.corridor;
    const control::DigitModel model =
        control::loadDigitModel(args->model.empty() ? control::defaultDigitModelPath() : args->model);
    loop::CorridorRunOptions base;
    base.mpc = loop::digitCorridorMpcOptions();
    applySafetyOptions(args->safety, base.mpc);
    base.mpc.replan.enabled = args->replan;
    base.step_timing.enabled = !args->fixed_step_timing;
    base.mpc.pipeline = pipeline;

    // The push schedules, drawn up front so that the results do not depend on --jobs.
    loop::PushScheduleOptions po;
    po.max_force = args->max_force, po.duration = args->duration, po.max_gap = args->max_gap;
    po.first_after = base.sim.stand_time + 1.0;
    const std::vector<std::vector<loop::Push>> schedules = loop::pushSchedules(args->seed, args->trials, po);

    std::vector<std::optional<nlohmann::json>> done(args->trials);
    for (int k = 0; k < args->trials; ++k) done[k] = items.load(k);
    const std::vector<size_t> todo = bench::pendingItems(done, args->shard);
    Progress progress("bench push: trials", todo.size(), args->quiet);
    parallelFor(todo.size(), args->jobs, [&](size_t j) {
      const size_t k = todo[j];
      loop::CorridorRunOptions o = base;
      o.pushes = schedules[k];
      nlohmann::json item = trialJson(static_cast<int>(k), loop::runCorridor(model, scene, corridor, o), schedules[k]);
      items.store(k, item);
      done[k] = std::move(item);
      progress.advance();
    });
    progress.finish();

    bench::reportItemsTaken("bench push", "trials", todo.size(), done, args->items, args->quiet);
    bench::BenchItemSet set{key, std::move(done), {args->items}};
    return reportPush(set, BenchOutputs{args->out, args->png, "", args->quiet}, scene, &corridor);
  };
}

}  // namespace stride::app
