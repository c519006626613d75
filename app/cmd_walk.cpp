// stride walk [--cmd forward:0.3|turn:0.3|arc:0.3,0.2] [--duration S] [--video walk.mp4] [-o report.json] [--gl G]
// Digit walks from standing under the weighted OSC-QP, with footsteps from the velocity-command LIP MPC (no map),
// then stops and settles; MuJoCo at 2 kHz, QP at 400 Hz, MPC at 15 Hz by default (paper Sec. IV-V).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli_common.h"
#include "app/commands.h"
#include "app/shared_options.h"
#include "control/sim/digit_simulation.h"
#include "loop/run_report.h"
#include "planner/core/atomic_file.h"
#include "planner/core/progress.h"
#include "planner/core/stats.h"
#include "planner/mpc/velocity_command.h"
#include "render/digit_snapshot.h"
#include "render/offscreen_context.h"
#include "render/video_encoder.h"
#include "render/view.h"

namespace stride::app {
namespace {

/// A scene with no obstacles around the commanded path, for the renderer's ground and camera.
Scene walkScene(const VelocityCommand& cmd, double duration) {
  Scene s;
  s.name = "walk";
  Box2 box{{-1, -1}, {1, 1}};
  for (double t = 0; t <= duration; t += 0.5) {
    const Eigen::Vector3d p = carrotAt(cmd, Eigen::Vector3d::Zero(), t);
    box.min = Vec2(std::min(box.min.x(), p.x() - 1.5), std::min(box.min.y(), p.y() - 1.5));
    box.max = Vec2(std::max(box.max.x(), p.x() + 1.5), std::max(box.max.y(), p.y() + 1.5));
  }
  s.workspace = box;
  s.start = Vec2(0, 0);
  const Eigen::Vector3d end = carrotAt(cmd, Eigen::Vector3d::Zero(), duration + 5);
  s.goal = Vec2(end.x(), end.y());
  return s;
}

struct Args {
  std::string command = "forward:0.3", video, png, report, model, size = "1280x720", solver = "fast";
  std::string gl = "auto";
  double duration = 30, qp_rate = 400, mpc_rate = 15, settle = 3.0, png_at = -1;
  int fps = 30;
  bool quiet = false;
};

/// The footstep source of the walk: the LIP MPC tracking the velocity command (planner/mpc/velocity_command.h).
control::FootstepSource walkFootsteps(const VelocityCommand& vc, const Args& a, const LipParams& lip) {
  FootstepMpcOptions fo = walkFootstepOptions(vc);
  fo.lip = lip;
  fo.solver = parseSolverOption(a.solver);
  auto mpc = std::make_shared<VelocityCommandMpc>(vc, Eigen::Vector3d::Zero(), fo);
  return [mpc](const LipState& x, Foot f, int step, double t_init, double* ms) -> std::optional<Eigen::Vector3d> {
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = mpc->plan(x, f, step, t_init);
    *ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (!r) return std::nullopt;
    return r->landing;
  };
}

/// --video and --png through the one render path (the follow camera; the Digit model replaces the LIP marker).
class WalkFrames {
 public:
  WalkFrames(const Args& a, const Scene& scene, const control::DigitModel& model) : a_(a), png_at_(a.png_at) {
    view_.camera = render::CameraPreset::Follow;
    view_.chart = true;
    if (a.video.empty() && a.png.empty()) return;
    const auto [w, h] = parseSize(a.size);
    chooseGlOption(a.gl, a.quiet);
    gl_ = std::make_unique<render::OffscreenContext>(w, h);
    render::SceneModelOptions mopt;
    mopt.offscreen_width = w, mopt.offscreen_height = h;
    scene_model_ = std::make_unique<render::SceneModel>(scene, nullptr, mopt);
    renderer_ = std::make_unique<render::FrameRenderer>(*scene_model_, w, h);
    renderer_->setRobotModel(model.model());
    if (a.video.empty()) return;
    render::VideoOptions vopt;
    vopt.fps = a.fps;
    encoder_ = std::make_unique<render::VideoEncoder>(a.video, w, h, vopt);
  }
  /// After a physics step: a video frame when one is due, the PNG at --png-at.
  void add(const control::DigitSimulation& sim) {
    if (encoder_ && sim.time() >= next_frame_) {
      const auto r0 = std::chrono::steady_clock::now();
      encoder_->addFrame(renderer_->render(render::digitSnapshot(sim, "walk " + a_.command), view_));
      seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - r0).count();
      next_frame_ += 1.0 / a_.fps;
    }
    if (!a_.png.empty() && png_at_ >= 0 && sim.time() >= png_at_) {
      render::writePng(renderer_->render(render::digitSnapshot(sim, "walk " + a_.command), view_), a_.png);
      png_at_ = -1;
    }
  }
  void finish() {
    if (encoder_) encoder_->finish();
  }
  double seconds() const { return seconds_; }  ///< wall time spent on video frames

