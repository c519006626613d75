#include "app/gui/digit_run.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "app/gui/overlay_style.h"
#include "loop/run_report.h"
#include "planner/core/atomic_file.h"

namespace stride::app::gui {
namespace {

const char* outcomeName(const DigitOutcome& o) { return o.failed ? "failed" : loop::toString(o.outcome); }

ImVec4 outcomeColor(const std::optional<DigitOutcome>& o) {
  if (!o) return ImVec4(0.9f, 0.9f, 0.9f, 1);  // running
  return !o->failed && o->outcome == loop::RunOutcome::Reached ? ImVec4(0.3f, 0.9f, 0.3f, 1)
                                                                   : ImVec4(1.0f, 0.35f, 0.3f, 1);
}

/// The push of horizontal force `f` (N) as an arrow from the COM at the torso's height: shaft and head, 0.03 m per N.
render::OverlayPolyline pushArrow(const Vec2& com, const Vec2& f) {
  const Vec2 tip = com + 0.03 * f, dir = f.normalized(), side(-dir.y(), dir.x());
  const double head = std::min(0.25, 0.4 * (tip - com).norm());
  render::OverlayPolyline pl =
      outline({com, tip, tip - head * dir + 0.5 * head * side, tip, tip - head * dir - 0.5 * head * side},
              {0.95f, 0.2f, 0.15f, 1.0f}, "push");
  pl.closed = false;
  pl.width = 0.04;
  pl.z = 1.2;  // above the torso
  return pl;
}

}  // namespace

Eigen::Vector3d DigitRunController::dragForce(const Vec2& drag) {
  Vec2 f = kPushNewtonsPerMetre * drag;
  if (f.norm() > kMaxDragForce) f *= kMaxDragForce / f.norm();
  return Eigen::Vector3d(f.x(), f.y(), 0);
}

void DigitRunController::push(const Eigen::Vector3d& force, double duration) {
  loop::Push p;
  p.force = force, p.duration = duration;
  player_.push(p);
  char buf[160];
  std::snprintf(buf, sizeof buf, "push (%.1f, %.1f, %.1f) N for %.2f s from t = %.3f s", force.x(), force.y(),
                force.z(), duration, frame_.t);
  status_ = buf;
}

bool DigitRunController::saveReport(const std::string& path, const std::string& scene_path) {
  const std::shared_ptr<const loop::CorridorRunResult> r = player_.result();
  if (!r) {
    status_ = "no report: the Digit run has not ended (or failed to run)";
    return false;
  }
  const double wall = frame_.real_time_factor > 0 ? r->time / frame_.real_time_factor : 0;
  try {
    writeFileAtomic(path, loop::runReport(*r, player_.options(), scene_path, wall).dump(2) + "\n");
  } catch (const std::exception& e) {
    status_ = std::string("report not saved: ") + e.what();
    return false;
  }
  status_ = "saved the Digit run's report (" + std::string(loop::toString(r->outcome)) + ", " +
            std::to_string(r->pushes.size()) + " pushes) to " + path;
  return true;
}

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

render::FrameSnapshot DigitRunController::snapshot(const Scene& scene, const std::optional<Vec2>& drag) const {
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
  for (const loop::Push& p : frame_.pushes)
    if (frame_.t >= p.t && frame_.t < p.t + p.duration && p.force.head<2>().norm() > 1e-9)
      snap.polylines.push_back(pushArrow(snap.com, p.force.head<2>()));
  if (drag && drag->norm() > 1e-9) snap.polylines.push_back(pushArrow(snap.com, dragForce(*drag).head<2>()));
  return snap;
}

bool DigitRunController::panel(bool& shown, const std::string& scene_path) {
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
  ImGui::InputScalarN("push (N)", ImGuiDataType_Double, push_force_.data(), 3, nullptr, nullptr, "%.0f");
  ImGui::InputDouble("push for (s)", &push_duration_, 0.05, 0.1, "%.2f");
  push_duration_ = std::clamp(push_duration_, 0.001, 10.0);
  ImGui::BeginDisabled(o.has_value());
  if (ImGui::Button("Push##digit")) push(push_force_, push_duration_);
  ImGui::EndDisabled();
  if (!f.pushes.empty()) ImGui::Text("%zu pushes", f.pushes.size());
  if (o) {
    char file[512];
    std::snprintf(file, sizeof file, "%s", report_path_.c_str());
    if (ImGui::InputText("report", file, sizeof file)) report_path_ = file;
    if (ImGui::Button("Save report##digit")) saveReport(report_path_, scene_path);
  }
  return reset;
}

}  // namespace stride::app::gui
