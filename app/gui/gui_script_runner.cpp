// Executing GUI script actions (script.h), one per frame, through the same functions as the panels. Each action
// prints one line to stdout ("[i] action: result"); a failing action throws InputError naming the script and the
// action. An edit that re-plans the run ends when the re-plan is done (frames are drawn meanwhile), with its outcome.
// play and play_corridor play a clock over several frames, each kScriptFrame of wall time, as the Play buttons do;
// the wall clock is not used, so what a script shows does not depend on the machine's speed. The Digit run is a
// simulation on its worker thread: its run / play / step_run / reset_run wait (drawing frames) until it pauses at
// the target time, exactly; its play is paced by the wall clock, and wait waits wall time.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>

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

/// The script actions that are scene edits (scene_edits.h, undoable): each builds its edit from the scene and the
/// action, and says what is selected after it.
enum class Selects { Unchanged, TheObstacle, TheNewMoving, NoMoving };
struct SceneEditAction {
  EditResult (*make)(const Scene& s, const Action& a);
  Selects selects = Selects::Unchanged;
};

const std::map<ActionKind, SceneEditAction>& sceneEditActions() {
  using K = ActionKind;
  static const std::map<ActionKind, SceneEditAction> table = {
      {K::AddObstacle,
       {[](const Scene& s, const Action& a) {
         if (a.shape == "rectangle") return addRectangle(s, a.point, a.point2);
         if (a.shape == "polygon") return addRegularPolygon(s, a.point, a.value, a.count, a.rotation);
         return addPolygon(s, a.vertices);
       }}},
      {K::MoveObstacle, {[](const Scene& s, const Action& a) { return moveObstacle(s, a.index, a.point); }}},
      {K::DeleteObstacle, {[](const Scene& s, const Action& a) { return deleteObstacle(s, a.index); }}},
      {K::DuplicateObstacle, {[](const Scene& s, const Action& a) { return duplicateObstacle(s, a.index, a.point); }}},
      {K::SetStart, {[](const Scene& s, const Action& a) { return setStart(s, a.point); }}},
      {K::SetGoal, {[](const Scene& s, const Action& a) { return setGoal(s, a.point); }}},
      {K::SetRobotRadius, {[](const Scene& s, const Action& a) { return setRobotRadius(s, a.value); }}},
      {K::SetWorkspace, {[](const Scene& s, const Action& a) { return setWorkspace(s, Box2{a.point, a.point2}); }}},
      {K::DragVertex,
       {[](const Scene& s, const Action& a) { return dragVertex(s, a.index, a.count, a.point); }, Selects::TheObstacle}},
      {K::RotateObstacle,
       {[](const Scene& s, const Action& a) { return rotateObstacle(s, a.index, a.value); }, Selects::TheObstacle}},
      {K::AddMoving,
       {[](const Scene& s, const Action& a) { return addMoving(s, a.point, a.vertices, a.value); },
        Selects::TheNewMoving}},
      {K::DeleteMoving, {[](const Scene& s, const Action& a) { return deleteMoving(s, a.index); }, Selects::NoMoving}},
      {K::SetMovingLoop,
       {[](const Scene& s, const Action& a) { return setMovingLoop(s, a.index, *loopModeFromString(a.mode)); }}},
      {K::SetMovingSpeed, {[](const Scene& s, const Action& a) { return setMovingSpeed(s, a.index, a.value); }}},
      {K::SetMovingTimes, {[](const Scene& s, const Action& a) { return setMovingTimes(s, a.index, a.times); }}},
      {K::SetMovingSemiAxes, {[](const Scene& s, const Action& a) { return setMovingSemiAxes(s, a.index, a.point); }}},
      {K::AddMovingPoint, {[](const Scene& s, const Action& a) { return addMovingPoint(s, a.index, a.point); }}},
      {K::MoveMovingPoint,
       {[](const Scene& s, const Action& a) { return moveMovingPoint(s, a.index, a.count, a.point); }}},
      {K::DeleteMovingPoint,
       {[](const Scene& s, const Action& a) { return deleteMovingPoint(s, a.index, a.count); }}},
  };
  return table;
}

}  // namespace

