// stride plan SCENE.json [-o plan.json] [--horizon N] [--solver fast|ipopt] [--seed N] [--discrete-moving-barriers]
//             [--no-path-safety] [--push DV] [--push-seed N] [--replan] [--quiet]
#include <cstdio>

#include "app/clearance_summary.h"
#include "app/cli_common.h"
#include "app/commands.h"
#include "app/safety_options.h"
#include "planner/core/atomic_file.h"
#include "planner/core/stats.h"
#include "planner/corridor/pipeline.h"
#include "planner/mpc/plan_io.h"
#include "planner/scene/scene_io.h"

namespace stride::app {

Runner addPlan(CLI::App& cmd) {
  struct Args {
    std::string scene, out, solver = "fast";
    int horizon = MpcParams{}.N;
    unsigned seed = 1;
    std::string seed_path;  // addSeedPathOption sets the default
    bool quiet = false, replan = false;
    SafetyArgs safety;
    double push = 0;
    unsigned push_seed = 1;
  };
  auto args = std::make_shared<Args>();
  cmd.add_option("scene", args->scene, "scene file (sc-scene/1)")->required();
  cmd.add_option("-o,--output", args->out, "write the plan (sc-plan/1) here")->check(writableOutput());
  cmd.add_option("--horizon", args->horizon, "MPC horizon N (steps)");
  addSolverOption(cmd, args->solver);
  addSeedOption(cmd, args->seed);
  addSeedPathOption(cmd, args->seed_path);
  addSafetyOptions(cmd, args->safety);
  cmd.add_option("--push", args->push, "random LIP velocity kicks of up to DV m/s every 3-6 steps (0: none)");
  cmd.add_option("--push-seed", args->push_seed, "random seed of the kicks");
  addReplanFlag(cmd, args->replan, "the output leaves the current polytope");
  addQuietFlag(cmd, args->quiet, "no summary line");
  return [args]() {
    SequentialMpcOptions opt;
    int pushes = 0;
    if (auto po = parsePushOption(args->push, args->push_seed)) opt.disturb = randomLipPushes(*po, &pushes);
    opt.mpc.N = args->horizon;
    applySafetyOptions(args->safety, opt);
    try {
      opt.solver = solverKindFromString(args->solver);
      validate(opt.mpc);
    } catch (const std::invalid_argument& e) {
      throw InputError("", args->solver != "fast" && args->solver != "ipopt" ? "--solver" : "--horizon", e.what());
    }
    Scene scene = loadScene(args->scene);
    CorridorPipelineOptions copt;
    copt.seed_path.seed = args->seed;
    copt.seed_path.method = parseSeedPathOption(args->seed_path);
    auto cres = buildCorridorForScene(scene, copt);
    if (!cres.ok) {
      std::fprintf(stderr, "%s: %s\n", args->scene.c_str(), cres.reason.c_str());
      return static_cast<int>(kNoResult);
    }
    const Corridor& corridor = cres.corridor.corridor;
    opt.replan.enabled = args->replan;
    opt.pipeline = copt;
    PlanResult plan = runSequentialMpc(scene, corridor, opt);
    if (!args->out.empty())
      writeFileAtomic(args->out,
                      planToJson(plan, opt, scene.name, corridorToJson(corridor, scene.name, cres.timing)).dump(1) +
                          "\n");
    std::vector<double> ms;
    for (const PlanStep& s : plan.steps) ms.push_back(s.solve_ms);
    if (!args->quiet)
      std::printf("%s: %s, %zu steps, %.2f m, %s solve p50 %.3f ms p90 %.3f ms p99 %.3f ms%s%s\n", scene.name.c_str(),
                  toString(plan.status), plan.steps.size(), plan.distance, toString(opt.solver), quantile(ms, 0.5),
                  quantile(ms, 0.9), quantile(ms, 0.99), plan.reason.empty() ? "" : "; ", plan.reason.c_str());
    if (!args->quiet && (args->push > 0 || args->replan)) {
      int rewired = 0, rebuilt = 0, failed = 0;
      for (const ReplanEvent& e : plan.replans)
        (e.kind == ReplanKind::Rewired ? rewired : e.kind == ReplanKind::Rebuilt ? rebuilt : failed)++;
      std::printf("  %d pushes; re-plans: %d rewired, %d rebuilt, %d failed\n", pushes, rewired, rebuilt, failed);
    }
    if (!args->quiet)
      std::printf("  %s\n", clearanceSummary(plan.clearance, opt.mpc.moving_inclusion_distance).c_str());
    return static_cast<int>(plan.status == PlanStatus::Reached ? kOk : kNoResult);
  };
}

}  // namespace stride::app
