// stride bench digit (--maps DIR | SCENE.json...) [--jobs 2] [--shard K/N] [--moving K] [--pushes] [--limit L]
//                    [-o results.json] [--png paths.png] [--seed N] [safety options]
// Digit through many scenes, as `stride run` walks one (loop/corridor_run.h), beside the LIP plan of
// `stride plan` on the same corridor: per scene the outcome and reason, the times (Digit's against its plan's), the
// mean speed, the clearances of the continuous paths (the LIP's closed form, Digit's COM disc at every physics
// step), the tracking error during the start-up and after it, failed solves, stalls and re-plans; in all the share
// reached, the runs entering an obstacle and the deepest entry. A scene that does not load is reported by name.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>

#include "bench/items.h"
#include "app/bench_merge.h"
#include "app/cli_common.h"
#include "app/commands.h"
#include "app/parallel_for.h"
#include "app/run_charts.h"
#include "app/safety_options.h"
#include "loop/corridor_run.h"
#include "loop/push_schedule.h"
#include "loop/run_report.h"
#include "planner/core/atomic_file.h"
#include "planner/core/progress.h"
#include "planner/core/stats.h"
#include "planner/mpc/plan_io.h"
#include "planner/scene/crossing_scenes.h"
#include "planner/scene/scene_io.h"

