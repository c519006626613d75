// GUI script actions (script_runner.h).
#include "app/gui/script_runner.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <utility>

#include "app/gui/gui_app.h"
#include "planner/core/atomic_file.h"
#include "planner/core/input_error.h"
#include "planner/mpc/plan_io.h"

namespace stride::app::gui {
namespace {

/// Wall time (s) of one frame of a script's play or play_corridor: 30 frames per second.
constexpr double kScriptFrame = 1.0 / 30;

std::string eventLine(const CorridorStepper& st) {
  return "event " + std::to_string(st.current() + 1) + " of " + std::to_string(st.events()) + " (" + st.eventType() +
         "): " + st.eventStep();
}

const char* shownName(Shown s) {
  switch (s) {
    case Shown::Polytopes: return "polytopes";
    case Shown::Paths: return "paths";
    case Shown::Footsteps: return "footsteps";
    case Shown::Predictions: return "predictions";
    case Shown::Hud: return "HUD";
    case Shown::Chart: return "chart";
    case Shown::Plots: return "plots";
  }
  return "";
}

/// The script actions that are scene edits (scene_edits.h, undoable): each builds its edit from the scene, the
/// action and the panels' tool fields (for what the action leaves out), and says what is selected after it.
enum class Selects { Unchanged, TheObstacle, TheNewMoving, NoMoving };
struct SceneEditAction {
  EditResult (*make)(const Scene& s, const Action& a, const ToolFields& fields);
  Selects selects = Selects::Unchanged;
};

const std::map<ActionKind, SceneEditAction>& sceneEditActions() {
  using K = ActionKind;
  static const std::map<ActionKind, SceneEditAction> table = {
      {K::AddObstacle, {[](const Scene& s, const Action& a, const ToolFields&) {
         if (a.shape == "rectangle") return addRectangle(s, a.point, a.point2);
         if (a.shape == "polygon") return addRegularPolygon(s, a.point, a.value, a.count, a.rotation);
         return addPolygon(s, a.vertices);
       }}},
      {K::MoveObstacle, {[](const Scene& s, const Action& a, const ToolFields&) { return moveObstacle(s, a.index, a.point); }}},
      {K::DeleteObstacle, {[](const Scene& s, const Action& a, const ToolFields&) { return deleteObstacle(s, a.index); }}},
      {K::DuplicateObstacle, {[](const Scene& s, const Action& a, const ToolFields&) { return duplicateObstacle(s, a.index, a.point); }}},
      {K::SetStart, {[](const Scene& s, const Action& a, const ToolFields&) { return setStart(s, a.point); }}},
      {K::SetGoal, {[](const Scene& s, const Action& a, const ToolFields&) { return setGoal(s, a.point); }}},
      {K::SetRobotRadius, {[](const Scene& s, const Action& a, const ToolFields&) { return setRobotRadius(s, a.value); }}},
      {K::SetWorkspace, {[](const Scene& s, const Action& a, const ToolFields&) {
         return setWorkspace(s, Box2{a.point, a.point2});
       }}},
      {K::DragVertex,
       {[](const Scene& s, const Action& a, const ToolFields&) { return dragVertex(s, a.index, a.count, a.point); },
        Selects::TheObstacle}},
      {K::RotateObstacle,
       {[](const Scene& s, const Action& a, const ToolFields&) { return rotateObstacle(s, a.index, a.value); }, Selects::TheObstacle}},
      {K::AddMoving,
       {[](const Scene& s, const Action& a, const ToolFields&) { return addMoving(s, a.point, a.vertices, a.value); },
        Selects::TheNewMoving}},
      {K::DeleteMoving, {[](const Scene& s, const Action& a, const ToolFields&) { return deleteMoving(s, a.index); }, Selects::NoMoving}},
      {K::SetMovingLoop,
       {[](const Scene& s, const Action& a, const ToolFields&) { return setMovingLoop(s, a.index, *loopModeFromString(a.mode)); }}},
      {K::SetMovingSpeed, {[](const Scene& s, const Action& a, const ToolFields&) { return setMovingSpeed(s, a.index, a.value); }}},
      {K::SetMovingTimes, {[](const Scene& s, const Action& a, const ToolFields&) { return setMovingTimes(s, a.index, a.times); }}},
      {K::SetMovingSemiAxes, {[](const Scene& s, const Action& a, const ToolFields&) { return setMovingSemiAxes(s, a.index, a.point); }}},
      {K::AddMovingPoint,
       {[](const Scene& s, const Action& a, const ToolFields& f) {
         return addMovingPoint(s, a.index, a.point, a.rate > 0 ? a.rate : f.moving_speed);
       }}},
      {K::InsertMovingPoint,
       {[](const Scene& s, const Action& a, const ToolFields&) { return insertMovingPoint(s, a.index, a.count, a.point); }}},
      {K::SetMovingYaw, {[](const Scene& s, const Action& a, const ToolFields&) { return setMovingYaw(s, a.index, a.count, a.value); }}},
      {K::MoveMoving, {[](const Scene& s, const Action& a, const ToolFields&) { return moveMoving(s, a.index, a.point); }}},
      {K::MoveMovingPoint,
       {[](const Scene& s, const Action& a, const ToolFields&) { return moveMovingPoint(s, a.index, a.count, a.point); }}},
      {K::DeleteMovingPoint, {[](const Scene& s, const Action& a, const ToolFields&) { return deleteMovingPoint(s, a.index, a.count); }}},
  };
  return table;
}

}  // namespace

ScriptRunner::ScriptRunner(GuiApp& app, const std::string& path) : app_(app), path_(path) {
  if (!path.empty()) script_ = loadScript(path);
}

void ScriptRunner::step() {
  if (!done() && runAction(script_[next_action_])) ++next_action_;
}

std::string ScriptRunner::takeScreenshot() { return std::exchange(pending_screenshot_, {}); }

void ScriptRunner::failAction(const Action& a, const std::string& problem) const {
  throw InputError(path_, "actions[" + std::to_string(next_action_) + "]", a.name + ": " + problem);
}

bool ScriptRunner::runAction(const Action& a) {
  auto done = [&] {
    std::printf("[%zu] %s: %s\n", next_action_, a.name.c_str(), app_.status_.c_str());
    std::fflush(stdout);
    return true;
  };
  if (awaiting_replan_) {  // the action's edit re-plans the run (pollPlayer reports the outcome in the status line)
    if (app_.player_.replanning() || app_.digit_.replanPending()) return false;
    awaiting_replan_ = false;
    return done();
  }
  using K = ActionKind;
  using Handler = bool (ScriptRunner::*)(const Action&);
  static const std::map<ActionKind, Handler> handlers = {
      {K::Open, &ScriptRunner::runFileAction},          {K::Save, &ScriptRunner::runFileAction},
      {K::SaveAs, &ScriptRunner::runFileAction},        {K::OpenRecent, &ScriptRunner::runFileAction},
      {K::SavePlan, &ScriptRunner::runFileAction},      {K::OpenDialog, &ScriptRunner::runFileAction},
      {K::DialogPick, &ScriptRunner::runFileAction},    {K::ConfirmDiscard, &ScriptRunner::runFileAction},
      {K::ConfirmOverwrite, &ScriptRunner::runFileAction}, {K::BuildCorridor, &ScriptRunner::runCorridorAction},
      {K::Step, &ScriptRunner::runCorridorAction},      {K::PlayCorridor, &ScriptRunner::runCorridorAction},
      {K::Robot, &ScriptRunner::runRunAction},          {K::Run, &ScriptRunner::runRunAction},
      {K::StepRun, &ScriptRunner::runRunAction},        {K::ResetRun, &ScriptRunner::runRunAction},
      {K::Wait, &ScriptRunner::runRunAction},           {K::Push, &ScriptRunner::runRunAction},
      {K::SaveReport, &ScriptRunner::runRunAction},     {K::Play, &ScriptRunner::runPlayAction},
      {K::PreviewTime, &ScriptRunner::runViewAction},   {K::Show, &ScriptRunner::runViewAction},
      {K::Camera, &ScriptRunner::runViewAction},        {K::Screenshot, &ScriptRunner::runViewAction},
      {K::Undo, &ScriptRunner::runViewAction},          {K::Redo, &ScriptRunner::runViewAction},
      {K::PolygonClick, &ScriptRunner::runViewAction},  {K::PolygonFinish, &ScriptRunner::runViewAction},
      {K::PolygonCancel, &ScriptRunner::runViewAction},
  };
  const auto& edits = sceneEditActions();
  if (const auto e = edits.find(a.kind); e != edits.end()) {
    try {
      app_.edit(e->second.make(app_.doc_.scene(), a, app_.fields_), a.name);
    } catch (const EditRefused& refused) {
      failAction(a, refused.what());
    }
    switch (e->second.selects) {
      case Selects::Unchanged: break;
      case Selects::TheObstacle: app_.sel_.obstacle = a.index, app_.sel_.moving = -1; break;
      case Selects::TheNewMoving:
        app_.sel_.moving = static_cast<int>(app_.doc_.scene().moving_obstacles.size()) - 1, app_.sel_.obstacle = -1;
        break;
      case Selects::NoMoving: app_.sel_.moving = -1; break;
    }
  } else if (!(this->*handlers.at(a.kind))(a)) {
    return false;
  }
  if (app_.player_.replanning() ||
      app_.digit_.replanPending()) {  // an edit mid-run: end the action when its re-plan is done
    awaiting_replan_ = true;
    return false;
  }
  return done();
}

bool ScriptRunner::runFileAction(const Action& a) {
  switch (a.kind) {
    case ActionKind::Open:
      try {
        app_.doc_.open(a.path);
      } catch (const InputError& e) {
        failAction(a, e.what());
      }
      app_.sceneChanged();
      app_.sel_.obstacle = app_.sel_.moving = -1;
      app_.preview_t_ = 0;
      app_.status_ = "opened " + a.path;
      app_.files_.remember(a.path);
      break;
    case ActionKind::Save:
      if (app_.doc_.path().empty()) failAction(a, "the scene has no file yet (use save_as)");
      app_.doc_.save();
      app_.status_ = "saved " + app_.doc_.path();
      app_.files_.remember(app_.doc_.path());
      break;
    case ActionKind::SaveAs:
      try {
        app_.doc_.saveAs(a.path);
      } catch (const std::exception& e) {
        failAction(a, e.what());
      }
      app_.status_ = "saved " + a.path;
      app_.files_.remember(a.path);
      break;
    case ActionKind::OpenRecent: {
      const auto& files = app_.files_.recent().files();
      if (a.index >= static_cast<int>(files.size()))
        failAction(a, "no recent file " + std::to_string(a.index) + " (the list has " + std::to_string(files.size()) +
                          ")");
      const std::string file = files[a.index];
      if (!app_.files_.openNow(file)) failAction(a, app_.status_);
      break;
    }
    case ActionKind::SavePlan: {
      if (app_.player_.planning()) return false;  // frame() collects the worker's result
      if (!app_.player_.ready()) failAction(a, "no run to save (use run first)");
      const PlanResult& plan = app_.player_.plan();
      const std::string& name = app_.doc_.scene().name;
      const auto json = planToJson(plan, app_.player_.options(), name,
                                   corridorToJson(app_.player_.firstCorridor(), name, app_.run_corridor_timing_));
      try {
        writeFileAtomic(a.path, json.dump(1) + "\n");
      } catch (const std::exception& e) {
        failAction(a, e.what());
      }
      app_.status_ = "saved the plan (" + std::to_string(plan.steps.size()) + " steps, " +
                std::to_string(plan.replans.size()) + " re-plans) to " + a.path;
      break;
    }
    case ActionKind::OpenDialog:
      app_.files_.openDialog(a.mode == "open" ? FileDialogMode::Open : FileDialogMode::SaveAs, a.path);
      break;
    case ActionKind::DialogPick:
      if (!app_.files_.dialog().isOpen()) failAction(a, "no file dialog open (use open_dialog first)");
      app_.files_.dialog().pick(a.path);
      if (!app_.files_.dialogChosen()) failAction(a, app_.status_);
      if (app_.files_.dialog().isOpen()) app_.status_ = app_.files_.dialog().describe();
      break;
    case ActionKind::ConfirmDiscard:
      if (!app_.files_.discardPending())
        failAction(a, "no unsaved-changes prompt (open_dialog on a changed scene asks)");
      app_.files_.answerDiscard(a.discard);
      break;
    case ActionKind::ConfirmOverwrite:
      if (!app_.files_.overwritePending()) failAction(a, "no replace-file prompt (Save As onto an existing file asks)");
      app_.files_.answerOverwrite(a.discard);
      break;
    default: break;
  }
  return true;
}

bool ScriptRunner::runCorridorAction(const Action& a) {
  if (a.kind == ActionKind::BuildCorridor) {
    app_.corridor_options_.seed_path.seed = a.seed;
    app_.corridor_options_.seed_path.method = seedPathMethodFromString(a.mode);
    app_.buildCorridor();
    return true;
  }
  if (!app_.stepper_.built()) failAction(a, "no corridor built (use build_corridor first)");
  if (a.kind == ActionKind::Step) {
    app_.stepper_.show(app_.stepper_.current() + a.count);
    app_.mode_ = ViewMode::Corridor;
    app_.status_ = eventLine(app_.stepper_);
    return true;
  }
  if (!play_left_) {  // play_corridor's first frame: press Play
    if (a.rate > 0) app_.stepper_.rate = a.rate;
    app_.stepper_.play();
    app_.mode_ = ViewMode::Corridor;
    play_left_ = a.value, play_frames_ = 0;
  }
  const double dt = std::min(*play_left_, kScriptFrame);
  app_.stepper_.tick(dt);
  *play_left_ -= dt, ++play_frames_;
  if (*play_left_ > 1e-12 && app_.stepper_.playing()) return false;
  app_.stepper_.pause();
  play_left_.reset();
  char buf[64];
  std::snprintf(buf, sizeof buf, " (%d frames at %.0f events/s)", play_frames_, app_.stepper_.rate);
  app_.status_ = eventLine(app_.stepper_) + buf;
  return true;
}

bool ScriptRunner::scriptRunPlanned(const Action& a) {
  if (app_.mode_ != ViewMode::Run ||
      (!app_.player_.planning() && !app_.player_.ready() && app_.player_.error().empty())) {
    app_.startRun();
    if (!app_.stepper_.ok()) failAction(a, app_.status_);
  }
  if (app_.player_.planning()) {
    app_.pollPlayer();
    if (app_.player_.planning()) return false;  // draw frames while the worker plans
  }
  if (!app_.player_.error().empty()) failAction(a, "planning failed: " + app_.player_.error());
  return true;
}

bool ScriptRunner::scriptDigitRun(const Action& a, double seconds, double speed) {
  if (!play_left_) {  // the action's first frame
    if (!app_.digit_.active()) {
      app_.startDigitRun(true);
      if (!app_.digit_.active()) failAction(a, app_.status_);
    }
    app_.mode_ = ViewMode::Run;
    play_speed_before_ = {app_.digit_.player().speed(), app_.digit_.player().maxSpeed()};
    if (speed >= 0) app_.digit_.player().setSpeed(speed > 0 ? speed : app_.digit_.player().speed(), speed == 0);
    app_.digit_.player().runFor(seconds);
    play_left_ = seconds, play_frames_ = 0, play_wall0_ = std::chrono::steady_clock::now();
  }
  ++play_frames_;
  if (!app_.digit_.player().settled()) return false;
  play_left_.reset();
  app_.digit_.player().setSpeed(play_speed_before_.first, play_speed_before_.second);
  app_.digit_.refresh();  // the frame of the pause, exact
  return true;
}

bool ScriptRunner::runRunAction(const Action& a) {
  const bool digit = app_.robot_ == Robot::Digit;
  switch (a.kind) {
    case ActionKind::Robot:
      app_.setRobot(a.mode == "digit" ? Robot::Digit : Robot::Lip);
      if (a.margin >= 0) app_.digit_.setSafetyMargin(a.margin);
      app_.status_ = "robot " + a.mode;
      if (app_.robot_ == Robot::Digit) {
        char buf[64];
        std::snprintf(buf, sizeof buf, ", safety margin %.3f m", app_.digit_.safetyMargin());
        app_.status_ += buf;
      }
      break;
    case ActionKind::Run:
      if (digit) {
        if (!scriptDigitRun(a, a.value, 0)) return false;
        app_.status_ = "run (digit): " + app_.digit_.line();
        break;
      }
      if (!scriptRunPlanned(a)) return false;
      app_.player_.advance(a.value);
      app_.status_ = "run: t = " + std::to_string(app_.player_.time()) + " s of " +
                     std::to_string(app_.player_.duration()) + " s, status " + toString(app_.player_.plan().status);
      break;
    case ActionKind::StepRun:
      if (digit) {
        if (!scriptDigitRun(a, a.count * app_.digit_.stepDuration(), -1)) return false;
        app_.status_ = "step_run (digit): " + app_.digit_.line();
        break;
      }
      if (!scriptRunPlanned(a)) return false;
      for (int i = 0; i < a.count; ++i) app_.player_.step();
      app_.status_ = "step_run: t = " + std::to_string(app_.player_.time()) + " s, step " +
                     std::to_string(app_.player_.currentStep());
      break;
    case ActionKind::ResetRun:
      if (digit) {
        if (!app_.digit_.active()) failAction(a, "no Digit run to reset (use run first)");
        if (!play_left_) {  // the action's first frame: restart, paused at the start
          app_.startDigitRun(true);
          play_left_ = 0.0;
        }
        if (!app_.digit_.player().settled()) return false;
        play_left_.reset();
        app_.digit_.refresh();
        app_.status_ = "reset_run (digit): " + app_.digit_.line();
        break;
      }
      if (!app_.player_.ready()) failAction(a, "no run to reset (use run first)");
      app_.player_.reset();
      app_.status_ = "reset_run: t = " + std::to_string(app_.player_.time()) + " s";
      break;
    case ActionKind::Push:
      if (!digit || !app_.digit_.active()) failAction(a, "no Digit run to push (use robot digit and run first)");
      if (app_.digit_.player().outcome()) failAction(a, "the Digit run has ended");
      app_.digit_.push(Eigen::Vector3d(a.times[0], a.times[1], a.times[2]), a.value);
      break;
    case ActionKind::SaveReport: {
      if (!digit || !app_.digit_.active()) failAction(a, "no Digit run (use robot digit and run first)");
      const std::string scene = app_.doc_.path().empty() ? app_.doc_.scene().name : app_.doc_.path();
      if (!app_.digit_.saveReport(a.path, scene)) failAction(a, app_.status_);
      break;
    }
    case ActionKind::Wait: {
      if (!play_left_) play_left_ = a.value, play_frames_ = 0, play_wall0_ = std::chrono::steady_clock::now();
      ++play_frames_;
      if (std::chrono::duration<double>(std::chrono::steady_clock::now() - play_wall0_).count() < a.value)
        return false;
      play_left_.reset();
      char buf[96];
      std::snprintf(buf, sizeof buf, "waited %.1f s (%d frames)", a.value, play_frames_);
      app_.status_ = buf;
      if (app_.digit_.active()) {
        app_.digit_.refresh();
        app_.status_ += "; the Digit run: " + app_.digit_.line();
      } else if (app_.player_.ready()) {
        app_.status_ += "; the run at t = " + std::to_string(app_.player_.time()) + " s";
      }
      break;
    }
    default: break;
  }
  return true;
}

bool ScriptRunner::runPlayAction(const Action& a) {
  if (app_.robot_ == Robot::Digit) {
    const double speed = a.rate > 0 ? a.rate : app_.digit_.player().speed();
    if (!scriptDigitRun(a, a.value, speed)) return false;
    char buf[160];
    std::snprintf(buf, sizeof buf, "play (digit): %.2f s of wall time (%d frames at %.1fx); ",
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - play_wall0_).count(), play_frames_,
                  speed);
    app_.status_ = buf + app_.digit_.line();
    return true;
  }
  if (!scriptRunPlanned(a)) return false;
  if (!play_left_) {  // the action's first frame: press Play
    if (a.rate > 0) app_.player_.speed = a.rate;
    if (app_.player_.time() >= app_.player_.duration()) app_.player_.reset();
    app_.player_.play();
    play_left_ = a.value, play_frames_ = 0;
  }
  const double run_dt = std::min(*play_left_, app_.player_.speed * kScriptFrame);
  app_.player_.tick(run_dt / app_.player_.speed);
  *play_left_ -= run_dt, ++play_frames_;
  if (*play_left_ > 1e-12 && app_.player_.playing()) return false;
  app_.player_.pause();
  play_left_.reset();
  char buf[160];
  std::snprintf(buf, sizeof buf, "play: t = %.3f s of %.3f s, status %s (%d frames at %.1fx)", app_.player_.time(),
                app_.player_.duration(), toString(app_.player_.plan().status), play_frames_, app_.player_.speed);
  app_.status_ = buf;
  return true;
}

