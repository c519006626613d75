#include "app/run_digit.h"

#include <chrono>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/clearance_summary.h"
#include "app/run_charts.h"
#include "loop/corridor_run.h"
#include "loop/run_report.h"
#include "planner/core/atomic_file.h"
#include "planner/core/progress.h"
#include "planner/core/stats.h"
#include "planner/mpc/plan_io.h"
#include "render/run_video.h"

namespace stride::app {
namespace {

loop::CorridorRunOptions runOptions(const DigitRunArgs& args) {
  loop::CorridorRunOptions opt = loop::digitCorridorRunOptions();
  opt.sim.qp_rate = args.qp_rate;
  opt.sim.mpc_rate = args.mpc_rate;
  opt.mpc.replan.enabled = args.replan;
  opt.mpc.pipeline = args.pipeline;
  opt.step_timing.enabled = !args.fixed_step_timing;
  applySafetyOptions(args.safety, opt.mpc);
  return opt;
}

/// --plots PREFIX: the trace CSV, the tracking-error chart and the COM path over the map.
void writePlots(const Scene& scene, const Corridor& corridor, const loop::CorridorRunResult& r,
                const DigitRunArgs& args, nlohmann::json& rep) {
  ErrorSeries e;
  std::ostringstream csv;
  csv << "t,com_x,com_y,com_z,ref_x,ref_y,ref_z,phase\n";
  std::vector<Vec2> com_path;
  for (size_t i = 0; i < r.trace.t.size(); ++i) {
    const Eigen::Vector3d c = r.trace.com[i], f = r.trace.com_reference[i], d = c - f;
    csv << r.trace.t[i] << ',' << c.x() << ',' << c.y() << ',' << c.z() << ',' << f.x() << ',' << f.y() << ','
        << f.z() << ',' << r.trace.phase[i] << '\n';
    if (r.trace.phase[i] == 0) continue;  // standing before the walk: no LIP reference yet
    e.t.push_back(r.trace.t[i]), e.ex.push_back(d.x()), e.ey.push_back(d.y()), e.ez.push_back(d.z());
    com_path.push_back(Vec2(c.x(), c.y()));
  }
  e.mpc_times = r.metrics.mpc_times;
  writeFileAtomic(args.plots + "_trace.csv", csv.str());
  writeTrackingErrorPng(args.plots + "_tracking.png", e);
  writeComPathsPng(args.plots + "_paths.png", scene, &corridor, {com_path});
  rep["plots"] = {args.plots + "_tracking.png", args.plots + "_paths.png", args.plots + "_trace.csv"};
}

void printSummary(const Scene& scene, const loop::CorridorRunResult& r, const loop::CorridorRunOptions& opt,
                  double real_time) {
  const control::DigitRunMetrics& m = r.metrics;
  std::printf("%s (digit): %s after %.1f s, %d steps%s%s; tracking error after the first step max %.1f mm rms %.1f "
              "mm (start-up %.1f mm); MPC p50 %.2f ms p99 %.2f ms (%ld failed: %d safest, %d capture steps); %d steps "
              "shortened, %d stalls; QP p50 %.0f us p99 %.0f us; %.2fx real time\n  %s\n",
              scene.name.c_str(), loop::toString(r.outcome), r.time, r.steps, r.reason.empty() ? "" : ": ",
              r.reason.c_str(), 1000 * m.max_error_after_first_step, 1000 * m.rmsErrorAfterFirstStep(),
              1000 * m.max_error_startup, quantile(m.mpc_ms, 0.5), quantile(m.mpc_ms, 0.99), loop::failedSolves(r),
              r.safest_steps, r.capture_steps, r.shortened_steps, r.stalls,
              quantile(m.qp_us, 0.5), quantile(m.qp_us, 0.99),
              real_time,
              clearanceSummary(r.clearance, opt.mpc.mpc.moving_inclusion_distance).c_str());
  if (!r.replans.empty()) {
    int failed_replans = 0;
    for (const ReplanEvent& e : r.replans) failed_replans += e.kind == ReplanKind::Failed;
    std::printf("%zu re-plans (%d failed); the last at t = %.1f s: %s, %s\n", r.replans.size(), failed_replans,
                r.replans.back().t, r.replans.back().cause.c_str(), toString(r.replans.back().kind));
  }
}

}  // namespace

int runDigitScene(const Scene& scene, const Corridor& corridor, const DigitRunArgs& args) {
  const control::DigitModel model =
      control::loadDigitModel(args.model.empty() ? control::defaultDigitModelPath() : args.model);
  const loop::CorridorRunOptions opt = runOptions(args);
  render::RunVideo video(scene, corridor, model, args.video, args.width, args.height, args.fps, args.view, args.jobs);
  Progress progress(args.quiet);
  const auto wall0 = std::chrono::steady_clock::now();
  const loop::CorridorRunResult r = loop::runCorridor(
      model, scene, corridor, opt,
      [&](const control::DigitSimulation& sim, const ReplanningMpc& mpc) { video.add(sim, mpc); }, {}, {},
      &progress);
  progress.finish();
  video.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count() - video.seconds();
  nlohmann::json rep = loop::runReport(r, opt, args.scene_path, wall);
  if (!args.plots.empty()) writePlots(scene, corridor, r, args, rep);
  if (!args.report.empty()) writeFileAtomic(args.report, rep.dump(2) + "\n");
  if (!args.quiet) printSummary(scene, r, opt, rep["real_time_factor"].get<double>());
  return r.outcome == loop::RunOutcome::Reached ? 0 : 3;
}

}  // namespace stride::app