namespace stride::app {
namespace {

struct BenchArgs {
  std::string maps, out, model, shard, png, items;
  std::vector<std::string> scenes;
  int limit = 0, jobs = 2, moving = 0;
  unsigned seed = 1;
  std::string seed_path;  // addSeedPathOption sets the default
  bool pushes = false, quiet = false;
  SafetyArgs safety;
};

struct SceneResult {
  std::string file, name, error;  // error: the scene did not load
  Scene scene;
  bool corridor = false;
  std::string corridor_reason;
  PlanResult plan;
  loop::CorridorRunResult digit;
  double wall = 0;  // s
  int pushes = 0;   // pushes that began before the run ended
  int discs_added = 0;  // --moving: the discs that found room (crossingDisc)
};

/// FNV-1a of the scene name: the per-scene draws do not depend on the folder's other files or the shard.
unsigned nameHash(const std::string& s) {
  unsigned h = 2166136261u;
  for (unsigned char c : s) h = (h ^ c) * 16777619u;
  return h;
}

double pathLength(const control::DigitTrace& tr) {
  double L = 0;
  for (size_t i = 1; i < tr.com.size(); ++i) L += (tr.com[i] - tr.com[i - 1]).head<2>().norm();
  return L;
}

/// One scene: the corridor (on the Digit planning scene, as `stride run`), the LIP plan, the Digit run.
SceneResult runScene(const control::DigitModel& model, const std::string& file, const BenchArgs& a) {
  SceneResult r;
  r.file = file;
  r.name = std::filesystem::path(file).stem().string();
  try {
    r.scene = loadScene(file);
  } catch (const std::exception& e) {
    r.error = e.what();
    return r;
  }
  r.name = r.scene.name;
  std::seed_seq seq{a.seed, nameHash(r.name)};
  std::mt19937_64 rng(seq);
  if (a.moving > 0) r.discs_added = addCrossingDiscs(r.scene, a.moving, CrossingSceneOptions{}, rng);
  loop::CorridorRunOptions opt;
  opt.mpc = loop::digitCorridorMpcOptions();
  applySafetyOptions(a.safety, opt.mpc);
  opt.mpc.pipeline = corridorPipelineOptions(a.seed, a.seed_path);
  if (a.pushes) {
    loop::PushScheduleOptions po;
    po.first_after = opt.sim.stand_time + 1.0;
    opt.pushes = loop::pushSchedules(rng(), 1, po).front();
    r.scene.moving_obstacles.clear();  // as bench push: the paper's push trials have none
  }
  const auto t0 = std::chrono::steady_clock::now();
  const auto cres = buildCorridorForScene(r.scene, opt.mpc.pipeline);
  r.corridor = cres.ok;
  r.corridor_reason = cres.reason;
  if (cres.ok) {
    SequentialMpcOptions lip;
    applySafetyOptions(a.safety, lip);
    lip.pipeline = opt.mpc.pipeline;
    r.plan = runSequentialMpc(r.scene, cres.corridor.corridor, lip);
    r.digit = loop::runCorridor(model, r.scene, cres.corridor.corridor, opt);
    for (const loop::Push& p : opt.pushes) r.pushes += p.t < r.digit.time;
  }
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

/// Every scene of the bench (the files, then --maps sorted by name, the first --limit); each shard runs its share.
std::vector<std::string> sceneFiles(const BenchArgs& a) {
  std::vector<std::string> files = a.scenes;
  if (!a.maps.empty()) {
    const std::vector<std::string> maps = jsonFilesIn(a.maps, "--maps");
    files.insert(files.end(), maps.begin(), maps.end());
    std::sort(files.begin(), files.end());
  }
  if (files.empty()) throw InputError("", "--maps", "give a folder (--maps) or scene files");
  if (a.limit > 0 && static_cast<int>(files.size()) > a.limit) files.resize(a.limit);
  return files;
}

nlohmann::ordered_json digitJson(const SceneResult& r) {
  const auto& d = r.digit;
  const double dist = (r.scene.goal - r.scene.start).norm();
  int failed = 0;
  for (int rec : d.recovery) failed += rec == static_cast<int>(Recovery::Failed);
  nlohmann::ordered_json j = {{"outcome", loop::toString(d.outcome)}, {"reason", d.reason},
                              {"simulated_time", d.time}, {"wall_time", r.wall}, {"steps", d.steps},
                              {"mean_speed", d.time > 0 ? dist / d.time : 0.0}, {"path_length", pathLength(d.trace)},
                              {"max_tracking_error", d.metrics.max_error_after_first_step},
                              {"rms_tracking_error", d.metrics.rmsErrorAfterFirstStep()},
                              {"max_tracking_error_startup", d.metrics.max_error_startup},
                              {"mpc_solves", d.recovery.size()}, {"mpc_failed_solves", failed},
                              {"capture_steps", d.capture_steps}, {"shortened_steps", d.shortened_steps},
                              {"stalls", d.stalls}, {"replans", d.replans.size()}, {"pushes", r.pushes}};
  clearanceToJson(d.clearance, j);
  return j;
}

/// What a scene's result is stored as (bench::BenchItems) and assembled from: its entry of the results JSON ("run"), the
/// scene as run (with --moving's discs, for the PNG) and the COM path at 50 Hz / 40.
nlohmann::json sceneItem(const SceneResult& r, int moving) {
  nlohmann::ordered_json j = {{"scene", r.name}, {"file", r.file}};
  if (!r.error.empty()) {
    j["error"] = r.error;
    return {{"run", j}};
  }
  if (moving > 0) j["discs_added"] = r.discs_added;
  if (!r.corridor) {
    j["corridor"] = r.corridor_reason;
    return {{"run", j}};
  }
  nlohmann::ordered_json lipj = {{"status", toString(r.plan.status)}, {"reason", r.plan.reason},
                                 {"time", r.plan.steps.size() * SequentialMpcOptions{}.lip.T},
                                 {"steps", r.plan.steps.size()}};
  clearanceToJson(r.plan.clearance, lipj);
  j["lip"] = lipj;
  j["digit"] = digitJson(r);
  nlohmann::json path = nlohmann::json::array();
  for (size_t i = 0; i < r.digit.trace.com.size(); i += 40)
    path.push_back({r.digit.trace.com[i].x(), r.digit.trace.com[i].y()});
  return {{"run", j}, {"scene", sceneToJson(r.scene)}, {"path", path}};
}

/// The smallest of a run's static and moving clearances (null: none of that kind, +inf).
double smallestClearance(const nlohmann::json& run) {
  double c = std::numeric_limits<double>::infinity();
  for (const char* k : {"min_static_clearance", "min_moving_clearance"})
    if (run.contains(k) && run[k].is_number()) c = std::min(c, run[k].get<double>());
  return c;
}

std::string num(const nlohmann::json& v, const char* fmt) {
  char b[32];
  std::snprintf(b, sizeof b, fmt, v.is_number() ? v.get<double>() : std::numeric_limits<double>::infinity());
  return b;
}

void printRow(const nlohmann::json& run) {
  const std::string name = run["scene"].get<std::string>();
  if (run.contains("error"))
    return (void)std::printf("| %s | bad scene | | | | | | | | | %s |\n", name.c_str(),
                             run["error"].get<std::string>().c_str());
  if (run.contains("corridor"))
    return (void)std::printf("| %s | no corridor | | | | | | | | | %s |\n", name.c_str(),
                             run["corridor"].get<std::string>().c_str());
  const nlohmann::json &lip = run["lip"], &d = run["digit"];
  const std::string reason = d["reason"].get<std::string>().empty() ? lip["reason"].get<std::string>()
                                                                     : d["reason"].get<std::string>();
  std::printf("| %s | %s | %.1f | %s | %.1f | %.2f | %.3f | %s / %s | %.1f | %d | %s |\n", name.c_str(),
              lip["status"].get<std::string>().c_str(), lip["time"].get<double>(),
              d["outcome"].get<std::string>().c_str(), d["simulated_time"].get<double>(),
              d["simulated_time"].get<double>() / lip["time"].get<double>(), d["mean_speed"].get<double>(),
              num(d["min_static_clearance"], "%.3f").c_str(), num(d["min_moving_clearance"], "%.3f").c_str(),
              d["max_tracking_error"].get<double>() * 1000, d["stalls"].get<int>(), reason.c_str());
}

}  // namespace

int assembleBenchDigit(const bench::BenchItemSet& set, const BenchOutputs& outputs) {
  int lip_reached = 0, digit_reached = 0, lip_entered = 0, digit_entered = 0, no_corridor = 0, bad = 0, falls = 0;
  int n = 0;
  double lip_deepest = 0, digit_deepest = 0;
  std::vector<double> ratio, speed, err;  // Digit's time over its LIP plan's (both reached); mean speed; error
  nlohmann::ordered_json runs = nlohmann::ordered_json::array();
  std::vector<ScenePanel> panels;
  if (!outputs.quiet)
    std::printf(
        "| scene | LIP plan | LIP s | Digit | Digit s | Digit / LIP time | mean speed m/s | clearance static / "
        "moving m | max tracking error mm | stalls | reason |\n"
        "|---|---|---:|---|---:|---:|---:|---:|---:|---:|---|\n");
  for (const auto& item : set.results) {
    if (!item) continue;  // another shard's, not done yet
    ++n;
    const nlohmann::json& run = (*item)["run"];
    runs.push_back(nlohmann::ordered_json(run));
    if (!outputs.quiet) printRow(run);
    if (run.contains("error") || run.contains("corridor")) {
      (run.contains("error") ? bad : no_corridor) += 1;
      if (run.contains("error")) std::fprintf(stderr, "%s\n", run["error"].get<std::string>().c_str());
      continue;
    }
    const nlohmann::json &lip = run["lip"], &d = run["digit"];
    const bool lip_ok = lip["status"] == "reached", digit_ok = d["outcome"] == "reached";
    lip_reached += lip_ok, digit_reached += digit_ok;
    falls += d["outcome"] == "fell";
    if (smallestClearance(lip) < 0) ++lip_entered, lip_deepest = std::min(lip_deepest, smallestClearance(lip));
    if (smallestClearance(d) < 0) ++digit_entered, digit_deepest = std::min(digit_deepest, smallestClearance(d));
    if (lip_ok && digit_ok) ratio.push_back(d["simulated_time"].get<double>() / lip["time"].get<double>());
    if (digit_ok) speed.push_back(d["mean_speed"].get<double>());
    err.push_back(d["max_tracking_error"].get<double>());
    ScenePanel p{parseScene((*item)["scene"].dump(), run["file"].get<std::string>()), {}, run["scene"], !digit_ok};
    for (const auto& q : (*item)["path"]) p.path.emplace_back(q[0].get<double>(), q[1].get<double>());
    panels.push_back(std::move(p));
  }
  const nlohmann::json& key = set.key;
  const int total = static_cast<int>(set.results.size());
  nlohmann::ordered_json out = {
      {"format", "sc-digit-bench/1"},
      {"seed", key["seed"]},
      {"moving", key["moving"]},
      {"pushes", key["pushes"]},
      {"scenes", n},
      {"complete", n == total},
      {"bad_scenes", bad},
      {"no_corridor", no_corridor},
      {"lip", {{"reached", lip_reached}, {"entered", lip_entered}, {"deepest_entry", std::max(0.0, -lip_deepest)}}},
      {"digit",
       {{"reached", digit_reached},
        {"fell", falls},
        {"entered", digit_entered},
        {"deepest_entry", std::max(0.0, -digit_deepest)},
        {"time_over_lip", loop::percentilesJson(ratio)},
        {"mean_speed_reached", loop::percentilesJson(speed)},
        {"max_tracking_error", loop::percentilesJson(err)}}},
      {"runs", runs}};
  if (!outputs.json.empty()) writeFileAtomic(outputs.json, out.dump(2) + "\n");
  if (!outputs.png.empty()) writeScenePanelsPng(outputs.png, panels);
  if (!outputs.quiet)
    std::printf(
        "%d scenes%s: LIP plan reached %d (%.1f %%), %d entered an obstacle (deepest %.1f mm); Digit reached %d "
        "(%.1f %%), fell %d, %d entered (deepest %.1f mm); mean speed of the reached: median %.3f m/s, p10 "
        "%.3f; Digit's time over its plan's: median %.2f, p90 %.2f (%zu scenes both reached); max tracking "
        "error after the first step: median %.1f mm, max %.1f; %d without a corridor, %d bad scenes\n",
        n, n == total ? "" : (" of " + std::to_string(total) + " (the others: shards not done yet)").c_str(),
        lip_reached, 100.0 * lip_reached / std::max(n, 1), lip_entered, 1000 * std::max(0.0, -lip_deepest),
        digit_reached, 100.0 * digit_reached / std::max(n, 1), falls, digit_entered,
        1000 * std::max(0.0, -digit_deepest), quantile(speed, 0.5), quantile(speed, 0.1), quantile(ratio, 0.5),
        quantile(ratio, 0.9), ratio.size(), 1000 * quantile(err, 0.5), 1000 * quantile(err, 1.0), no_corridor, bad);
  return static_cast<int>(bad > 0 ? kBadInput : kOk);
}

Runner addBenchDigit(CLI::App& cmd) {
  auto args = std::make_shared<BenchArgs>();
  cmd.add_option("scenes", args->scenes, "scene files (sc-scene/1), beside or instead of --maps");
  cmd.add_option("--maps", args->maps, "folder of sc-scene/1 scenes");
  cmd.add_option("--limit", args->limit, "use only the first L scenes (sorted by name)");
  addJobsOption(cmd, args->jobs, "scenes run in parallel (the results do not depend on it)");
  addShardOption(cmd, args->shard);
  addItemsOption(cmd, args->items, "scene");
  cmd.add_option("--moving", args->moving,
                 "add K discs per scene crossing its start-goal line at 0.2-0.4 m/s (where one finds room: "
                 "discs_added per scene)")
      ->check(CLI::Range(0, 20));
  cmd.add_flag("--pushes", args->pushes,
               "push the torso as bench push does (forces uniform in [-50, 50] N per axis for 0.1 s, at most 2 s "
               "apart; a schedule per scene), without the moving obstacles")->excludes("--moving");
  addSeedOption(cmd, args->seed, "RRT*, --moving and --pushes");
  addSeedPathOption(cmd, args->seed_path);
  cmd.add_option("-o,--out", args->out, "results JSON (sc-digit-bench/1)")->check(writableOutput());
  cmd.add_option("--png", args->png, "the COM paths of every scene as small multiples (PNG), failures in red")
      ->check(writableOutput());
  addDigitModelOption(cmd, args->model);
  addSafetyOptions(cmd, args->safety);
  addQuietFlag(cmd, args->quiet, "no progress or table");
  return [args]() {
    const std::vector<std::string> files = sceneFiles(*args);
    const nlohmann::json key = {{"bench", "digit"}, {"items", files.size()}, {"seed", args->seed},
                                {"moving", args->moving}, {"pushes", args->pushes}, {"seed_path", args->seed_path},
                                {"safety", safetyKey(args->safety)}, {"model", args->model}};
    const bench::BenchItems items(args->items, key);
    std::vector<std::optional<nlohmann::json>> done(files.size());
    std::vector<nlohmann::json> ids(files.size());
    for (size_t i = 0; i < files.size(); ++i) {
      std::ifstream in(files[i], std::ios::binary);
      ids[i] = in ? bench::contentHash(std::string(std::istreambuf_iterator<char>(in), {})) : "unreadable";
      done[i] = items.load(i, ids[i]);
    }
    const std::vector<size_t> todo = bench::pendingItems(done, args->shard);
    const control::DigitModel model =
        control::loadDigitModel(args->model.empty() ? control::defaultDigitModelPath() : args->model);
    Progress progress("bench digit: scenes", todo.size(), args->quiet);
    parallelFor(todo.size(), args->jobs, [&](size_t j) {
      const size_t i = todo[j];
      nlohmann::json item = sceneItem(runScene(model, files[i], *args), args->moving);
      items.store(i, item, ids[i]);
      done[i] = std::move(item);
      progress.advance();
    });
    progress.finish();
    bench::reportItemsTaken("bench digit", "scenes", todo.size(), done, args->items, args->quiet);
    return assembleBenchDigit(bench::BenchItemSet{key, std::move(done), {args->items}},
                              BenchOutputs{args->out, args->png, "", args->quiet});
  };
}

}  // namespace stride::app