bool& GuiApp::shownFlag(Shown s) {
  switch (s) {
    case Shown::Polytopes: return show_polytopes_;
    case Shown::Paths: return show_paths_;
    case Shown::Footsteps: return show_footsteps_;
    case Shown::Predictions: return show_predictions_;
    case Shown::Hud: return show_hud_;
    case Shown::Chart: return show_chart_;
    case Shown::Plots: return show_plots_;
  }
  return show_plots_;
}

void GuiApp::failAction(const Action& a, const std::string& problem) const {
  throw InputError(options_.script, "actions[" + std::to_string(next_action_) + "]", a.name + ": " + problem);
}

bool GuiApp::runAction(const Action& a) {
  auto done = [&] {
    std::printf("[%zu] %s: %s\n", next_action_, a.name.c_str(), status_.c_str());
    std::fflush(stdout);
    return true;
  };
  if (awaiting_replan_) {  // the action's edit re-plans the run (pollPlayer reports the outcome in status_)
    if (player_.replanning() || digit_.replanPending()) return false;
    awaiting_replan_ = false;
    return done();
  }
  using K = ActionKind;
  using Handler = bool (GuiApp::*)(const Action&);
  static const std::map<ActionKind, Handler> handlers = {
      {K::Open, &GuiApp::runFileAction},          {K::Save, &GuiApp::runFileAction},
      {K::SaveAs, &GuiApp::runFileAction},        {K::OpenRecent, &GuiApp::runFileAction},
      {K::SavePlan, &GuiApp::runFileAction},      {K::OpenDialog, &GuiApp::runFileAction},
      {K::DialogPick, &GuiApp::runFileAction},    {K::ConfirmDiscard, &GuiApp::runFileAction},
      {K::ConfirmOverwrite, &GuiApp::runFileAction}, {K::BuildCorridor, &GuiApp::runCorridorAction},
      {K::Step, &GuiApp::runCorridorAction},      {K::PlayCorridor, &GuiApp::runCorridorAction},
      {K::Robot, &GuiApp::runRunAction},          {K::Run, &GuiApp::runRunAction},
      {K::StepRun, &GuiApp::runRunAction},        {K::ResetRun, &GuiApp::runRunAction},
      {K::Wait, &GuiApp::runRunAction},           {K::Play, &GuiApp::runPlayAction},
      {K::PreviewTime, &GuiApp::runViewAction},   {K::Show, &GuiApp::runViewAction},
      {K::Camera, &GuiApp::runViewAction},        {K::Screenshot, &GuiApp::runViewAction},
      {K::Undo, &GuiApp::runViewAction},          {K::Redo, &GuiApp::runViewAction},
      {K::PolygonClick, &GuiApp::runViewAction},  {K::PolygonFinish, &GuiApp::runViewAction},
      {K::PolygonCancel, &GuiApp::runViewAction},
  };
  const auto& edits = sceneEditActions();
  if (const auto e = edits.find(a.kind); e != edits.end()) {
    try {
      edit(e->second.make(doc_.scene(), a), a.name);
    } catch (const EditRefused& refused) {
      failAction(a, refused.what());
    }
    switch (e->second.selects) {
      case Selects::Unchanged: break;
      case Selects::TheObstacle: selected_ = a.index, selected_moving_ = -1; break;
      case Selects::TheNewMoving:
        selected_moving_ = static_cast<int>(doc_.scene().moving_obstacles.size()) - 1, selected_ = -1;
        break;
      case Selects::NoMoving: selected_moving_ = -1; break;
    }
  } else if (!(this->*handlers.at(a.kind))(a)) {
    return false;
  }
  if (player_.replanning() || digit_.replanPending()) {  // an edit mid-run: end the action when its re-plan is done
    awaiting_replan_ = true;
    return false;
  }
  return done();
}

