#include "app/gui/gui_app.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "app/gui/overlay_style.h"
#include "app/gui/run_edit.h"
#include "app/gui/view_camera.h"
#include "render/image.h"

namespace stride::app::gui {
namespace {

/// Frames drawn before a screenshot may be taken (ImGui lays its windows out over the first frames).
constexpr int kWarmupFrames = 3;
/// While Digit simulates, frames are drawn at most this often: the software renderer would take the worker's CPU.
constexpr std::chrono::milliseconds kDigitFramePeriod{33};
/// The MuJoCo offscreen buffer is unused by the window view; keep it small.
constexpr int kOffscreenW = 320, kOffscreenH = 180;

}  // namespace

GuiApp::GuiApp(const GuiOptions& options) : options_(options), script_(*this, options.script) {
  if (!options.scene.empty()) {
    doc_.open(options.scene);
    files_.remember(options.scene);
  }
  if (!glfwInit()) throw std::runtime_error("GLFW: cannot initialise (is there a display? try xvfb-run)");
  glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, 0);
  window_ = glfwCreateWindow(options.width, options.height, "stride", nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw std::runtime_error("GLFW: cannot open a window with an OpenGL context");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(options.script.empty() ? 1 : 0);  // scripts run as fast as they render
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini next to the user's files
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 0;
  // Opaque panels: the window's framebuffer is only cleared inside the view, so a translucent panel would blend
  // with the previous frames (ghost text, screenshots that depend on the history).
  ImGui::GetStyle().Colors[ImGuiCol_WindowBg].w = 1.0f;
  ImGui::GetStyle().Colors[ImGuiCol_MenuBarBg].w = 1.0f;
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init(nullptr);
}

GuiApp::~GuiApp() {
  renderer_.reset();
  model_.reset();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window_);
  glfwTerminate();
}

int GuiApp::run() {
  while (!quit_ && !files_.quitAnswered()) {
    if (glfwWindowShouldClose(window_)) {
      if (doc_.dirty() && script_.empty() && !files_.quitAsked()) {
        glfwSetWindowShouldClose(window_, GLFW_FALSE);
        files_.askBeforeQuit();
      } else {
        break;
      }
    }
    const auto start = std::chrono::steady_clock::now();
    frame();
    if (digit_.active() && !digit_.player().settled()) std::this_thread::sleep_until(start + kDigitFramePeriod);
  }
  return 0;
}

mjrRect GuiApp::viewport() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return mjrRect{kPanelWidth, 0, std::max(1, w - kPanelWidth), std::max(1, h)};
}

void GuiApp::documentReplaced(bool opened) {
  sceneChanged();
  if (!opened) return;
  sel_.obstacle = sel_.moving = -1;
  preview_t_ = 0;
  view_.orbit.reset();
}

void GuiApp::sceneChanged() {
  stepper_.clear();
  player_.clear();
  digit_.stop();
  mode_ = ViewMode::Edit;
  sel_.clamp(doc_.scene());
}

void GuiApp::sceneEdited(const Scene& before, const std::string& what) {
  if (player_.replanning()) {  // the previous edit's re-plan first: this one continues its result
    player_.wait();
    pollPlayer();
  }
  status_ = what;
  if (digit_.active() && !digit_.player().outcome()) return digitSceneEdited(before, what);
  if (!player_.midRun()) return sceneChanged();
  const RunEdit effect = runEditOf(before, doc_.scene());
  switch (effect.effect) {
    case RunEditEffect::Replan:
      replanRun();
      break;
    case RunEditEffect::Restart:
      sceneChanged();
      startRun();
      status_ = what + "; the start moved: the run restarts from the new start at t = 0 (" + status_ + ")";
      break;
    case RunEditEffect::Stop:
      sceneChanged();
      status_ =
          what + "; the run stopped: " + effect.what + " (a run re-plans for edits of the obstacles and the goal)";
      break;
  }
}

void GuiApp::replanRun() {
  const int k = player_.replan(doc_.scene(), corridorOptions());
  const Vec2 y = outputOf(player_.plan().steps[k].x);
  stepper_.clear();  // its corridor and trace are of the scene before the edit, from the start
  mode_ = ViewMode::Run;
  sel_.clamp(doc_.scene());
  replan_edit_ = status_;
  char buf[128];
  std::snprintf(buf, sizeof buf, "; re-planning the run from (%.2f, %.2f) at step %d ...", y.x(), y.y(), k);
  status_ += buf;
}

void GuiApp::pollPlayer() {
  digit_.poll();
  player_.poll();
  if (const std::optional<ReplanEvent> e = player_.takeReplan()) {
    char at[96];
    std::snprintf(at, sizeof at, "(%.2f, %.2f) at t = %.2f s", e->from.x(), e->from.y(), e->t);
    if (e->kind == ReplanKind::Failed) {
      sceneChanged();
      status_ = replan_edit_ + "; cannot re-plan the run from " + at + ": " + e->reason + "; the run stopped";
    } else {
      const PlanResult& plan = player_.plan();
      status_ = replan_edit_ + "; run re-planned from " + at + ": corridor of " + std::to_string(e->polytopes) +
                " polytopes, " + toString(plan.status) + " after " + std::to_string(plan.steps.size()) + " steps";
    }
  }
  if (player_.ready() && status_.rfind("planning", 0) == 0)
    status_ = std::string("run: ") + toString(player_.plan().status) + " after " +
              std::to_string(player_.plan().steps.size()) + " steps";
  if (!player_.error().empty() && status_.rfind("planning", 0) == 0) status_ = "run failed: " + player_.error();
}