 private:
  const Args& a_;
  double png_at_, next_frame_ = 0, seconds_ = 0;
  render::ViewOptions view_;
  std::unique_ptr<render::OffscreenContext> gl_;
  std::unique_ptr<render::SceneModel> scene_model_;
  std::unique_ptr<render::FrameRenderer> renderer_;
  std::unique_ptr<render::VideoEncoder> encoder_;
};

struct WalkOutcome {
  double distance = 0, path = 0, fall_time = -1;
  double wall = 0;  ///< s, video frames excluded
};

/// Stands, walks `duration`, asks for the stop and simulates `settle` more (or until a fall).
WalkOutcome simulateWalk(control::DigitSimulation& sim, const Args& a, const control::DigitSimOptions& so,
                         WalkFrames& frames) {
  const double stand = so.stand_time;
  const double t_stop = stand + a.duration, t_end = t_stop + a.settle;
  const double dt = sim.model().model()->opt.timestep;
  Progress progress("walk: sim steps", static_cast<size_t>(std::ceil(t_end / dt)), a.quiet);
  const auto wall0 = std::chrono::steady_clock::now();
  WalkOutcome out;
  bool stop_requested = false;
  Eigen::Vector3d start_com = Eigen::Vector3d::Zero(), last_com = Eigen::Vector3d::Zero();
  while (sim.time() < t_end) {
    sim.step();
    progress.advance();
    const Eigen::Vector3d com = sim.lastTick().com;
    if (sim.time() <= stand) start_com = last_com = com;
    out.path += (com - last_com).head<2>().norm();
    last_com = com;
    if (!stop_requested && sim.time() >= t_stop) {
      sim.requestStop();
      stop_requested = true;
    }
    frames.add(sim);
    if (sim.fell()) {
      out.fall_time = sim.time();
      break;
    }
  }
  progress.finish();
  frames.finish();
  out.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count() - frames.seconds();
  out.distance = (last_com - start_com).head<2>().norm();
  return out;
}

/// The report (sc-walk-report/1).
nlohmann::json walkReport(const control::DigitSimulation& sim, const Args& a, const control::DigitSimOptions& so,
                          const WalkOutcome& w) {
  const control::DigitRunMetrics& m = sim.metrics();
  const mjModel* mm = sim.model().model();
  nlohmann::json rep;
  rep["format"] = "sc-walk-report/1";
  rep["command"] = a.command;
  rep["model"] = sim.model().source();
  rep["fell"] = sim.fell();
  rep["fall_time"] = w.fall_time;
  rep["stood_at_end"] = !sim.fell() && sim.controller().phase() == control::GaitPhase::Stand;
  rep["simulated_time"] = sim.time();
  rep["steps"] = sim.controller().steps();
  rep["distance"] = w.distance;
  rep["path_length"] = w.path;
  loop::addRunMetrics(rep, m);
  nlohmann::json sat = nlohmann::json::object();
  for (int k = 0; k < mm->nu; ++k)
    if (m.saturated_per_motor[k] > 0) sat[control::digit::motorName(k)] = m.saturated_per_motor[k];
  rep["torque_saturation_per_motor"] = sat;
  rep["mpc_failures"] = m.mpc_failures;
  rep["real_time_factor"] = w.wall > 0 ? sim.time() / w.wall : 0;
  rep["rates_hz"] = {{"sim", 1.0 / mm->opt.timestep}, {"qp", so.qp_rate}, {"mpc", so.mpc_rate}};
  return rep;
}

}  // namespace

