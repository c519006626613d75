// stride bench mpc --maps DIR [--horizons 2,3,4] [--solver fast|ipopt] [--moving K] [--seed N] [--limit L]
//                 [--discrete-moving-barriers | --with-discrete-baseline] [--no-path-safety] [--push DV] [--replan]
// Per barrier kind, horizon and static-obstacle count: median / p90 / p99 time per MPC solve (all solver calls of a
// step, recovery included), the success rate (goal reached without collision), the paper's Fig. 5, and the runs
// whose continuous LIP path entered an obstacle anywhere (path_clearance.h) with the deepest entry.
// --failures DIR keeps the scenes of the runs that did not reach the goal. --with-discrete-baseline also runs every map
// with the paper's (10) and prints the ratio of the median solve times, measured in the same run. --push kicks the
// LIP's velocity by up to DV m/s every 3-6 steps (lip_pushes.h); --replan turns on online re-planning (replanning.h).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <random>
#include <tuple>

#include "bench/items.h"
#include "app/bench_merge.h"
#include "app/cli_common.h"
#include "app/commands.h"
#include "app/safety_options.h"
#include "planner/core/atomic_file.h"
#include "planner/core/progress.h"
#include "planner/core/stats.h"
#include "planner/corridor/pipeline.h"
#include "planner/mpc/crossing_obstacles.h"
#include "planner/mpc/sequential_mpc.h"
#include "planner/scene/scene_io.h"