void GuiApp::edit(const EditResult& result, const std::string& what) {
  const Scene before = doc_.scene();
  const std::string note = doc_.apply(result);
  sceneEdited(before, note.empty() ? what : what + ": " + note);
}

void GuiApp::tryEdit(const std::function<EditResult()>& make, const std::string& what) {
  try {
    edit(make(), what);
  } catch (const EditRefused& e) {
    status_ = what + " refused: " + e.what();
  }
}

void GuiApp::undo() {
  const Scene before = doc_.scene();
  doc_.undo();
  sceneEdited(before, "undo");
}

void GuiApp::redo() {
  const Scene before = doc_.scene();
  doc_.redo();
  sceneEdited(before, "redo");
}

CorridorPipelineOptions GuiApp::corridorOptions() const {
  CorridorPipelineOptions o = corridor_options_;
  o.safety_margin = robot_ == Robot::Digit ? digit_.safetyMargin() : 0.0;
  return o;
}

bool GuiApp::corridorCurrent() const {
  return stepper_.built() && stepper_.options().safety_margin == corridorOptions().safety_margin;
}

void GuiApp::buildCorridor() {
  stepper_.build(doc_.scene(), corridorOptions());
  player_.clear();
  digit_.stop();
  mode_ = ViewMode::Corridor;
  const std::string search = toString(corridor_options_.seed_path.method);
  status_ = stepper_.ok() ? "corridor of " + std::to_string(stepper_.corridor().size()) + " polytopes (" + search +
                                " seed path), " + std::to_string(stepper_.events()) + " trace events"
                          : "no corridor: " + stepper_.reason() + " (" + std::to_string(stepper_.events()) +
                                " trace events)";
}

void GuiApp::startRun() {
  if (robot_ == Robot::Digit) return startDigitRun(false);
  if (!corridorCurrent()) buildCorridor();
  if (!stepper_.ok()) {
    status_ = "cannot run: no corridor (" + stepper_.reason() + ")";
    return;
  }
  mpc_options_.solver = solver_index_ == 0 ? SolverKind::Fast : SolverKind::Ipopt;
  player_.start(doc_.scene(), stepper_.corridor(), mpc_options_);
  run_corridor_timing_ = stepper_.result().timing;
  mode_ = ViewMode::Run;
  status_ = "planning the LIP run ...";
}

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
  if (!corridorCurrent()) buildCorridor();
  if (!stepper_.ok()) {
    status_ = "cannot run Digit: no corridor (" + stepper_.reason() + ")";
    return;
  }
  const SolverKind solver = solver_index_ == 0 ? SolverKind::Fast : SolverKind::Ipopt;
  if (digit_.start(doc_.scene(), stepper_.corridor(), corridorOptions(), solver, paused)) mode_ = ViewMode::Run;
}

