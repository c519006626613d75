// stride run SCENE.json [--robot digit|lip | --plan plan.json] [--video out.mp4] [--fps 30] [--size 1280x720] [--camera
// top|follow] [--jobs 1] [--gl osmesa|egl|auto]
//                       [--png-at T --png out.png] [-o report.json] [--plots PREFIX] [--corridor-method iris|liu]
// Digit in MuJoCo walking the safe corridor (run_digit.h; the default), or the closed loop of `stride plan` with the
// LIP as the robot (--robot lip; --plan replays a saved LIP plan), rendered headless and encoded to H.264 MP4.
#include <chrono>
#include <cstdio>

#include "app/cli_common.h"
#include "app/commands.h"
#include "app/run_digit.h"
#include "app/shared_options.h"
#include "loop/corridor_run.h"
#include "planner/core/atomic_file.h"
#include "planner/core/progress.h"
#include "planner/core/stats.h"
#include "planner/corridor/pipeline.h"
#include "planner/scene/scene_io.h"
#include "render/lip_snapshot.h"
#include "render/lip_video.h"
#include "render/offscreen_context.h"
#include "render/view.h"

namespace stride::app {

namespace {

struct Args {
  std::string scene, video, png, size = "1280x720", camera = "top", solver = "fast", robot;
  std::string report, plots, model, corridor_method = "iris", plan, gl = "auto";
  int fps = 30, jobs = 1;
  double png_at = -1, safety_margin = CorridorPipelineOptions{}.safety_margin;
  unsigned seed = 1;
  std::string seed_path;  // addSeedPathOption sets the default
  bool quiet = false, replan = false, fixed_step_timing = false;
  SafetyArgs safety;
};

/// --robot: digit, or lip (the default with --plan); the option combinations each robot allows.
bool digitRobot(const Args& a) {
  const std::string robot = !a.robot.empty() ? a.robot : a.plan.empty() ? "digit" : "lip";
  if (robot != "lip" && robot != "digit") throw InputError("", "--robot", "'" + a.robot + "': expected lip or digit");
  if (a.corridor_method != "iris" && a.corridor_method != "liu")
    throw InputError("", "--corridor-method", "'" + a.corridor_method + "': expected iris or liu");
  const bool digit = robot == "digit";
  if (digit && !a.png.empty())
    throw InputError("", "--png", "Digit runs write --video, -o and --plots; --png is for --robot lip");
  if (!digit && a.video.empty() && a.png.empty())
    throw InputError("", "--video", "nothing to write: give --video and/or --png");
  if (!a.plan.empty() && digit) throw InputError("", "--plan", "replays LIP plans: leave out --robot digit");
  if (a.replan && !digit) throw InputError("", "--replan", "re-plans Digit runs; LIP plans: stride plan --replan");
  return digit;
}

/// The LIP run: plan (or the replayed plan), rendered to --png and --video; a summary line.
int runLip(const Scene& scene, const Corridor& corridor, const SequentialMpcOptions& opt,
           const std::optional<PlanFile>& replay, const render::ViewOptions& view, const Args& a) {
  const auto [w, h] = parseSize(a.size);
  const auto wall0 = std::chrono::steady_clock::now();
  const PlanResult plan = replay ? replay->plan : runSequentialMpc(scene, corridor, opt);
  render::RenderPoolOptions popt;
  popt.width = w, popt.height = h, popt.threads = a.jobs, popt.view = view;
  popt.model.offscreen_width = w, popt.model.offscreen_height = h;
  popt.model.com_height = opt.lip.H;
  if (!a.png.empty()) {
    render::OffscreenContext gl(w, h);
    render::SceneModel model(scene, &corridor, popt.model);
    render::FrameRenderer renderer(model, w, h);
    const double t = a.png_at >= 0 ? a.png_at : render::planDuration(plan, opt.lip);
    render::writePng(renderer.render(render::lipSnapshot(scene, corridor, plan, opt, t), view), a.png);
  }
  render::LipVideoTimes video;
  if (!a.video.empty()) {
    Progress progress(a.quiet);
    video = render::writeLipVideo(scene, corridor, plan, opt, a.video, a.fps, popt, &progress);
    progress.finish();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  std::vector<double> ms;
  for (const PlanStep& s : plan.steps) ms.push_back(s.solve_ms);
  if (!a.quiet)
    std::printf("%s: %s, %zu steps, %.2f m, solve p50 %.3f ms p99 %.3f ms; %d frames, per frame %.1f ms render + "
                "read-back (%d render threads) and %.1f ms encode, wall %.1f s%s%s\n",
                scene.name.c_str(), toString(plan.status), plan.steps.size(), plan.distance, quantile(ms, 0.5),
                quantile(ms, 0.99), video.frames, video.render_ms, a.jobs, video.encode_ms, wall,
                plan.reason.empty() ? "" : "; ", plan.reason.c_str());
  return static_cast<int>(plan.status == PlanStatus::Reached ? kOk : kNoResult);
}

}  // namespace

Runner addRun(CLI::App& cmd) {
  auto args = std::make_shared<Args>();
  cmd.add_option("scene", args->scene, "scene file (sc-scene/1)")->required();
  cmd.add_option("--video", args->video, "output MP4 (H.264, yuv420p)")->check(writableOutput());
  cmd.add_option("--fps", args->fps, "frames per second")->check(CLI::Range(1, 120));
  addSizeOption(cmd, args->size, "frame");
  cmd.add_option("--camera", args->camera, "top | follow | track (from above, following the robot, 20 m high)");
  addSolverOption(cmd, args->solver);
  cmd.add_option("--png-at", args->png_at, "also write the frame at this time (s) ...");
  cmd.add_option("--png", args->png, "... to this PNG")->check(writableOutput());
  addSeedOption(cmd, args->seed);
  addSeedPathOption(cmd, args->seed_path);
  addQuietFlag(cmd, args->quiet);
  cmd.add_option("--robot", args->robot,
                 "digit (Digit in MuJoCo, OSC-QP; the default) | lip (the LIP plan; the default with --plan)");
  cmd.add_option("-o,--report", args->report, "digit: report JSON (sc-run-report/1)")->check(writableOutput());
  cmd.add_option("--plots", args->plots, "digit: PREFIX_tracking.png, PREFIX_paths.png, PREFIX_trace.csv")
      ->check(writableOutput("_trace.csv"));
  addDigitModelOption(cmd, args->model);
  addSafetyMarginOption(cmd, args->safety_margin, "Digit: ");
  addReplanFlag(cmd, args->replan, "the COM leaves the current polytope (Digit)");
  cmd.add_flag("--fixed-step-timing", args->fixed_step_timing,
               "Digit: every step lasts T, as in the paper (no step-timing adaptation)");
  addSafetyOptions(cmd, args->safety);
  cmd.add_option("--corridor-method", args->corridor_method, "iris (Algorithm 1, default) | liu (Liu et al. 2017)");
  cmd.add_option("--plan", args->plan, "lip: replay this plan file (sc-plan/1, from stride plan -o), no planning");
  addJobsOption(cmd, args->jobs, "render threads of --video, each with its own OpenGL context (the video does not "
                "depend on it)");
  addGlOption(cmd, args->gl);
  return [args]() {
    Scene scene = loadScene(args->scene);
    auto [w, h] = parseSize(args->size);
    render::ViewOptions view;
    view.camera = parseCameraOption(args->camera);
    view.chart = true;  // tracking-error strip chart
    SequentialMpcOptions opt;
    opt.solver = parseSolverOption(args->solver);
    const bool digit = digitRobot(*args);
    const CorridorMethod method = args->corridor_method == "liu" ? CorridorMethod::Liu : CorridorMethod::Iris;
    CorridorPipelineOptions pipeline = corridorPipelineOptions(args->seed, args->seed_path, method);
    if (digit) pipeline.safety_margin = args->safety_margin;
    std::optional<PlanFile> replay;
    std::optional<CorridorPipelineResult> cres;
    if (!args->plan.empty()) {
      replay = loadPlanFor(scene, args->plan);
      opt = replay->options;
    } else {
      applySafetyOptions(args->safety, opt);
      opt.pipeline = pipeline;
      cres = corridorOrReport(scene, args->scene, pipeline);
      if (!cres) return static_cast<int>(kNoResult);
    }
    const Corridor& corridor = replay ? replay->corridor : cres->corridor.corridor;
    if (!args->video.empty() || !args->png.empty()) chooseGlOption(args->gl, args->quiet);
    if (!digit) return runLip(scene, corridor, opt, replay, view, *args);
    DigitRunArgs d;
    d.scene_path = args->scene, d.video = args->video, d.report = args->report, d.plots = args->plots;
    d.model = args->model, d.width = w, d.height = h, d.fps = args->fps, d.view = view, d.quiet = args->quiet;
    d.jobs = args->jobs;
    d.fixed_step_timing = args->fixed_step_timing;
    d.safety = args->safety;
    d.replan = args->replan, d.pipeline = pipeline;
    return runDigitScene(scene, corridor, d);
  };
}

}  // namespace stride::app