bool GuiApp::runFileAction(const Action& a) {
  switch (a.kind) {
    case ActionKind::Open:
      try {
        doc_.open(a.path);
      } catch (const InputError& e) {
        failAction(a, e.what());
      }
      sceneChanged();
      selected_ = selected_moving_ = -1;
      preview_t_ = 0;
      status_ = "opened " + a.path;
      files_.remember(a.path);
      break;
    case ActionKind::Save:
      if (doc_.path().empty()) failAction(a, "the scene has no file yet (use save_as)");
      doc_.save();
      status_ = "saved " + doc_.path();
      files_.remember(doc_.path());
      break;
    case ActionKind::SaveAs:
      try {
        doc_.saveAs(a.path);
      } catch (const std::exception& e) {
        failAction(a, e.what());
      }
      status_ = "saved " + a.path;
      files_.remember(a.path);
      break;
    case ActionKind::OpenRecent: {
      const auto& files = files_.recent().files();
      if (a.index >= static_cast<int>(files.size()))
        failAction(a, "no recent file " + std::to_string(a.index) + " (the list has " + std::to_string(files.size()) +
                          ")");
      const std::string file = files[a.index];
      if (!files_.openNow(file)) failAction(a, status_);
      break;
    }
    case ActionKind::SavePlan: {
      if (player_.planning()) return false;  // frame() collects the worker's result
      if (!player_.ready()) failAction(a, "no run to save (use run first)");
      const PlanResult& plan = player_.plan();
      const std::string& name = doc_.scene().name;
      const auto json = planToJson(plan, player_.options(), name,
                                   corridorToJson(player_.firstCorridor(), name, run_corridor_timing_));
      try {
        writeFileAtomic(a.path, json.dump(1) + "\n");
      } catch (const std::exception& e) {
        failAction(a, e.what());
      }
      status_ = "saved the plan (" + std::to_string(plan.steps.size()) + " steps, " +
                std::to_string(plan.replans.size()) + " re-plans) to " + a.path;
      break;
    }
    case ActionKind::OpenDialog:
      files_.openDialog(a.mode == "open" ? FileDialogMode::Open : FileDialogMode::SaveAs, a.path);
      break;
    case ActionKind::DialogPick:
      if (!files_.dialog().isOpen()) failAction(a, "no file dialog open (use open_dialog first)");
      files_.dialog().pick(a.path);
      if (!files_.dialogChosen()) failAction(a, status_);
      if (files_.dialog().isOpen()) status_ = files_.dialog().describe();
      break;
    case ActionKind::ConfirmDiscard:
      if (!files_.discardPending()) failAction(a, "no unsaved-changes prompt (open_dialog on a changed scene asks)");
      files_.answerDiscard(a.discard);
      break;
    case ActionKind::ConfirmOverwrite:
      if (!files_.overwritePending()) failAction(a, "no replace-file prompt (Save As onto an existing file asks)");
      files_.answerOverwrite(a.discard);
      break;
    default: break;
  }
  return true;
}

bool GuiApp::runCorridorAction(const Action& a) {
  if (a.kind == ActionKind::BuildCorridor) {
    corridor_options_.seed_path.seed = a.seed;
    buildCorridor();
    return true;
  }
  if (!stepper_.built()) failAction(a, "no corridor built (use build_corridor first)");
  if (a.kind == ActionKind::Step) {
    stepper_.show(stepper_.current() + a.count);
    mode_ = ViewMode::Corridor;
    status_ = eventLine(stepper_);
    return true;
  }
  if (!play_left_) {  // play_corridor's first frame: press Play
    if (a.rate > 0) stepper_.rate = a.rate;
    stepper_.play();
    mode_ = ViewMode::Corridor;
    play_left_ = a.value, play_frames_ = 0;
  }
  const double dt = std::min(*play_left_, kScriptFrame);
  stepper_.tick(dt);
  *play_left_ -= dt, ++play_frames_;
  if (*play_left_ > 1e-12 && stepper_.playing()) return false;
  stepper_.pause();
  play_left_.reset();
  char buf[64];
  std::snprintf(buf, sizeof buf, " (%d frames at %.0f events/s)", play_frames_, stepper_.rate);
  status_ = eventLine(stepper_) + buf;
  return true;
}