void GuiApp::digitSceneEdited(const Scene& before, const std::string& what) {
  const RunEdit effect = runEditOf(before, doc_.scene());
  switch (effect.effect) {
    case RunEditEffect::Replan:
      digit_.replan(doc_.scene(), what);
      stepper_.clear();  // its corridor is of the scene before the edit; the run's frames carry the new one
      mode_ = ViewMode::Run;
      sel_.clamp(doc_.scene());
      break;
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

const Corridor* GuiApp::shownCorridor() const {
  if (!show_polytopes_ || mode_ == ViewMode::Corridor) return nullptr;
  if (mode_ == ViewMode::Run && digit_.active() && digit_.frame().corridor) return digit_.frame().corridor.get();
  if (stepper_.built()) return stepper_.ok() ? &stepper_.corridor() : nullptr;
  // a re-planned run (the stepper was cleared); none while it re-plans: the corridor in force is of the old scene
  return player_.ready() && !player_.replanning() ? &player_.corridor() : nullptr;
}

void GuiApp::ensureModel() {
  const Corridor* corridor = shownCorridor();
  const long run_revision = corridor && corridor == &player_.corridor() ? player_.revision() : -1;
  if (!model_ || model_revision_ != doc_.revision() || model_corridor_ != corridor ||
      model_run_revision_ != run_revision)
    rebuildModel(corridor, run_revision);
  const mjModel* robot = mode_ == ViewMode::Run ? digit_.robotModel() : nullptr;
  if (robot != renderer_robot_) renderer_->setRobotModel(robot), renderer_robot_ = robot;
}

void GuiApp::rebuildModel(const Corridor* corridor, long run_revision) {
  renderer_.reset();
  model_.reset();
  render::SceneModelOptions mopt;
  mopt.offscreen_width = kOffscreenW, mopt.offscreen_height = kOffscreenH;
  mopt.com_height = mpc_options_.lip.H;
  model_ = std::make_unique<render::SceneModel>(doc_.scene(), corridor, mopt);
  renderer_ = std::make_unique<render::FrameRenderer>(*model_, kOffscreenW, kOffscreenH);
  renderer_robot_ = nullptr;
  model_revision_ = doc_.revision();
  model_corridor_ = corridor;
  model_run_revision_ = run_revision;
}

render::FrameSnapshot GuiApp::currentSnapshot() {
  render::FrameSnapshot snap;
  const Scene& s = doc_.scene();
  if (mode_ == ViewMode::Corridor && stepper_.built()) {
    snap = stepper_.snapshot();
  } else if (mode_ == ViewMode::Run && (player_.ready() || digit_.active())) {
    const bool pushing = drag_.active && drag_.kind == DragKind::Push;
    snap = digit_.active() ? digit_.snapshot(doc_.scene(), pushing ? std::optional<Vec2>(drag_.to - drag_.from)
                                                                   : std::nullopt)
                           : player_.snapshot();
    if (!show_paths_) snap.executed_path.clear();
    if (!show_footsteps_) snap.footsteps.clear();
    if (!show_predictions_) {
      snap.predicted_path.clear();
      snap.moving_predictions.clear();
    }
  } else {
    snap.com = s.start;
    if (mode_ == ViewMode::Run) {
      snap.hud_left = {"run"};
      snap.hud_right = {player_.error().empty() ? "planning ..." : "failed: " + player_.error()};
    }
  }
  if (mode_ == ViewMode::Corridor) return snap;
  if (mode_ == ViewMode::Edit) snap.t = preview_t_;
  // the selected static obstacle and its drag, in the run view too (an edit there re-plans the run)
  const bool moved = drag_.moved();
  if (sel_.obstacle >= 0 && sel_.obstacle < static_cast<int>(s.static_obstacles.size())) {
    const auto& v = s.static_obstacles[sel_.obstacle].vertices;
    snap.polylines.push_back(outline(v, kSelectedRgba, "selected"));
    for (const Vec2& p : v) snap.discs.push_back({p, 0.08, true, kHandleRgba, 0.83, "vertex"});
    if (moved) {
      std::vector<Vec2> m = v;
      if (drag_.kind == DragKind::Vertex) m[drag_.index] = drag_.to;
      else
        for (Vec2& p : m) p += drag_.to - drag_.from;
      snap.polylines.push_back(outline(m, kDragRgba, "drag"));
    }
  }
  polygons_.overlay(snap, hoverGround());
  if (mode_ == ViewMode::Run) return snap;
  for (int i = 0; i < static_cast<int>(s.moving_obstacles.size()); ++i) {
    std::vector<Vec2> pts;
    for (const PathPoint& pp : s.moving_obstacles[i].path) pts.push_back(pp.p);
    if (i == sel_.moving && moved && drag_.kind == DragKind::PathPoint) pts[drag_.index] = drag_.to;
    if (i == sel_.moving && moved && drag_.kind == DragKind::MovingPath)
      for (Vec2& q : pts) q += drag_.to - drag_.from;
    const bool sel = i == sel_.moving;
    render::OverlayPolyline pl = outline(pts, sel ? kSelectedRgba : kPathRgba, "moving_path");
    pl.closed = false;
    pl.width = sel ? 0.025 : 0.015;
    pl.z = 0.02;
    if (pts.size() > 1) snap.polylines.push_back(std::move(pl));
    for (const Vec2& p : pts)
      snap.discs.push_back({p, sel ? 0.1 : 0.06, true, sel ? kHandleRgba : kPathRgba, 0.03, "path_point"});
  }
  return snap;
}

void GuiApp::takeScreenshot(const std::string& path) {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  render::writePng(renderer_->readWindow(mjrRect{0, 0, w, h}), path);
}

void GuiApp::frame() {
  const auto now = std::chrono::steady_clock::now();
  const double dt = frames_ == 0 ? 0.0 : std::chrono::duration<double>(now - last_frame_).count();
  last_frame_ = now;
  ++frames_;

  glfwPollEvents();
  pollPlayer();
  script_.step();
  const bool script_done = script_.done();

  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  drawPanels();
  handleMouse();
  if (script_done) {  // a script plays the clocks itself, by fixed frames (play, play_corridor)
    player_.tick(dt);
    stepper_.tick(dt);
  }
  if (mode_ != ViewMode::Corridor) stepper_.pause();
  ensureModel();
  view_.camera = follow_camera_ ? render::CameraPreset::Follow : render::CameraPreset::Top;
  view_.hud = show_hud_;
  view_.chart = show_chart_ && mode_ == ViewMode::Run;
  renderer_->renderToWindow(currentSnapshot(), view_, viewport());
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (const std::string shot = script_.takeScreenshot(); !shot.empty()) takeScreenshot(shot);
  if (script_done && frames_ > kWarmupFrames && !screenshot_done_) {
    if (!options_.screenshot.empty()) takeScreenshot(options_.screenshot);
    screenshot_done_ = true;
    if (options_.exit_after) quit_ = true;
  }
  glfwSwapBuffers(window_);
}

}  // namespace stride::app::gui
