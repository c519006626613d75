#include "app/gui/digit_run.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace stride::app::gui {
namespace {

const char* outcomeName(const DigitOutcome& o) { return o.failed ? "failed" : loop::toString(o.outcome); }

ImVec4 outcomeColor(const std::optional<DigitOutcome>& o) {
  if (!o) return ImVec4(0.9f, 0.9f, 0.9f, 1);  // running
  return !o->failed && o->outcome == loop::RunOutcome::Reached ? ImVec4(0.3f, 0.9f, 0.3f, 1)
                                                                   : ImVec4(1.0f, 0.35f, 0.3f, 1);
}

}  // namespace

bool DigitRunController::start(const Scene& scene, const Corridor& corridor, const CorridorPipelineOptions& pipeline,
                               SolverKind solver, bool paused) {
  player_.stop();
  outcome_shown_ = false;
  if (!model_) {
    try {
      model_ = std::make_unique<control::DigitModel>(control::loadDigitModel(control::defaultDigitModelPath()));
    } catch (const std::exception& e) {
      status_ = std::string("cannot run Digit: ") + e.what();
      return false;
    }
  }
  loop::CorridorRunOptions options = options_;
  options.mpc = loop::digitCorridorMpcOptions();
  options.mpc.solver = solver;
  options.mpc.pipeline = pipeline;  // edits re-plan with the options of the first corridor
  player_.start(*model_, scene, corridor, options, paused);
  frame_ = {};
  replans_awaited_ = 0;
  status_ = "Digit run: walking the corridor of " + std::to_string(corridor.size()) +
            " polytopes (MuJoCo on a worker thread)";
  return true;
}

void DigitRunController::poll() {
  if (!player_.active()) return;
  const size_t replans = frame_.replans.size();
  frame_ = player_.frame();
  if (frame_.replans.size() > replans) replanned();
  if (!outcome_shown_ && player_.outcome()) {
    status_ = "Digit run: " + line();
    outcome_shown_ = true;
  }
}

void DigitRunController::replan(const Scene& scene, const std::string& what) {
  player_.edit(scene);
  replans_awaited_ = frame_.replans.size() + 1;
  replan_edit_ = what;
  char buf[96];
  std::snprintf(buf, sizeof buf, "; re-planning the Digit run from its COM (%.2f, %.2f) at t = %.2f s ...",
                frame_.frame.com.x(), frame_.frame.com.y(), frame_.t);
  status_ = what + buf;
}

bool DigitRunController::replanPending() const {
  return player_.active() && !player_.outcome() && frame_.replans.size() < replans_awaited_;
}

void DigitRunController::replanned() {
  const ReplanEvent& e = frame_.replans.back();
  char buf[160];
  std::snprintf(buf, sizeof buf, " from (%.2f, %.2f) at t = %.2f s (%s, %.0f ms): ", e.from.x(), e.from.y(), e.t,
                e.cause.c_str(), e.ms);
  const std::string head =
      e.cause == "scene changed" ? replan_edit_ + "; Digit run re-planned" : "Digit run re-planned";
  if (e.kind == ReplanKind::Failed)
    status_ = head + buf + "failed (" + e.reason + "); the corridor in force stays";
  else
    status_ = head + buf + std::string(toString(e.kind)) + ", corridor of " + std::to_string(e.polytopes) +
              " polytopes; the run continues";
}

std::string DigitRunController::line() const {
  const DigitFrame& f = frame_;
  double max_error = 0;
  for (float e : f.error) max_error = std::max(max_error, static_cast<double>(e));
  const double torso_z = f.frame.robot_qpos.empty() ? 0 : f.frame.robot_qpos[model_->index().base_qpos + 2];
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "t = %.3f s, %d steps, MPC(%d), %s, torso at %.2f m, tracking error %.1f mm (max %.1f mm), "
                "%.2fx real time",
                f.t, f.steps, f.mpc_index, f.phase.c_str(), torso_z, 1000 * f.tracking_error, 1000 * max_error,
                f.real_time_factor);
  std::string line = buf;
  if (!f.replans.empty()) line += ", " + std::to_string(f.replans.size()) + " re-plans";
  if (const std::optional<DigitOutcome> o = player_.outcome()) {
    std::snprintf(buf, sizeof buf, "; outcome %s at t = %.3f s after %d steps", outcomeName(*o), o->time, o->steps);
    line += buf;
    if (!o->reason.empty()) line += ": " + o->reason;
  } else {
    line += player_.playing() ? "; running" : "; paused";
  }
  return line;
}

render::FrameSnapshot DigitRunController::snapshot(const Scene& scene) const {
  render::FrameSnapshot snap = frame_.frame;
  if (snap.robot_qpos.empty()) {  // before the worker's first frame
    snap.com = scene.start;
    snap.hud_left = {"Digit"};
    snap.hud_right = {"starting ..."};
    return snap;
  }
  render::OverlayDisc disc;  // the robot's disc around the COM, as `stride run` draws it
  disc.center = snap.com, disc.radius = scene.robot_radius, disc.flat = true, disc.z = 0.015;
  disc.rgba = {0.1f, 0.3f, 0.9f, 0.25f};
  disc.tag = "robot-disc";
  snap.discs.push_back(disc);
  return snap;
}

bool DigitRunController::panel(bool& shown) {
  if (ImGui::InputDouble("safety margin (m)", &safety_margin_, 0.01, 0.05, "%.3f"))
    safety_margin_ = std::clamp(safety_margin_, 0.0, 0.999);
  if (!player_.active()) return false;
  const bool playing = player_.playing();
  if (ImGui::Button(playing ? "Pause##digit" : "Play##digit")) {
    shown = true;
    if (playing) player_.pause();
    else player_.play();
  }
  ImGui::SameLine();
  if (ImGui::Button("Step##digit")) player_.runFor(stepDuration()), shown = true;
  ImGui::SameLine();
  const bool reset = ImGui::Button("Reset##digit");
  float speed = static_cast<float>(player_.speed());
  bool max = player_.maxSpeed();
  ImGui::BeginDisabled(max);
  if (ImGui::SliderFloat("speed##digit", &speed, 0.1f, 10.0f, "%.1fx", ImGuiSliderFlags_Logarithmic))
    player_.setSpeed(speed, max);
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Checkbox("max", &max)) player_.setSpeed(speed, max);
  const std::optional<DigitOutcome> o = player_.outcome();
  ImGui::TextColored(outcomeColor(o), "STATUS: %s", o ? outcomeName(*o) : playing ? "walking" : "paused");
  if (o && !o->reason.empty()) ImGui::TextWrapped("%s", o->reason.c_str());
  const DigitFrame& f = frame_;
  ImGui::Text("t = %.2f s, %d steps, MPC(%d), %s", f.t, f.steps, f.mpc_index, f.phase.c_str());
  ImGui::Text("tracking error %.1f mm; %.2fx real time", 1000 * f.tracking_error, f.real_time_factor);
  if (!f.solve_ms.empty()) ImGui::Text("MPC solves: %zu, the last %.2f ms", f.solve_ms.size(), f.solve_ms.back());
  return reset;
}

}  // namespace stride::app::gui
