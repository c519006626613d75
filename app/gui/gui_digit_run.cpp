// The Digit run of `stride gui`: started on the corridor (built with the safety margin), simulated by
// DigitPlayer on its worker thread, drawn from its latest frame through the same FrameRenderer (the Digit model
// posed by the frame's qpos), controlled from the run panel.
#include <imgui.h>

#include <cstdio>

#include "app/gui/gui_app.h"
#include "app/gui/run_edit.h"

namespace stride::app::gui {
namespace {

const char* outcomeName(const DigitOutcome& o) { return o.failed ? "failed" : loop::toString(o.outcome); }

ImVec4 outcomeColor(const std::optional<DigitOutcome>& o) {
  if (!o) return ImVec4(0.9f, 0.9f, 0.9f, 1);  // running
  return !o->failed && o->outcome == loop::RunOutcome::Reached ? ImVec4(0.3f, 0.9f, 0.3f, 1)
                                                                   : ImVec4(1.0f, 0.35f, 0.3f, 1);
}

}  // namespace

void GuiApp::setRobot(Robot robot) {
  if (robot == robot_) return;
  robot_ = robot;
  player_.clear();
  digit_.stop();
  if (mode_ == ViewMode::Run) mode_ = ViewMode::Edit;
}

void GuiApp::startDigitRun(bool paused) {
  player_.clear();
  digit_.stop();
  digit_outcome_shown_ = false;
  if (!corridorCurrent()) buildCorridor();
  if (!stepper_.ok()) {
    status_ = "cannot run Digit: no corridor (" + stepper_.reason() + ")";
    return;
  }
  if (!digit_model_) {
    try {
      digit_model_ = std::make_unique<control::DigitModel>(control::loadDigitModel(control::defaultDigitModelPath()));
    } catch (const std::exception& e) {
      status_ = std::string("cannot run Digit: ") + e.what();
      return;
    }
  }
  loop::CorridorRunOptions options = digit_options_;
  options.mpc = loop::digitCorridorMpcOptions();
  options.mpc.solver = solver_index_ == 0 ? SolverKind::Fast : SolverKind::Ipopt;
  options.mpc.pipeline = corridorOptions();  // edits re-plan with the options of the first corridor
  digit_.start(*digit_model_, doc_.scene(), stepper_.corridor(), options, paused);
  digit_frame_ = {};
  digit_replans_awaited_ = 0;
  mode_ = ViewMode::Run;
  status_ = "Digit run: walking the corridor of " + std::to_string(stepper_.corridor().size()) +
            " polytopes (MuJoCo on a worker thread)";
}

void GuiApp::digitSceneEdited(const Scene& before, const std::string& what) {
  const RunEdit effect = runEditOf(before, doc_.scene());
  switch (effect.effect) {
    case RunEditEffect::Replan: {
      digit_.edit(doc_.scene());
      digit_replans_awaited_ = digit_frame_.replans.size() + 1;
      stepper_.clear();  // its corridor is of the scene before the edit; the run's frames carry the new one
      mode_ = ViewMode::Run;
      clampSelection();
      replan_edit_ = what;
      char buf[96];
      std::snprintf(buf, sizeof buf, "; re-planning the Digit run from its COM (%.2f, %.2f) at t = %.2f s ...",
                    digit_frame_.frame.com.x(), digit_frame_.frame.com.y(), digit_frame_.t);
      status_ = what + buf;
      break;
    }
    case RunEditEffect::Restart:
      sceneChanged();
      startDigitRun(false);
      status_ = what + "; the start moved: the Digit run restarts from the new start at t = 0";
      break;
    case RunEditEffect::Stop:
      sceneChanged();
      status_ = what + "; the Digit run stopped: " + effect.what +
                " (a run re-plans for edits of the obstacles and the goal)";
      break;
  }
}

bool GuiApp::digitReplanPending() const {
  return digit_.active() && !digit_.outcome() && digit_frame_.replans.size() < digit_replans_awaited_;
}

void GuiApp::digitReplanned() {
  const ReplanEvent& e = digit_frame_.replans.back();
  char buf[160];
  std::snprintf(buf, sizeof buf, " from (%.2f, %.2f) at t = %.2f s (%s, %.0f ms): ", e.from.x(), e.from.y(), e.t,
                e.cause.c_str(), e.ms);
  const std::string head = e.cause == "scene changed" ? replan_edit_ + "; Digit run re-planned" : "Digit run re-planned";
  if (e.kind == ReplanKind::Failed)
    status_ = head + buf + "failed (" + e.reason + "); the corridor in force stays";
  else
    status_ = head + buf + std::string(toString(e.kind)) + ", corridor of " + std::to_string(e.polytopes) +
              " polytopes; the run continues";
}

std::string GuiApp::digitLine() const {
  const DigitFrame& f = digit_frame_;
  double max_error = 0;
  for (float e : f.error) max_error = std::max(max_error, static_cast<double>(e));
  const double torso_z = f.frame.robot_qpos.empty() ? 0 : f.frame.robot_qpos[digit_model_->index().base_qpos + 2];
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "t = %.3f s, %d steps, MPC(%d), %s, torso at %.2f m, tracking error %.1f mm (max %.1f mm), "
                "%.2fx real time",
                f.t, f.steps, f.mpc_index, f.phase.c_str(), torso_z, 1000 * f.tracking_error, 1000 * max_error,
                f.real_time_factor);
  std::string line = buf;
  if (!f.replans.empty()) line += ", " + std::to_string(f.replans.size()) + " re-plans";
  if (const std::optional<DigitOutcome> o = digit_.outcome()) {
    std::snprintf(buf, sizeof buf, "; outcome %s at t = %.3f s after %d steps", outcomeName(*o), o->time, o->steps);
    line += buf;
    if (!o->reason.empty()) line += ": " + o->reason;
  } else {
    line += digit_.playing() ? "; running" : "; paused";
  }
  return line;
}