bool GuiApp::scriptRunPlanned(const Action& a) {
  if (mode_ != ViewMode::Run || (!player_.planning() && !player_.ready() && player_.error().empty())) {
    startRun();
    if (!stepper_.ok()) failAction(a, status_);
  }
  if (player_.planning()) {
    pollPlayer();
    if (player_.planning()) return false;  // draw frames while the worker plans
  }
  if (!player_.error().empty()) failAction(a, "planning failed: " + player_.error());
  return true;
}

bool GuiApp::scriptDigitRun(const Action& a, double seconds, double speed) {
  if (!play_left_) {  // the action's first frame
    if (!digit_.active()) {
      startDigitRun(true);
      if (!digit_.active()) failAction(a, status_);
    }
    mode_ = ViewMode::Run;
    play_speed_before_ = {digit_.player().speed(), digit_.player().maxSpeed()};
    if (speed >= 0) digit_.player().setSpeed(speed > 0 ? speed : digit_.player().speed(), speed == 0);
    digit_.player().runFor(seconds);
    play_left_ = seconds, play_frames_ = 0, play_wall0_ = std::chrono::steady_clock::now();
  }
  ++play_frames_;
  if (!digit_.player().settled()) return false;
  play_left_.reset();
  digit_.player().setSpeed(play_speed_before_.first, play_speed_before_.second);
  digit_.refresh();  // the frame of the pause, exact
  return true;
}

bool GuiApp::runRunAction(const Action& a) {
  const bool digit = robot_ == Robot::Digit;
  switch (a.kind) {
    case ActionKind::Robot:
      setRobot(a.mode == "digit" ? Robot::Digit : Robot::Lip);
      if (a.margin >= 0) digit_.setSafetyMargin(a.margin);
      status_ = "robot " + a.mode;
      if (robot_ == Robot::Digit) {
        char buf[64];
        std::snprintf(buf, sizeof buf, ", safety margin %.3f m", digit_.safetyMargin());
        status_ += buf;
      }
      break;
    case ActionKind::Run:
      if (digit) {
        if (!scriptDigitRun(a, a.value, 0)) return false;
        status_ = "run (digit): " + digit_.line();
        break;
      }
      if (!scriptRunPlanned(a)) return false;
      player_.advance(a.value);
      status_ = "run: t = " + std::to_string(player_.time()) + " s of " + std::to_string(player_.duration()) +
                " s, status " + toString(player_.plan().status);
      break;
    case ActionKind::StepRun:
      if (digit) {
        if (!scriptDigitRun(a, a.count * digit_.stepDuration(), -1)) return false;
        status_ = "step_run (digit): " + digit_.line();
        break;
      }
      if (!scriptRunPlanned(a)) return false;
      for (int i = 0; i < a.count; ++i) player_.step();
      status_ = "step_run: t = " + std::to_string(player_.time()) + " s, step " + std::to_string(player_.currentStep());
      break;
    case ActionKind::ResetRun:
      if (digit) {
        if (!digit_.active()) failAction(a, "no Digit run to reset (use run first)");
        if (!play_left_) {  // the action's first frame: restart, paused at the start
          startDigitRun(true);
          play_left_ = 0.0;
        }
        if (!digit_.player().settled()) return false;
        play_left_.reset();
        digit_.refresh();
        status_ = "reset_run (digit): " + digit_.line();
        break;
      }
      if (!player_.ready()) failAction(a, "no run to reset (use run first)");
      player_.reset();
      status_ = "reset_run: t = " + std::to_string(player_.time()) + " s";
      break;
    case ActionKind::Wait: {
      if (!play_left_) play_left_ = a.value, play_frames_ = 0, play_wall0_ = std::chrono::steady_clock::now();
      ++play_frames_;
      if (std::chrono::duration<double>(std::chrono::steady_clock::now() - play_wall0_).count() < a.value)
        return false;
      play_left_.reset();
      char buf[96];
      std::snprintf(buf, sizeof buf, "waited %.1f s (%d frames)", a.value, play_frames_);
      status_ = buf;
      if (digit_.active()) {
        digit_.refresh();
        status_ += "; the Digit run: " + digit_.line();
      } else if (player_.ready()) {
        status_ += "; the run at t = " + std::to_string(player_.time()) + " s";
      }
      break;
    }
    default: break;
  }
  return true;
}

