// stride bench mpc --maps DIR [--horizons 2,3,4] [--solver fast|ipopt] [--moving K] [--seed N] [--limit L]
//                 [--continuous-safety] [--continuous-samples S] [--dcm-safety] [--push DV] [--replan]
// Per horizon and static-obstacle count: median / p99 time per MPC solve (all solver calls of a step, recovery
// included) and the success rate (goal reached without collision), the paper's Fig. 5. --push kicks the LIP's
// velocity by up to DV m/s every 3-6 steps (lip_pushes.h); --replan turns on online re-planning (replanning.h).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>

#include "app/cli_common.h"
#include "app/commands.h"
#include "app/stats.h"
#include "planner/core/progress.h"
#include "planner/corridor/pipeline.h"
#include "planner/mpc/crossing_obstacles.h"
#include "planner/mpc/sequential_mpc.h"
#include "planner/scene/scene_io.h"

namespace stride::app {

Runner addBenchMpc(CLI::App& cmd) {
  struct Args {
    std::string maps, solver = "fast";
    std::vector<int> horizons{2, 3, 4};
    int moving = 0, limit = 0;
    unsigned seed = 1;
    bool quiet = false, continuous = false, dcm = false, replan = false;
    int continuous_samples = 3;
    double push = 0;
  };
  auto args = std::make_shared<Args>();
  cmd.add_option("--maps", args->maps, "folder of sc-scene/1 maps")->required();
  cmd.add_option("--horizons", args->horizons, "comma-separated horizons N")->delimiter(',');
  cmd.add_option("--solver", args->solver, "fast (our SQP) or ipopt (reference)");
  cmd.add_option("--moving", args->moving, "random moving obstacles crossing each seed path");
  cmd.add_option("--seed", args->seed, "RRT* and moving-obstacle random seed");
  cmd.add_option("--limit", args->limit, "use only the first L maps (sorted by name)");
  cmd.add_flag("--continuous-safety", args->continuous, "CBF conditions also at interior instants of each step");
  cmd.add_option("--continuous-samples", args->continuous_samples, "interior instants per step (default 3)");
  cmd.add_flag("--dcm-safety", args->dcm, "keep the LIP's DCM in the polytope too (continuous static safety)");
  cmd.add_option("--push", args->push, "random LIP velocity kicks of up to DV m/s every 3-6 steps (0: none)");
  cmd.add_flag("--replan", args->replan, "online re-planning when the output leaves the current polytope");
  cmd.add_flag("-q,--quiet", args->quiet, "no progress line");
  return [args]() {
    SolverKind solver;
    try {
      solver = solverKindFromString(args->solver);
      for (int N : args->horizons) {
        MpcParams p;
        p.N = N;
        validate(p);
      }
    } catch (const std::invalid_argument& e) {
      throw InputError("", "--solver/--horizons", e.what());
    }
    if (args->continuous && args->continuous_samples < 1)
      throw InputError("", "--continuous-samples", "must be >= 1");
    if (args->moving < 0) throw InputError("", "--moving", "must be >= 0");
    const std::optional<LipPushOptions> push = parsePushOption(args->push, args->seed);
    std::vector<std::string> files;
    if (!std::filesystem::is_directory(args->maps)) throw InputError(args->maps, "", "not a folder");
    for (const auto& e : std::filesystem::directory_iterator(args->maps))
      if (e.path().extension() == ".json") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    if (args->limit > 0 && static_cast<int>(files.size()) > args->limit) files.resize(args->limit);
    if (files.empty()) throw InputError(args->maps, "", "no .json maps");
    struct Cell {
      std::vector<double> ms;
      int runs = 0, reached = 0, collided = 0, stuck = 0, infeasible = 0, pushes = 0, rewired = 0, rebuilt = 0, replan_failed = 0;
      long between = 0, between_out = 0, between_moving = 0;  // LIP output sampled 9 times inside each step
    };
    std::map<std::pair<int, int>, Cell> cells;  // (N, obstacles); obstacles -1 = all
    Progress progress("bench mpc", files.size() * args->horizons.size(), args->quiet);
    for (const std::string& f : files) {
      Scene scene = loadScene(f);
      CorridorPipelineOptions copt;
      copt.seed_path.seed = args->seed;
      auto cres = buildCorridorForScene(scene, copt);
      int obstacles = static_cast<int>(scene.static_obstacles.size());
      std::mt19937 rng(args->seed);
      if (cres.ok) addCrossingObstacles(scene, cres.corridor.corridor.seed_path, args->moving, rng);
      for (int N : args->horizons) {
        SequentialMpcOptions opt;
        opt.mpc.N = N;
        opt.solver = solver;
        if (args->continuous) opt.mpc.continuous_safety_samples = args->continuous_samples;
        opt.mpc.dcm_safety = args->dcm;
        opt.replan.enabled = args->replan;
        opt.replan.pipeline = copt;
        int pushes = 0;
        if (push) {
          LipPushOptions po = *push;
          po.seed += static_cast<unsigned>(N);
          opt.disturb = randomLipPushes(po, &pushes);
        }
        for (int key : {obstacles, -1}) {
          Cell& c = cells[{N, key}];
          ++c.runs;
        }
        if (cres.ok) {
          PlanResult plan = runSequentialMpc(scene, cres.corridor.corridor, opt);
          BetweenStepViolations v = checkBetweenSteps(scene, cres.corridor.corridor, plan, opt.lip);
          for (int key : {obstacles, -1}) {
            Cell& c = cells[{N, key}];
            c.reached += plan.status == PlanStatus::Reached;
            c.collided += plan.status == PlanStatus::Collided;
            c.stuck += plan.status == PlanStatus::Stuck;
            c.infeasible += plan.status == PlanStatus::Infeasible;
            for (const PlanStep& s : plan.steps) c.ms.push_back(s.solve_ms);
            c.between += v.samples;
            c.between_out += v.outside_corridor;
            c.between_moving += v.inside_moving;
            c.pushes += pushes;
            for (const ReplanEvent& e : plan.replans) {
              c.rewired += e.kind == ReplanKind::Rewired;
              c.rebuilt += e.kind == ReplanKind::Rebuilt;
              c.replan_failed += e.kind == ReplanKind::Failed;
            }
          }
        }
        progress.advance();
      }
    }
    progress.finish();
    std::printf("solver %s, %d moving obstacle(s), %zu maps, continuous safety %s, DCM safety %s, pushes up to "
                "%.2f m/s, re-planning %s\n", toString(solver), args->moving, files.size(),
                args->continuous ? std::to_string(args->continuous_samples).c_str() : "off", args->dcm ? "on" : "off",
                args->push, args->replan ? "on" : "off");
    // Between-step samples are checked against the first corridor; after re-plans that is not the one in force.
    std::printf("| N | obstacles | runs | reached | success %% | collided | stuck | infeasible | solves | solve ms median | p90 | p99 "
                "| between: outside corridor %% | inside moving %% | pushes | re-plans: rewired / rebuilt / failed |\n");
    std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
    auto row = [](const std::string& obst, int N, const Cell& c) {
      double nb = std::max<long>(c.between, 1);
      std::printf("| %d | %s | %d | %d | %.1f | %d | %d | %d | %zu | %.3f | %.3f | %.3f | %.3f | %.3f | %d | %d / %d / %d |\n",
                  N, obst.c_str(), c.runs, c.reached, 100.0 * c.reached / c.runs, c.collided, c.stuck, c.infeasible, c.ms.size(),
                  quantile(c.ms, 0.5), quantile(c.ms, 0.9), quantile(c.ms, 0.99), 100.0 * c.between_out / nb,
                  100.0 * c.between_moving / nb, c.pushes, c.rewired, c.rebuilt, c.replan_failed);
    };
    for (const auto& [key, c] : cells)
      if (key.second >= 0) row(std::to_string(key.second), key.first, c);
    for (const auto& [key, c] : cells)
      if (key.second < 0) row("all", key.first, c);
    return static_cast<int>(kOk);
  };
}

}  // namespace stride::app