render::FrameSnapshot GuiApp::digitRunSnapshot() const {
  render::FrameSnapshot snap = digit_frame_.frame;
  if (snap.robot_qpos.empty()) {  // before the worker's first frame
    snap.com = doc_.scene().start;
    snap.hud_left = {"Digit"};
    snap.hud_right = {"starting ..."};
    return snap;
  }
  render::OverlayDisc disc;  // the robot's disc around the COM, as `stride run` draws it
  disc.center = snap.com, disc.radius = doc_.scene().robot_radius, disc.flat = true, disc.z = 0.015;
  disc.rgba = {0.1f, 0.3f, 0.9f, 0.25f};
  disc.tag = "robot-disc";
  snap.discs.push_back(disc);
  return snap;
}

void GuiApp::digitRunPanel() {
  if (ImGui::InputDouble("safety margin (m)", &digit_safety_margin_, 0.01, 0.05, "%.3f"))
    digit_safety_margin_ = std::clamp(digit_safety_margin_, 0.0, 0.999);
  if (!digit_.active()) return;
  const bool playing = digit_.playing();
  if (ImGui::Button(playing ? "Pause##digit" : "Play##digit")) {
    mode_ = ViewMode::Run;
    if (playing) digit_.pause();
    else digit_.play();
  }
  ImGui::SameLine();
  if (ImGui::Button("Step##digit")) digit_.runFor(digit_options_.walking.lip.T), mode_ = ViewMode::Run;
  ImGui::SameLine();
  if (ImGui::Button("Reset##digit")) startDigitRun(true);
  float speed = static_cast<float>(digit_.speed());
  bool max = digit_.maxSpeed();
  ImGui::BeginDisabled(max);
  if (ImGui::SliderFloat("speed##digit", &speed, 0.1f, 10.0f, "%.1fx", ImGuiSliderFlags_Logarithmic))
    digit_.setSpeed(speed, max);
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Checkbox("max", &max)) digit_.setSpeed(speed, max);
  const std::optional<DigitOutcome> o = digit_.outcome();
  ImGui::TextColored(outcomeColor(o), "STATUS: %s", o ? outcomeName(*o) : playing ? "walking" : "paused");
  if (o && !o->reason.empty()) ImGui::TextWrapped("%s", o->reason.c_str());
  const DigitFrame& f = digit_frame_;
  ImGui::Text("t = %.2f s, %d steps, MPC(%d), %s", f.t, f.steps, f.mpc_index, f.phase.c_str());
  ImGui::Text("tracking error %.1f mm; %.2fx real time", 1000 * f.tracking_error, f.real_time_factor);
  if (!f.solve_ms.empty()) ImGui::Text("MPC solves: %zu, the last %.2f ms", f.solve_ms.size(), f.solve_ms.back());
}

}  // namespace stride::app::gui