bool ScriptRunner::runViewAction(const Action& a) {
  const Scene& s = app_.doc_.scene();
  switch (a.kind) {
    case ActionKind::PreviewTime: {
      app_.preview_t_ = a.value;
      app_.mode_ = ViewMode::Edit;
      char buf[96];
      std::snprintf(buf, sizeof buf, "preview t = %.3f s", a.value);
      app_.status_ = buf;
      for (size_t i = 0; i < s.moving_obstacles.size(); ++i) {
        const ObstaclePose pose = s.moving_obstacles[i].poseAt(a.value);
        std::snprintf(buf, sizeof buf, "; moving %zu at (%.3f, %.3f)", i, pose.center.x(), pose.center.y());
        app_.status_ += buf;
      }
      break;
    }
    case ActionKind::Show:
      for (const auto& [what, on] : a.shown) app_.shownFlag(what) = on;
      app_.status_.clear();
      for (Shown what : {Shown::Polytopes, Shown::Paths, Shown::Footsteps, Shown::Predictions, Shown::Hud,
                         Shown::Chart, Shown::Plots})
        app_.status_ +=
            std::string(app_.status_.empty() ? "" : ", ") + shownName(what) + (app_.shownFlag(what) ? " on" : " off");
      if (const std::optional<RunPlots> plots = app_.currentRunPlots(); app_.show_plots_ && plots)
        app_.status_ += "; plots: " + describe(*plots);
      break;
    case ActionKind::Camera:
      app_.follow_camera_ = a.camera == "follow";
      app_.view_.orbit.reset();
      app_.status_ = "camera " + a.camera;
      break;
    case ActionKind::Screenshot:
      // The view of this frame is drawn after the action: take it at the end of the frame instead.
      pending_screenshot_ = a.path;
      app_.status_ = "screenshot " + a.path;
      break;
    case ActionKind::Undo:
      if (!app_.doc_.canUndo()) failAction(a, "nothing to undo");
      app_.undo();
      break;
    case ActionKind::Redo:
      if (!app_.doc_.canRedo()) failAction(a, "nothing to redo");
      app_.redo();
      break;
    case ActionKind::PolygonClick:
      if (!app_.polygonClick(a.point)) failAction(a, app_.status_);
      break;
    case ActionKind::PolygonFinish:
      if (app_.polygons_.draft().empty()) failAction(a, "no polygon being drawn (use polygon_click first)");
      if (!app_.polygons_.finish()) failAction(a, app_.status_);
      break;
    case ActionKind::PolygonCancel:
      if (app_.polygons_.draft().empty()) failAction(a, "no polygon being drawn (use polygon_click first)");
      app_.polygons_.cancel();
      break;
    default: break;
  }
  return true;
}

}  // namespace stride::app::gui