bool GuiApp::runPlayAction(const Action& a) {
  if (robot_ == Robot::Digit) {
    const double speed = a.rate > 0 ? a.rate : digit_.player().speed();
    if (!scriptDigitRun(a, a.value, speed)) return false;
    char buf[160];
    std::snprintf(buf, sizeof buf, "play (digit): %.2f s of wall time (%d frames at %.1fx); ",
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - play_wall0_).count(), play_frames_,
                  speed);
    status_ = buf + digit_.line();
    return true;
  }
  if (!scriptRunPlanned(a)) return false;
  if (!play_left_) {  // the action's first frame: press Play
    if (a.rate > 0) player_.speed = a.rate;
    if (player_.time() >= player_.duration()) player_.reset();
    player_.play();
    play_left_ = a.value, play_frames_ = 0;
  }
  const double run_dt = std::min(*play_left_, player_.speed * kScriptFrame);
  player_.tick(run_dt / player_.speed);
  *play_left_ -= run_dt, ++play_frames_;
  if (*play_left_ > 1e-12 && player_.playing()) return false;
  player_.pause();
  play_left_.reset();
  char buf[160];
  std::snprintf(buf, sizeof buf, "play: t = %.3f s of %.3f s, status %s (%d frames at %.1fx)", player_.time(),
                player_.duration(), toString(player_.plan().status), play_frames_, player_.speed);
  status_ = buf;
  return true;
}

bool GuiApp::runViewAction(const Action& a) {
  const Scene& s = doc_.scene();
  switch (a.kind) {
    case ActionKind::PreviewTime: {
      preview_t_ = a.value;
      mode_ = ViewMode::Edit;
      char buf[96];
      std::snprintf(buf, sizeof buf, "preview t = %.3f s", a.value);
      status_ = buf;
      for (size_t i = 0; i < s.moving_obstacles.size(); ++i) {
        const ObstaclePose pose = s.moving_obstacles[i].poseAt(a.value);
        std::snprintf(buf, sizeof buf, "; moving %zu at (%.3f, %.3f)", i, pose.center.x(), pose.center.y());
        status_ += buf;
      }
      break;
    }
    case ActionKind::Show:
      for (const auto& [what, on] : a.shown) shownFlag(what) = on;
      status_.clear();
      for (Shown what : {Shown::Polytopes, Shown::Paths, Shown::Footsteps, Shown::Predictions, Shown::Hud,
                         Shown::Chart, Shown::Plots})
        status_ += std::string(status_.empty() ? "" : ", ") + shownName(what) + (shownFlag(what) ? " on" : " off");
      if (const std::optional<RunPlots> plots = currentRunPlots(); show_plots_ && plots)
        status_ += "; plots: " + describe(*plots);
      break;
    case ActionKind::Camera:
      follow_camera_ = a.camera == "follow";
      view_.orbit.reset();
      status_ = "camera " + a.camera;
      break;
    case ActionKind::Screenshot:
      // The view of this frame is drawn after the action: take it at the end of the frame instead.
      pending_screenshot_ = a.path;
      status_ = "screenshot " + a.path;
      break;
    case ActionKind::Undo:
      if (!doc_.canUndo()) failAction(a, "nothing to undo");
      undo();
      break;
    case ActionKind::Redo:
      if (!doc_.canRedo()) failAction(a, "nothing to redo");
      redo();
      break;
    case ActionKind::PolygonClick:
      if (!polygonClick(a.point)) failAction(a, status_);
      break;
    case ActionKind::PolygonFinish:
      if (polygons_.draft().empty()) failAction(a, "no polygon being drawn (use polygon_click first)");
      if (!polygons_.finish()) failAction(a, status_);
      break;
    case ActionKind::PolygonCancel:
      if (polygons_.draft().empty()) failAction(a, "no polygon being drawn (use polygon_click first)");
      polygons_.cancel();
      break;
    default: break;
  }
  return true;
}

}  // namespace stride::app::gui