namespace stride::app {

namespace {

struct Args {
  std::string maps, solver = "fast", failures, shard, items;
  std::vector<int> horizons{2, 3, 4};
  int moving = 0, limit = 0;
  unsigned seed = 1;
  std::string seed_path;  // addSeedPathOption sets the default
  bool quiet = false, replan = false, baseline = false;
  SafetyArgs safety;
  double push = 0;
};

/// The runs of one table row: one barrier kind, horizon and obstacle count (or all).
struct Cell {
  std::vector<double> ms;
  int runs = 0, reached = 0, collided = 0, stuck = 0, infeasible = 0, pushes = 0, rewired = 0, rebuilt = 0,
      replan_failed = 0, entered = 0;
  double deepest = 0;  // m, the most negative clearance of the runs with an entry
};
using CellKey = std::tuple<int, int, int>;  // (kind, N, obstacles); obstacles -1 = all

/// --maps (sorted by name, the first --limit); --failures created and checked writable. Each map's draws come from
/// --seed alone, so a shard's rows are the full run's.
std::vector<std::string> benchMaps(const Args& a) {
  std::vector<std::string> files = jsonFilesIn(a.maps, "--maps");
  if (a.limit > 0 && static_cast<int>(files.size()) > a.limit) files.resize(a.limit);
  if (!a.failures.empty()) {
    std::filesystem::create_directories(a.failures);
    checkWritable(a.failures + "/probe.json");
  }
  return files;
}

/// --solver and --horizons checked together (the MPC's parameter check), the other option rules.
SolverKind checkArgs(const Args& a) {
  SolverKind solver;
  try {
    solver = solverKindFromString(a.solver);
    for (int N : a.horizons) {
      MpcParams p;
      p.N = N;
      validate(p);
    }
  } catch (const std::invalid_argument& e) {
    throw InputError("", "--solver/--horizons", e.what());
  }
  if (a.baseline && a.safety.discrete_moving_barriers)
    throw InputError("", "--with-discrete-baseline",
                     "already runs the discrete barriers; leave out --discrete-moving-barriers");
  if (a.moving < 0) throw InputError("", "--moving", "must be >= 0");
  return solver;
}

/// One run of a map as stored (bench::BenchItems) and counted: barrier kind, horizon, status (null: no corridor), every
/// step's solve time, the deepest entry (m, 0: none), the pushes and the re-plans by kind.
nlohmann::json runJson(MovingBarriers kind, int N, const std::optional<PlanResult>& plan, int pushes) {
  nlohmann::json j = {{"kind", static_cast<int>(kind)}, {"N", N}, {"status", nullptr}, {"pushes", pushes}};
  if (!plan) return j;
  std::vector<double> ms;
  for (const PlanStep& s : plan->steps) ms.push_back(s.solve_ms);
  int rewired = 0, rebuilt = 0, failed = 0;
  for (const ReplanEvent& e : plan->replans) {
    rewired += e.kind == ReplanKind::Rewired;
    rebuilt += e.kind == ReplanKind::Rebuilt;
    failed += e.kind == ReplanKind::Failed;
  }
  j.update({{"status", toString(plan->status)}, {"ms", ms},
            {"depth", std::min(0.0, std::min(plan->clearance.statics.value, plan->clearance.moving.value))},
            {"rewired", rewired}, {"rebuilt", rebuilt}, {"replan_failed", failed}});
  return j;
}

void count(Cell& c, const nlohmann::json& run) {
  ++c.runs;
  c.pushes += run["pushes"].get<int>();
  if (run["status"].is_null()) return;
  const std::string status = run["status"];
  c.reached += status == "reached";
  c.collided += status == "collided";
  c.stuck += status == "stuck";
  c.infeasible += status == "infeasible";
  for (const auto& ms : run["ms"]) c.ms.push_back(ms.get<double>());
  const double depth = run["depth"].get<double>();
  if (depth < 0) ++c.entered, c.deepest = std::min(c.deepest, depth);
  c.rewired += run["rewired"].get<int>();
  c.rebuilt += run["rebuilt"].get<int>();
  c.replan_failed += run["replan_failed"].get<int>();
}

/// One map: its corridor, the moving obstacles added, and the sequential MPC for every horizon and barrier kind;
/// its item: the obstacle count and each run (runJson).
nlohmann::json runMap(const std::string& file, const Args& a, SolverKind solver,
                      const std::vector<MovingBarriers>& kinds, const std::optional<LipPushOptions>& push,
                      Progress& progress) {
  Scene scene = loadScene(file);
  CorridorPipelineOptions copt;
  copt.seed_path.seed = a.seed;
  copt.seed_path.method = parseSeedPathOption(a.seed_path);
  auto cres = buildCorridorForScene(scene, copt);
  std::mt19937 rng(a.seed);
  if (cres.ok) addCrossingObstacles(scene, cres.corridor.corridor.seed_path, a.moving, rng);
  nlohmann::json runs = nlohmann::json::array();
  for (int N : a.horizons)
    for (MovingBarriers kind : kinds) {
      SequentialMpcOptions opt;
      opt.mpc.N = N;
      opt.solver = solver;
      applySafetyOptions(a.safety, opt);
      opt.mpc.moving_barriers = kind;
      opt.replan.enabled = a.replan;
      opt.pipeline = copt;
      int pushes = 0;
      if (push) {
        LipPushOptions po = *push;
        po.seed += static_cast<unsigned>(N);
        opt.disturb = randomLipPushes(po, &pushes);
      }
      std::optional<PlanResult> plan;
      if (cres.ok) plan = runSequentialMpc(scene, cres.corridor.corridor, opt);
      if (plan && plan->status != PlanStatus::Reached && !a.failures.empty())
        saveScene(scene, a.failures + "/" + scene.name + "-N" + std::to_string(N) + "-" + toString(kind) + ".json");
      runs.push_back(runJson(kind, N, plan, pushes));
      progress.advance();
    }
  return {{"obstacles", scene.static_obstacles.size()}, {"runs", runs}};
}

void printRow(MovingBarriers kind, const std::string& obst, int N, const Cell& c) {
  char deepest[32] = "-";  // no entry: no depth
  if (c.entered > 0) std::snprintf(deepest, sizeof deepest, "%.1f", -1000 * c.deepest);
  std::printf("| %s | %d | %s | %d | %d | %.1f | %d | %d | %d | %d | %.1f | %s | %zu | %.3f | %.3f | %.3f | %d | "
              "%d / %d / %d |\n",
              toString(kind), N, obst.c_str(), c.runs, c.reached, 100.0 * c.reached / c.runs, c.collided, c.stuck,
              c.infeasible, c.entered, 100.0 * c.entered / c.runs, deepest, c.ms.size(),
              quantile(c.ms, 0.5), quantile(c.ms, 0.9), quantile(c.ms, 0.99), c.pushes, c.rewired, c.rebuilt,
              c.replan_failed);
}

/// The options line, the table (per obstacle count, then all), and with --with-discrete-baseline the solve-time
/// ratios measured in this run.
void printTable(std::map<CellKey, Cell>& cells, const nlohmann::json& key, size_t maps) {
  SequentialMpcOptions shown_options;
  applySafetyOptions(safetyArgsFromKey(key["safety"]), shown_options);
  const MpcParams& shown = shown_options.mpc;
  std::printf("solver %s, %d moving obstacle(s) added, %zu maps, path rows %s, DCM rows %s, capture look-ahead %g s, "
              "swept look-ahead %g s, pushes up to %.2f m/s, re-planning %s\n",
              key["solver"].get<std::string>().c_str(), key["moving"].get<int>(), maps,
              shown.path_safety ? "on" : "off", shown.dcm_safety ? "on" : "off", shown.capture_lookahead,
              shown.swept_lookahead, key["push"].get<double>(), key["replan"].get<bool>() ? "on" : "off");
  std::printf("| moving barriers | N | obstacles | runs | reached | success %% | collided | stuck | infeasible | "
              "runs entering an obstacle | %% | deepest entry mm | solves | solve ms median | p90 | p99 | pushes | "
              "re-plans: rewired / rebuilt / failed |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
  for (bool all : {false, true})
    for (const auto& [k, c] : cells)
      if ((std::get<2>(k) < 0) == all)
        printRow(static_cast<MovingBarriers>(std::get<0>(k)), all ? "all" : std::to_string(std::get<2>(k)),
                 std::get<1>(k), c);
  if (!key["baseline"].get<bool>()) return;
  for (int N : key["horizons"]) {
    const Cell& sw = cells[{static_cast<int>(MovingBarriers::Swept), N, -1}];
    const Cell& di = cells[{static_cast<int>(MovingBarriers::Discrete), N, -1}];
    std::printf("N = %d: median solve swept / discrete = %.3f / %.3f ms = %.2fx; p90 %.2fx\n", N, quantile(sw.ms, 0.5),
                quantile(di.ms, 0.5), quantile(sw.ms, 0.5) / quantile(di.ms, 0.5),
                quantile(sw.ms, 0.9) / quantile(di.ms, 0.9));
  }
}

}  // namespace

int assembleBenchMpc(const bench::BenchItemSet& set, const BenchOutputs& outputs) {
  std::map<CellKey, Cell> cells;
  size_t maps = 0;
  for (const auto& item : set.results) {
    if (!item) continue;  // another shard's, not done yet
    ++maps;
    const int obstacles = (*item)["obstacles"].get<int>();
    for (const auto& run : (*item)["runs"])
      for (int k : {obstacles, -1}) count(cells[{run["kind"].get<int>(), run["N"].get<int>(), k}], run);
  }
  printTable(cells, set.key, maps);  // the table is the bench's output: printed also with --quiet
  if (maps < set.results.size())
    std::printf("(%zu of %zu maps: the others are other shards', not done yet)\n", maps, set.results.size());
  return static_cast<int>(kOk);
}

Runner addBenchMpc(CLI::App& cmd) {
  auto args = std::make_shared<Args>();
  cmd.add_option("--maps", args->maps, "folder of sc-scene/1 maps")->required();
  cmd.add_option("--horizons", args->horizons, "comma-separated horizons N")->delimiter(',');
  addSolverOption(cmd, args->solver);
  cmd.add_option("--moving", args->moving, "random moving obstacles crossing each seed path");
  addSeedOption(cmd, args->seed, "RRT* and the moving obstacles");
  addSeedPathOption(cmd, args->seed_path);
  cmd.add_option("--limit", args->limit, "use only the first L maps (sorted by name)");
  addShardOption(cmd, args->shard);
  addItemsOption(cmd, args->items, "map");
  addSafetyOptions(cmd, args->safety);
  cmd.add_flag("--with-discrete-baseline", args->baseline,
               "also run every map with the paper's (10) and compare the solve times in this run");
  cmd.add_option("--push", args->push, "random LIP velocity kicks of up to DV m/s every 3-6 steps (0: none)");
  addReplanFlag(cmd, args->replan, "the output leaves the current polytope");
  cmd.add_option("--failures", args->failures,
                 "write the scene of every run that does not reach the goal here (with its added moving obstacles), "
                 "to replay it with stride plan");
  addQuietFlag(cmd, args->quiet, "no progress line");
  return [args]() {
    const SolverKind solver = checkArgs(*args);
    const std::optional<LipPushOptions> push = parsePushOption(args->push, args->seed);
    const std::vector<std::string> files = benchMaps(*args);
    const nlohmann::json key = {{"bench", "mpc"}, {"items", files.size()}, {"solver", args->solver},
                                {"horizons", args->horizons}, {"moving", args->moving}, {"seed", args->seed},
                                {"seed_path", args->seed_path}, {"safety", safetyKey(args->safety)},
                                {"baseline", args->baseline}, {"push", args->push}, {"replan", args->replan}};
    const bench::BenchItems items(args->items, key);
    std::vector<MovingBarriers> kinds{args->safety.discrete_moving_barriers ? MovingBarriers::Discrete
                                                                             : MovingBarriers::Swept};
    if (args->baseline) kinds.push_back(MovingBarriers::Discrete);
    std::vector<std::optional<nlohmann::json>> done(files.size());
    std::vector<std::string> ids(files.size());
    for (size_t i = 0; i < files.size(); ++i) done[i] = items.load(i, ids[i] = bench::contentHash(readFile(files[i])));
    const std::vector<size_t> todo = bench::pendingItems(done, args->shard);
    if (todo.empty() && !items.enabled()) throw InputError(args->maps, "--shard", "no maps in this shard");
    Progress progress("bench mpc", todo.size() * args->horizons.size() * kinds.size(), args->quiet);
    for (size_t i : todo) {
      done[i] = runMap(files[i], *args, solver, kinds, push, progress);
      items.store(i, *done[i], ids[i]);
    }
    progress.finish();
    bench::reportItemsTaken("bench mpc", "maps", todo.size(), done, args->items, args->quiet);
    return assembleBenchMpc(bench::BenchItemSet{key, std::move(done), {args->items}}, BenchOutputs{"", "", "", args->quiet});
  };
}

}  // namespace stride::app