Runner addWalk(CLI::App& cmd) {
  auto args = std::make_shared<Args>();
  cmd.add_option("--cmd", args->command, "forward:V | turn:W | arc:V,W (m/s, rad/s)");
  cmd.add_option("--duration", args->duration, "s of walking (after 0.5 s of standing), then stop")
      ->check(CLI::Range(0.0, 3600.0));
  cmd.add_option("--video", args->video, "output MP4 (H.264), follow camera")->check(writableOutput());
  cmd.add_option("--png-at", args->png_at, "also write the frame at this simulated time (s) ...");
  cmd.add_option("--png", args->png, "... to this PNG")->check(writableOutput());
  cmd.add_option("--fps", args->fps, "video frames per second")->check(CLI::Range(1, 120));
  addSizeOption(cmd, args->size, "video frame");
  cmd.add_option("-o,--report", args->report, "report JSON (sc-walk-report/1)")->check(writableOutput());
  addDigitModelOption(cmd, args->model);
  cmd.add_option("--qp-rate", args->qp_rate, "OSC-QP rate, Hz")->check(CLI::Range(50.0, 2000.0));
  cmd.add_option("--mpc-rate", args->mpc_rate, "MPC re-solves per second within a step, Hz")
      ->check(CLI::Range(1.0, 400.0));
  addSolverOption(cmd, args->solver);
  cmd.add_option("--settle", args->settle,
                 "s simulated after the stop request: up to one step, then the stop's two legs of 1 s each")
      ->check(CLI::Range(0.0, 60.0));
  addQuietFlag(cmd, args->quiet);
  addGlOption(cmd, args->gl);
  return [args]() {
    const VelocityCommand vc = parseVelocityCommand(args->command);
    if (args->png.empty() != (args->png_at < 0)) throw InputError("", "--png", "--png and --png-at go together");
    parseSize(args->size);
    const control::DigitModel model =
        control::loadDigitModel(args->model.empty() ? control::defaultDigitModelPath() : args->model);
    control::WalkingParams walking;
    control::DigitSimOptions so;
    so.qp_rate = args->qp_rate;
    so.mpc_rate = args->mpc_rate;
    control::DigitSimulation sim(model, walking, so, walkFootsteps(vc, *args, walking.lip));
    WalkFrames frames(*args, walkScene(vc, args->duration), model);
    const WalkOutcome w = simulateWalk(sim, *args, so, frames);
    const nlohmann::json rep = walkReport(sim, *args, so, w);
    if (!args->report.empty()) writeFileAtomic(args->report, rep.dump(2) + "\n");
    const control::DigitRunMetrics& m = sim.metrics();
    if (!args->quiet)
      std::printf("walk %s: %s after %.2f s, %d steps, %.2f m; tracking error max %.1f mm rms %.1f mm; QP p50 %.0f us "
                  "p99 %.0f us; MPC p50 %.2f ms; %.2fx real time\n",
                  args->command.c_str(), sim.fell() ? "FELL" : "no fall", sim.time(), sim.controller().steps(),
                  w.distance, 1000 * m.max_error, 1000 * m.rmsError(), quantile(m.qp_us, 0.5),
                  quantile(m.qp_us, 0.99), quantile(m.mpc_ms, 0.5), rep["real_time_factor"].get<double>());
    return static_cast<int>(sim.fell() ? kNoResult : kOk);
  };
}

}  // namespace stride::app
